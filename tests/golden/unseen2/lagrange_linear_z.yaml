# Lagrange: y^2 p - x y q = x (z - 2 y) (classic textbook exercise).
# First pair: x dx + y dy = 0 -> x^2 + y^2; then dz/dy = -(z - 2y)/y, a linear ODE,
# (y z)' = 2 y -> y z - y^2. Known answer Phi(x^2 + y^2, y*z - y^2) = 0; since P, Q do not
# involve z and R is linear in z, the equation is linear and the explicit form is
# z = y + F(x^2 + y^2)/y (1 invariant, x^2 + y^2, plus a particular part).
name: lagrange_linear_z
source: "classic textbook exercise (Lagrange's method, linear ODE after reduction)"
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["y^2", "-x*y"]
      rhs: "x*(z - 2*y)"
