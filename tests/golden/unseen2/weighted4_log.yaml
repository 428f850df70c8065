# Linear, four variables, weighted-homogeneous field with a logarithmic rhs:
#   x1 u_x1 + 2 x2 u_x2 + 3 x3 u_x3 - x4 u_x4 = log(x1).
# Known answer u = log(x1)^2/2 + Phi(x2/x1^2, x3/x1^3, x1*x4), 3 invariants.
name: weighted4_log
source: "own construction (weighted Euler operator)"
pde:
  variables: [x1, x2, x3, x4]
  equations:
    - coefficients: ["x1", "2*x2", "3*x3", "-x4"]
      rhs: "log(x1)"
