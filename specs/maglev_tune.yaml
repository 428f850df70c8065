# Magnetic levitation: x = [flux lambda, ball position theta, momentum m*theta_dot].
# ERRATA: the matching rows (9) and the reduced PDE (14) are right; the paper's printed
# particular solution has a sign slip in its last term (-c3 x1/(c2^2 k) must be +c3 x1/(c2^2 k)).
name: maglev_tune
title: Magnetic levitation system (IDA-PBC with state-dependent interconnection alpha(x))
source: "Harandi & Taghirad, Sec. IV-A"
parameters: {k: 1.0, m: 0.1, g: 9.81, r: 1.0, c1: 1.0, c2: -1.0, c3: 0.5}
assume:
  positive: [k, m, g, r]
  nonzero: [c2]          # the paper's invariant divides by c2
states: [x1, x2, x3]
H: "(1 - x2)*x1^2/(2*k) + x3^2/(2*m) + m*g*x2"
J: [[0, 0, 0], [0, 0, 1], [0, -1, 0]]
R: [[r, 0, 0], [0, 0, 0], [0, 0, 0]]
g: [[1], [0], [0]]
let:
  # beta = 1/alpha = -(c1*x1 + c2*x2 + c3). With c = (1, -1, 0.5) the denominator
  # c1*x1 + c2*x2 + c3 is 1.4 at the equilibrium (x1 = 1.4007, x2 = 0.5).
  alpha: "-1/(c1*x1 + c2*x2 + c3)"
design:
  J_d: [[0, 0, "-alpha"], [0, 0, 1], ["alpha", -1, 0]]
  R_d: [[r, 0, 0], [0, 0, 0], [0, 0, 0]]
  equilibrium: {x1: "sqrt(2*k*m*g)", x2: 0.5, x3: 0}
  # The paper leaves c "to be determined"; with c3 = 0.5 x* is not a minimum of H_d for any Phi
  # (specs/maglev.yaml). Let the tool choose c3 in this box.
  tune: {c3: [-5, 5]}

# What `idapbc solve` must report (checked by tests/golden/check_solution.py).
expect: {status: solved, invariants: 1, assignable: true}
