# Linear transport with a stretching velocity, first-order decay and a source (a standard
# PDE-course exercise, own instance with symbolic parameters a, b):
#   u_t + a x u_x = -b u + x.
# Characteristics dx/dt = a x: invariant x exp(-a t). A particular solution is x/(a + b)
# (SymPy). Known answer (a + b != 0): u = x/(a + b) + exp(-b t) Phi(x exp(-a t)).
name: advection_reaction_param
source: "textbook-style linear transport with decay (own instance)"
parameters: {a: 0.5, b: 2.0}
assume:
  positive: [a, b]
pde:
  variables: [t, x]
  equations:
    - coefficients: ["1", "a*x"]
      rhs: "-b*u + x"
