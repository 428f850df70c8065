# The same three-mass chain as spring_chain3_pe but with a constant DIAGONAL
# M_d = diag(a1, a2, a3), a2/m2 != a3/m3 (M, M_d constant: KE matching holds with J_2 = 0).
# PE-PDEs: (a2/m2) dV_d/dq2 = dV/dq2 and (a3/m3) dV_d/dq3 = dV/dq3. Cross-differentiating,
#   (m2/a2 - m3/a3) d2V/dq2dq3 = 0, and d2V/dq2dq3 = -k3 - 3 h (q3 - q2)^2 != 0.
# Known answer: incompatible (no V_d), obstruction proportional to k3 + 3 h (q3 - q2)^2.
name: spring_chain3_diag_md
title: Three-mass spring chain with a constant diagonal M_d (PE matching fails)
source: "textbook mass-spring chain; design not from a paper"
parameters: {m1: 1.0, m2: 0.5, m3: 0.8, k1: 4.0, k2: 2.0, k3: 3.0, h: 1.0, a1: 2.0, a2: 1.0, a3: 3.0}
assume:
  positive: [m1, m2, m3, k1, k2, k3, h, a1, a2, a3]
mechanical:
  q: [q1, q2, q3]
  M: [["m1", 0, 0], [0, "m2", 0], [0, 0, "m3"]]
  V: "k1*q1^2/2 + k2*(q2 - q1)^2/2 + k3*(q3 - q2)^2/2 + h*(q3 - q2)^4/4"
  G: [[1], [0], [0]]
design:
  M_d: [["a1", 0, 0], [0, "a2", 0], [0, 0, "a3"]]
  equilibrium: {q1: 0, q2: 0, q3: 0}
