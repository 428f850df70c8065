# Quasi-linear (Lagrange), the unknown is z (classic exercise of Lagrange's method with two
# sets of multipliers, e.g. in Sneddon ch. 2 and Raisinghania's ODE/PDE text; restated):
#   (y + z x) p - (x + y z) q = x^2 - y^2.
# Multipliers (x, y, -z): x P + y Q - z R = 0, integral x^2 + y^2 - z^2.
# Multipliers (y, x, 1): y P + x Q + R = 0, integral x y + z.
# KNOWN ANSWER (checked with SymPy): 2 integrals in (x, y, z),
#   Phi(x^2 + y^2 - z^2, x*y + z) = 0.
name: lagrange_skew_multipliers
source: "classic Lagrange-method exercise (Sneddon ch. 2 type), restated"
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["y + z*x", "-(x + y*z)"]
      rhs: "x^2 - y^2"
