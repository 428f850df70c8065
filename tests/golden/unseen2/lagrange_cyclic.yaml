# Lagrange: (x^2 - y z) p + (y^2 - z x) q = z^2 - x y (classic textbook exercise).
# d(x-y)/((x-y)(x+y+z)) = d(y-z)/((y-z)(x+y+z)); multipliers (1,1,1) and (x,y,z).
# Known answer Phi((x - y)/(y - z), x*y + y*z + z*x) = 0.
name: lagrange_cyclic
source: "classic textbook exercise (Lagrange's method, multipliers)"
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["x^2 - y*z", "y^2 - z*x"]
      rhs: "z^2 - x*y"
