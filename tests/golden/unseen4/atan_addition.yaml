# Linear, three variables, separable characteristic system dx/(1 + x^2) = dy/(1 + y^2) =
# dz/(1 + z^2) (the class f(x) u_x + g(y) u_y + h(z) u_z = 1 of Polyanin et al.; own
# instance):
#   (1 + x^2) u_x + (1 + y^2) u_y + (1 + z^2) u_z = 1.
# atan(x) - atan(y) and atan(y) - atan(z) are constant; by the subtraction formula for tan
# the invariants are rational. Along the characteristics du = dx/(1 + x^2).
# KNOWN ANSWER (checked with SymPy): 2 invariants  (x - y)/(1 + x*y),  (y - z)/(1 + y*z);
#   particular  atan(x);  u = atan(x) + Phi((x - y)/(1 + x y), (y - z)/(1 + y z)).
name: atan_addition
source: "handbook class with separable characteristics (Polyanin et al.), own instance"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["1 + x^2", "1 + y^2", "1 + z^2"]
      rhs: "1"
