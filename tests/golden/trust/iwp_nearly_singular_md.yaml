# Issue 12 (Trust): an inertia-wheel pendulum with a positive definite but
# nearly singular M_d (det = 1.5e-4). x* is a strict minimum (proved exactly), but an
# ill-conditioned one: M_d^-1 has an eigenvalue of 1.3e4, which no Phi shapes, against
# 7e-5 along the direction the invariant leaves to V_p; reported with a warning.
name: iwp_nearly_singular_md
parameters: {I1: 0.3, I2: 0.1, m3: 0.5, a1: 1, a2: 1.01, a3: 1.02025}
mechanical:
  q: [q1, q2]
  M: [[I1, I2], [I2, I2]]
  V: "m3*(cos(q1) - 1)"
  G: [[0], [1]]
design:
  M_d: [[a1, a2], [a2, a3]]
  equilibrium: {q1: 0, q2: 0}
expect: {status: solved, invariants: 1, assignable: true}
