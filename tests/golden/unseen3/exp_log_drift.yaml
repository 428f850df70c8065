# Linear, three variables, a logarithmic coefficient:
#   x u_x + y log(y) u_y + u_z = z   (y > 1).
# dx/dz = x -> x exp(-z); d(log y)/dz = log y -> log(y) exp(-z); du/dz = z.
# Known answer (SymPy): u = z^2/2 + Phi(x exp(-z), log(y) exp(-z)).
name: exp_log_drift
source: "own construction (exponential growth in x and log y)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["x", "y*log(y)", "1"]
      rhs: "z"
