# Linear, two variables, products of trigonometric functions of two angles, right-hand side
# linear in u (separable characteristic ODE, type f1(x) g1(y) u_x + f2(x) g2(y) u_y = a u + b
# in Polyanin et al., Handbook of First-Order PDEs; own instance):
#   cos(x) cos(y) u_x + sin(x) sin(y) u_y = sin(x) cos(y) u + cos(x)^2 cos(y).
# Characteristics: dy/dx = tan(x) tan(y), cot(y) dy = tan(x) dx: cos(x) sin(y) = const.
# With v = u cos(x): dv/dx = cos(x)^2 along them, v = x/2 + sin(2x)/4.
# KNOWN ANSWER (checked with SymPy):
#   1 invariant  cos(x) sin(y);  particular  (x/2 + sin(2x)/4)/cos(x);
#   u = (x/2 + sin(2x)/4 + Phi(cos(x) sin(y)))/cos(x)   (|x| < Pi/2).
name: trig_product_linear_u
source: "handbook type (Polyanin et al., separable trigonometric coefficients), own instance"
pde:
  variables: [x, y]
  equations:
    - coefficients: ["cos(x)*cos(y)", "sin(x)*sin(y)"]
      rhs: "sin(x)*cos(y)*u + cos(x)^2*cos(y)"
