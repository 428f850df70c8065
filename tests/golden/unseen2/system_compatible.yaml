# A compatible system of two equations in one unknown, three variables; the operators
# (Euler and rotation in (x, y)) commute:
#   x u_x + y u_y = z + 2 x y
#   y u_x - x u_y = y^2 - x^2
# Known answer u = z log(x^2 + y^2)/2 + x y + Phi(z): 1 invariant (z).
name: system_compatible
source: "own construction (commuting operators, logarithmic particular)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["x", "y", "0"]
      rhs: "z + 2*x*y"
    - coefficients: ["y", "-x", "0"]
      rhs: "y^2 - x^2"
