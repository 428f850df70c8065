# Linear homogeneous, four variables: two harmonic oscillators of equal frequency
# (the flow of x1' = x2, x2' = -x1, x3' = x4, x4' = -x3):
#   x2 u_x1 - x1 u_x2 + x4 u_x3 - x3 u_x4 = 0.
# Known answer: 3 invariants, e.g. x1^2 + x2^2, x3^2 + x4^2, x1 x3 + x2 x4
# (x1 x4 - x2 x3 is a fourth, dependent one).  u = Phi of them.
name: double_rotation4
source: "textbook: first integrals of coupled linear oscillators (own instance)"
pde:
  variables: [x1, x2, x3, x4]
  equations:
    - coefficients: ["x2", "-x1", "x4", "-x3"]
      rhs: "0"
