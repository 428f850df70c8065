# Lagrange with symbolic parameters: (m z - n y) p + (n x - l z) q = l y - m x
# (classic textbook exercise; a rotation about the axis (l, m, n)). Multipliers (x, y, z)
# and (l, m, n); known answer Phi(x^2 + y^2 + z^2, l*x + m*y + n*z) = 0.
name: lagrange_lmn
source: "classic textbook exercise (Lagrange's method, multipliers, parameters)"
parameters: {l: 1.0, m: 2.0, n: 3.0}
assume:
  nonzero: [l, m, n]
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["m*z - n*y", "n*x - l*z"]
      rhs: "l*y - m*x"
