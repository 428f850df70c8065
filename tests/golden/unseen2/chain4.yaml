# Linear, four variables, a triangular (chain) field with parameter a:
#   u_x1 + a x1 u_x2 + x2 u_x3 + x3 u_x4 = x3.
# Integrating in turn along x1: c2 = x2 - a x1^2/2, c3 = x3 - x1 x2 + a x1^3/3,
# c4 = x4 - (a x1^4/24 + c2 x1^2/2 + c3 x1); the rhs x3 = du/dx1 along a characteristic, so
# u_p = x4 works (u_x4 coefficient x3). Known answer u = x4 + Phi(c2, c3, c4), 3 invariants.
name: chain4
source: "own construction (staged integration, Brunovsky-like chain)"
parameters: {a: 2}
assume:
  nonzero: [a]
pde:
  variables: [x1, x2, x3, x4]
  equations:
    - coefficients: ["1", "a*x1", "x2", "x3"]
      rhs: "x3"
