# Quasi-linear, two variables: Euler (homogeneous) operator with a nonlinear source in u
# (type x u_x + y u_y = f(u) in Polyanin et al., Handbook of First-Order PDEs; own instance):
#   x u_x + y u_y = u log(u)   (u > 0).
# Characteristics in (x, y, u): dy/dx = y/x -> y/x; du/(u log u) = dx/x -> log(u)/x.
# KNOWN ANSWER (checked with SymPy): 2 integrals in (x, y, u),
#   Phi(y/x, log(u)/x) = 0, i.e. u = exp(x F(y/x)).
name: quasi_u_log_u
source: "handbook type x u_x + y u_y = f(u) (Polyanin et al.), own instance"
pde:
  variables: [x, y]
  equations:
    - coefficients: ["x", "y"]
      rhs: "u*log(u)"
