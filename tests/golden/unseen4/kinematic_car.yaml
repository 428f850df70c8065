# Linear, four variables, trigonometric coefficients in two angles and a parameter: the
# forward-driving vector field of the kinematic car / bicycle (rear-axle reference point,
# wheelbase L, heading th, steering angle ph; e.g. Laumond (ed.), Robot Motion Planning and
# Control, 1998; LaValle, Planning Algorithms, 2006, ch. 13). u is the time along the motion:
#   cos(th) u_x + sin(th) u_y + (tan(ph)/L) u_th = 1.
# For fixed ph the car runs on a circle of radius L/tan(ph) about
# (x - L sin(th)/tan(ph), y + L cos(th)/tan(ph)), and th grows at the rate tan(ph)/L.
# KNOWN ANSWER (checked with SymPy; tan(ph) != 0):
#   3 invariants  ph,  x - L sin(th)/tan(ph),  y + L cos(th)/tan(ph);
#   particular  L th/tan(ph);  u = L th/tan(ph) + Phi(ph, x - L sin(th)/tan(ph), y + L cos(th)/tan(ph)).
name: kinematic_car
source: "kinematic car model (Laumond 1998; LaValle 2006), PDE restated"
parameters: {L: 2.5}
assume:
  positive: [L]
pde:
  variables: [x, y, th, ph]
  equations:
    - coefficients: ["cos(th)", "sin(th)", "tan(ph)/L", "0"]
      rhs: "1"
