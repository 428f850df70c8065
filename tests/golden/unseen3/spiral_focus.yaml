# Linear homogeneous, two variables: the unstable focus x' = x - y, y' = x + y:
#   (x - y) u_x + (x + y) u_y = 0.
# In polar coordinates r' = r, theta' = 1: invariant log(r) - theta.
# Known answer (SymPy): u = Phi(log(x^2 + y^2)/2 - atan(y/x)).
name: spiral_focus
source: "textbook: linear focus, first integral in polar coordinates"
pde:
  variables: [x, y]
  equations:
    - coefficients: ["x - y", "x + y"]
      rhs: "0"
