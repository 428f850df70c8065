# Lagrange: (x^2 - y^2 - z^2) p + 2 x y q = 2 x z   (classic textbook exercise, restated).
# dy/y = dz/z -> y/z; multipliers (x, y, z): x dx + y dy + z dz = x (x^2 + y^2 + z^2) ds and
# dz/z = 2 x ds give (x^2 + y^2 + z^2)/z. Known answer (SymPy):
#   Phi(y/z, (x^2 + y^2 + z^2)/z) = 0.
name: lagrange_sphere_ratio
source: "classic textbook exercise (Lagrange's method, multipliers)"
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["x^2 - y^2 - z^2", "2*x*y"]
      rhs: "2*x*z"
