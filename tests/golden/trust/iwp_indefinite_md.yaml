# Issue 12 (Trust): an inertia-wheel pendulum with an indefinite constant M_d.
# H_d = p' M_d^-1 p / 2 + V_d has a saddle in p at x*, so no Phi can make x* a
# strict minimum: the tool must not report the equilibrium as assigned.
name: iwp_indefinite_md
parameters: {I1: 0.3, I2: 0.1, m3: 0.5, a1: 1, a2: 2, a3: 5}
mechanical:
  q: [q1, q2]
  M: [[I1, I2], [I2, I2]]
  V: "m3*(cos(q1) - 1)"
  G: [[0], [1]]
design:
  M_d: [[a1, a2], [a2, "-a3"]]
  equilibrium: {q1: 0, q2: 0}
expect: {status: solved, invariants: 1, assignable: false}
