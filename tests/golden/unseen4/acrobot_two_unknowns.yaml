# Acrobot (second joint actuated; Mahindrakar, Astolfi, Ortega, Viola, IJRNC 16, 2006, for the
# problem), total energy shaping from M, V, G. q1 = the first link's angle (unactuated, 0
# upright), q2 = the relative angle (torque); Spong's identification c1..c5.
# Design: M_d12 = (lam M12 + c2)/N with N = lam M11 + M12 is chosen, so that the first row
# of M_d M^-1 is constant, (1, -lam)/c2 up to a factor, and the potential-energy invariant is
# q1 - lam q2; m11 and m22 are unknown. The KE condition factors: m11' = 0 (taken:
# m11 = C, and the spec fixes C = 1, the value that design needs) or (M_d M^-1)_12 = 0 (V_d could
# not shape q2, admissible, not taken). m22 is in no condition: free, taken constant.
# Local: N vanishes at |q2| ~ 1.33 rad. See specs/NOTES.md (acrobot). Kept out of specs/: its printed u is 6 KB, over the shipped specs' 2 KB bar.
name: acrobot_two_unknowns
title: Acrobot (IDA-PBC, two unknown entries of M_d)
source: "Mahindrakar, Astolfi, Ortega, Viola, IJRNC 16, 2006 (the problem; the design is ours)"
parameters:
  c1: 0.0308
  c2: 0.0106
  c3: 0.0095
  c4: 0.2086
  c5: 0.0630
  g: 9.81
  lam: -0.28   # upright assignable for lam in (-c5/(c4 + c5), -(c2 + c3)/(c1 + c2 + 2 c3))
  C: 1            # the integration constant of m11, fixed (the design above needs m11 = 1)
assume:
  positive: [c1, c2, c3, c4, c5, g]
unknowns:
  m11: [q2]
  m22: [q2]
let:
  M11: "c1 + c2 + 2*c3*cos(q2)"
  M12: "c2 + c3*cos(q2)"
  N: "lam*M11 + M12"
mechanical:
  q: [q1, q2]
  M: [[M11, M12], [M12, c2]]
  V: "c4*g*cos(q1) + c5*g*cos(q1 + q2)"
  G: [[0], [1]]
design:
  M_d: [["m11(q2)", "(lam*M12 + c2)/N"], ["(lam*M12 + c2)/N", "m22(q2)"]]
  equilibrium: {q1: 0, q2: 0}

expect: {status: solved, invariants: 1, assignable: true}
