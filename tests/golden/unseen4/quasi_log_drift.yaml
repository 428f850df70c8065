# Quasi-linear, three variables: radial stretching in (x, y) with a drift in z at speed u
# (own instance of the class a(x) u_x + b(y) u_y + u u_z = 0, Polyanin et al. type):
#   x u_x + y u_y + u u_z = 0.
# Characteristics in (x, y, z, u): u is constant, dy/dx = y/x, dz/dx = u/x -> z - u log(x).
# KNOWN ANSWER (checked with SymPy; x > 0): 3 integrals in (x, y, z, u),
#   Phi(y/x, u, z - u*log(x)) = 0, i.e. u = F(y/x, z - u log(x)).
name: quasi_log_drift
source: "own instance (quasi-linear transport with a logarithmic integral)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["x", "y", "u"]
      rhs: "0"
