# Lagrange: z(x + y) p + z(x - y) q = x^2 + y^2 (classic textbook exercise).
# Multipliers (x, -y, -z) and (y, x, -z); known answer
#   Phi(x^2 - y^2 - z^2, 2*x*y - z^2) = 0.
name: lagrange_zxy
source: "classic textbook exercise (Lagrange's method, multipliers)"
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["z*(x + y)", "z*(x - y)"]
      rhs: "x^2 + y^2"
