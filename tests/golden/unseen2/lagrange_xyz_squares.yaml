# Lagrange's quasi-linear equation x(y^2 - z^2) p + y(z^2 - x^2) q = z(x^2 - y^2)
# (textbook exercise, e.g. Sneddon, Elements of PDEs, ch. 2; Raisinghania, Lagrange's method).
# Multipliers (x, y, z) and (1/x, 1/y, 1/z) give the known answer
#   Phi(x^2 + y^2 + z^2, x*y*z) = 0   (2 first integrals in (x, y, z)).
name: lagrange_xyz_squares
source: "classic textbook exercise (Lagrange's method, multipliers)"
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["x*(y^2 - z^2)", "y*(z^2 - x^2)"]
      rhs: "z*(x^2 - y^2)"
