# Issue 12 (Trust): an inertia-wheel pendulum with a positive definite M_d and
# the user's Phi = -xi1^2, which makes x* a saddle of H_d: not assignable.
name: iwp_saddle_phi
parameters: {I1: 0.3, I2: 0.1, m3: 0.5, a1: 1, a2: 2, a3: 5}
mechanical:
  q: [q1, q2]
  M: [[I1, I2], [I2, I2]]
  V: "m3*(cos(q1) - 1)"
  G: [[0], [1]]
design:
  M_d: [[a1, a2], [a2, a3]]
  equilibrium: {q1: 0, q2: 0}
  Phi: "-xi1^2"
expect: {status: solved, invariants: 1, assignable: false}
