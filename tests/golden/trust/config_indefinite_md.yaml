# Issue 12 (Trust): a configuration-dependent system, M(q2) = [[2 + cos(q2), 1], [1, 1]],
# with M_d(q2) = [[2 + cos(q2), 1], [1, -1]], indefinite at q* (det = -4): the kinetic
# energy p' M_d^-1 p / 2 has a saddle at p = 0, so x* is not assignable whatever Phi.
name: config_indefinite_md
parameters: {m: 1}
mechanical:
  q: [q1, q2]
  M: [["2 + cos(q2)", 1], [1, 1]]
  V: "m*cos(q1)"
  G: [[0], [1]]
design:
  M_d: [["2 + cos(q2)", 1], [1, -1]]
  equilibrium: {q1: 0, q2: 0}
expect: {status: solved, assignable: false}
