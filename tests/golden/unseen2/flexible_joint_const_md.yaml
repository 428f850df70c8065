# Single-link flexible-joint robot / series-elastic actuator with an inverted link
# (Spong 1987 flexible-joint model): q1 link angle (from the upright), q2 motor angle,
#   M = diag(J1, J2), V = k (q1 - q2)^2/2 + mgl cos(q1), G = (0, 1)' (motor torque).
# Constant M_d = [[a1, a2], [a2, a3]]: M constant, so J_2 = 0 and the KE part holds.
# PE-PDE (G_perp = (1, 0)): (a1/J1) dV_d/dq1 + (a2/J2) dV_d/dq2 = k (q1 - q2) - mgl sin(q1).
# Known answer (SymPy): invariant a2 J1 q1 - a1 J2 q2 (up to a factor), particular
#   V_d = J1 mgl cos(q1)/a1 + k J1 q1 ((J1 a2 + J2 a1) q1 - 2 J2 a1 q2)/(2 J2 a1^2).
# Equilibrium q* = 0 (link upright). Phi cannot shape the direction v = (J2 a1, J1 a2) tangent to
# the level set of the invariant; v' Hess(V_d) v = J1 J2 (J2 a1 (k - mgl) - J1 a2 k) (SymPy), so
# x* is assignable iff J1 a2 k < J2 a1 (k - mgl): a2 = -0.1 is chosen for that (with a2 = 0.3 the
# tool correctly reports "not assignable", restricted eigenvalue -5.76).  M_d > 0: a1 a3 > a2^2.
name: flexible_joint_const_md
title: Flexible-joint (series-elastic) inverted link, constant M_d
source: "Spong, J. Dyn. Sys. Meas. Control 1987 (model); IDA-PBC design not from a paper"
parameters: {J1: 0.5, J2: 0.1, k: 20.0, mgl: 2.0, a1: 0.2, a2: -0.1, a3: 1.0}
assume:
  positive: [J1, J2, k, mgl, a1, a3]
  nonzero: [a2]
mechanical:
  q: [q1, q2]
  M: [["J1", 0], [0, "J2"]]
  V: "k*(q1 - q2)^2/2 + mgl*cos(q1)"
  G: [[0], [1]]
design:
  M_d: [["a1", "a2"], ["a2", "a3"]]
  equilibrium: {q1: 0, q2: 0}
