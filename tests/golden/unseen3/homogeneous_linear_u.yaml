# Linear in u, rational characteristic ODE of homogeneous type:
#   (x^2 + y^2) u_x + 2 x y u_y = 2 x u.
# dy/dx = 2 x y/(x^2 + y^2): invariant (x^2 - y^2)/y; u = y solves the equation.
# Known answer (SymPy): u = y Phi((x^2 - y^2)/y); as a quasi-linear equation in (x, y, u):
#   Phi((x^2 - y^2)/y, u/y) = 0.
name: homogeneous_linear_u
source: "textbook: homogeneous characteristic ODE, rhs linear in u (own instance)"
pde:
  variables: [x, y]
  equations:
    - coefficients: ["x^2 + y^2", "2*x*y"]
      rhs: "2*x*u"
