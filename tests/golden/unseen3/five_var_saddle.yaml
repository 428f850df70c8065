# Linear, five variables, a saddle-type linear field plus time:
#   x1 u_x1 - x2 u_x2 + x3 u_x3 - x4 u_x4 + u_x5 = x5.
# Known answer: 4 invariants, e.g. x1 x2, x3 x4, x1 x4, x1 exp(-x5); particular x5^2/2:
#   u = x5^2/2 + Phi(x1 x2, x3 x4, x1 x4, x1 exp(-x5)).
name: five_var_saddle
source: "own construction (linear saddle flow in R^4 with time)"
pde:
  variables: [x1, x2, x3, x4, x5]
  equations:
    - coefficients: ["x1", "-x2", "x3", "-x4", "1"]
      rhs: "x5"
