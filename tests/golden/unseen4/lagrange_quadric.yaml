# Quasi-linear (Lagrange), the unknown is z (Sneddon, Elements of PDEs, ch. 2, Lagrange's
# method exercises; restated):
#   (z^2 - 2 y z - y^2) p + (x y + z x) q = x y - z x,   p = z_x, q = z_y.
# Multipliers (x, y, z): x P + y Q + z R = 0, so x^2 + y^2 + z^2 is an integral.
# dy/(x (y + z)) = dz/(x (y - z)): (y - z) dy - (y + z) dz = 0, so y^2 - 2 y z - z^2.
# KNOWN ANSWER (checked with SymPy): 2 integrals in (x, y, z),
#   Phi(x^2 + y^2 + z^2, y^2 - 2*y*z - z^2) = 0.
name: lagrange_quadric
source: "Sneddon, Elements of PDEs, ch. 2 (Lagrange's method), restated"
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["z^2 - 2*y*z - y^2", "x*y + z*x"]
      rhs: "x*y - z*x"
