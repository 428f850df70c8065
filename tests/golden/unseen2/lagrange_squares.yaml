# Lagrange: x^2 p + y^2 q = z^2 (classic textbook exercise).
# Separable pairs; known answer Phi(1/x - 1/y, 1/y - 1/z) = 0.
name: lagrange_squares
source: "classic textbook exercise (Lagrange's method, separable pairs)"
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["x^2", "y^2"]
      rhs: "z^2"
