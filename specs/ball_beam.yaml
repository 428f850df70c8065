# Ball and beam (Ortega, Spong, Gomez-Estern, Blankenstein, IEEE TAC 47(8), 2002), total energy
# shaping from M, V, G alone. q1 = r (ball position, unactuated), q2 = theta (beam angle, torque).
# M = diag(1, L^2 + r^2) (normalized), V = g r sin(theta).
# Design: M_d's off-diagonal entry is chosen, k (L^2 + r^2) (the kind of choice the paper makes);
# m11 and m22 are left unknown. The kinetic-energy matching gives the separable ODE
# m11 m11' = 2 k^2 r, so m11 = sqrt(2 k^2 r^2 - C); m22 is in no condition (free, taken constant).
# See specs/NOTES.md for the comparison with the published design.
name: ball_beam
title: Ball and beam (IDA-PBC, two unknown entries of M_d)
source: "Ortega, Spong, Gomez-Estern, Blankenstein, IEEE TAC 47(8), 2002"
parameters:
  L: 1
  g: 9.81
  k: 1        # the chosen off-diagonal entry k (L^2 + r^2)
assume:
  positive: [L, g, k]
unknowns:
  m11: [q1]
  m22: [q1]
mechanical:
  q: [q1, q2]
  M: [[1, 0], [0, "L^2 + q1^2"]]
  V: "g*q1*sin(q2)"
  G: [[0], [1]]
design:
  M_d: [["m11(q1)", "k*(L^2 + q1^2)"], ["k*(L^2 + q1^2)", "m22(q1)"]]
  equilibrium: {q1: 0, q2: 0}

expect: {status: solved, invariants: 1, assignable: true}
