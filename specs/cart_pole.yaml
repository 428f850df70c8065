# Cart-pole, normalized (Acosta, Ortega, Astolfi, Mahindrakar, IEEE TAC 50(12), 2005): q1 = the
# pendulum's angle (0 upright, unactuated), q2 = the cart's position (force input),
# M = [[1, b cos q1], [b cos q1, m3]] with m3 > b^2, V = cos(q1) (normalized; maximal upright).
# Design: M_d12 = k1 cos(q1) is chosen; m11 and m22 are left unknown. The kinetic-energy
# condition factors: the case m3 m11 = b cos(q1) M_d12 removes dV_d/dq1 from the potential-energy
# PDE (admissible, not taken); the other is a linear first-order ODE in m11, solved with its
# integrating factor: m11 = k1/b + C' (m3 - b^2 cos(q1)^2). m22 is in no condition (free, taken
# constant). The design search chooses both constants. See specs/NOTES.md.
name: cart_pole
title: Cart-pole (IDA-PBC, two unknown entries of M_d)
source: "Acosta, Ortega, Astolfi, Mahindrakar, IEEE TAC 50(12), 2005"
parameters:
  b: 0.5
  m3: 1
  k1: 0.2
assume:
  positive: [b, m3]
unknowns:
  m11: [q1]
  m22: [q1]
mechanical:
  q: [q1, q2]
  M: [[1, "b*cos(q1)"], ["b*cos(q1)", m3]]
  V: "cos(q1)"
  G: [[0], [1]]
design:
  M_d: [["m11(q1)", "k1*cos(q1)"], ["k1*cos(q1)", "m22(q1)"]]
  equilibrium: {q1: 0, q2: 0}

expect: {status: solved, invariants: 1, assignable: true}
