# Linear, three variables, exponential coefficients:
#   exp(x) u_x + exp(y) u_y + exp(z) u_z = 1.
# dx/e^x = dy/e^y: exp(-x) - exp(-y); particular -exp(-x).
# Known answer u = -exp(-x) + Phi(exp(-x) - exp(-y), exp(-y) - exp(-z)).
name: exp3
source: "own construction (separable exponential characteristics)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["exp(x)", "exp(y)", "exp(z)"]
      rhs: "1"
