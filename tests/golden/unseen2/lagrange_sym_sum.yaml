# Lagrange: (y + z) p + (z + x) q = x + y (classic textbook exercise).
# d(x+y+z)/(2(x+y+z)) = d(x-y)/(-(x-y)) = d(y-z)/(-(y-z)); known answer
#   Phi((x + y + z)*(x - y)^2, (x - y)/(y - z)) = 0.
name: lagrange_sym_sum
source: "classic textbook exercise (Lagrange's method, combinations)"
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["y + z", "z + x"]
      rhs: "x + y"
