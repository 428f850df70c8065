# Quasi-linear: inviscid Burgers equation with linear damping, u_t + u u_x = -u.
# Characteristics in (t, x, u): du/dt = -u -> u exp(t); dx + du = 0 -> x + u.
# Known answer (SymPy): Phi(u exp(t), x + u) = 0.
name: burgers_damped
source: "textbook: damped inviscid Burgers equation"
pde:
  variables: [t, x]
  equations:
    - coefficients: ["1", "u"]
      rhs: "-u"
