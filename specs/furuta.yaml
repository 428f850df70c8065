# Furuta pendulum (Viola, Ortega, Banavar, Acosta, Astolfi, IEEE TAC 52(6), 2007 style, normalized; the design is ours): q1 = arm angle (torque),
# q2 = pendulum angle (unactuated, 0 upright), M = [[a1 + a2 sin^2 q2, a3 cos q2], [a3 cos q2, a2]],
# V = a4 g cos q2, with a3 = 3 a2 (arm/pendulum length ratio 3) and a1 > 9 a2 (a1 a2 > a3^2).
# Design: M_d22 = k cos(q2)^4 is chosen; m11 and m12 are left unknown. With G = e1 the
# kinetic-energy condition is Q(M_d e2, M_d e2) = 0, quadratic in m12; for M_d22 = k cos^nu it
# factors into m12 = k cos^nu (mu (a1 + a2 sin^2) + a3 (a1 + a2)) / ((a2^2 + a3^2 + mu a3) cos) with
# 2 mu^2 + (2 + nu) a3 mu + nu (a2^2 + a3^2) = 0; nu = 4, a3 = 3 a2 gives mu = -4 a2, -5 a2 (rational).
# Then G_perp M_d M^-1 = k cos^nu/(a2^2 + a3^2 + mu a3) [(mu + a3)/cos, a2]: invariant
# q1 - (mu + a3)/a2 log((1 + sin)/cos), particular V_d = c cos(q2)^(1 - nu), minimal at q2 = 0
# because a2^2 + a3^2 + mu a3 < 0. m11 is in no condition (free, taken constant).
# See specs/NOTES.md.
name: furuta
title: Furuta pendulum (IDA-PBC, two unknown entries of M_d)
source: "Viola, Ortega, Banavar, Acosta, Astolfi, IEEE TAC 52(6), 2007"
parameters:
  a1: 10
  a2: 1       # a3 = 3*a2 is written into M
  a4: 1
  g: 1
  k: 1        # the chosen entry M_d22 = k cos(q2)^4
  m11_0: 11.7 # the free constant m11 (M_d > 0 needs m11_0 > m12(0)^2/k = 11.56 k); near that bound the
              # damping reaches the slow mode (the search's own m11_0 = 15 is assigned but converges very slowly)
assume:
  positive: [a1, a2, a4, g, k]
unknowns:
  m11: [q2]
  m12: [q2]
mechanical:
  q: [q1, q2]
  M: [["a1 + a2*sin(q2)^2", "3*a2*cos(q2)"], ["3*a2*cos(q2)", a2]]
  V: "a4*g*cos(q2)"
  G: [[1], [0]]
design:
  M_d: [["m11(q2)", "m12(q2)"], ["m12(q2)", "k*cos(q2)^4"]]
  equilibrium: {q1: 0, q2: 0}

expect: {status: solved, invariants: 1, assignable: true}
