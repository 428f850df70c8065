# Linear, logarithmic coefficient: x log(x) u_x + y u_y = y^2 + log(x)   (x > 1).
# dx/(x log x) = dy/y: invariant log(x)/y. Known answer (SymPy):
#   u = y^2/2 + log(x) + Phi(log(x)/y).
name: log_coefficient
source: "own construction (logarithmic coefficient)"
pde:
  variables: [x, y]
  equations:
    - coefficients: ["x*log(x)", "y"]
      rhs: "y^2 + log(x)"
