# Acrobot (only the elbow actuated; Spong 1995), potential energy shaping only (M_d = M,
# J_2 = 0: the KE matching holds trivially).  G_perp = [1, 0], so the PE-PDE is
# dV_d/dq1 = dV/dq1: invariant q2, V_d = Phi(q2) + V.  (Potential shaping alone cannot make
# the upright acrobot stable; that is the stability stage's business, not the PDE's.)
name: acrobot_pe
title: Acrobot, potential energy shaping only
source: "Spong, IEEE Control Systems 1995 (model); not in the paper"
parameters: {m1: 1.0, m2: 1.0, l1: 1.0, lc1: 0.5, lc2: 0.5, I1: 0.083, I2: 0.33, g: 9.81}
assume:
  positive: [m1, m2, l1, lc1, lc2, I1, I2, g]
let:
  d11: "m1*lc1^2 + m2*(l1^2 + lc2^2 + 2*l1*lc2*cos(q2)) + I1 + I2"
  d12: "m2*(lc2^2 + l1*lc2*cos(q2)) + I2"
  d22: "m2*lc2^2 + I2"
mechanical:
  q: [q1, q2]
  M: [[d11, d12], [d12, d22]]
  V: "(m1*lc1 + m2*l1)*g*cos(q1) + m2*lc2*g*cos(q1 + q2)"
  G: [[0], [1]]
design:
  equilibrium: {q1: 0, q2: 0}
expect: {status: solved, invariants: 1}
