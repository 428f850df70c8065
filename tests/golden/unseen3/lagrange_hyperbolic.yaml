# Lagrange: z (x p - y q) = y^2 - x^2   (classic textbook exercise, restated).
# dx/x = -dy/y -> x y; multipliers (x, y, z) sum to 0 -> x^2 + y^2 + z^2.
# Known answer (SymPy): Phi(x y, x^2 + y^2 + z^2) = 0.
name: lagrange_hyperbolic
source: "classic textbook exercise (Lagrange's method)"
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["z*x", "-z*y"]
      rhs: "y^2 - x^2"
