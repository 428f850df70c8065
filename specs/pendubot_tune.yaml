# Pendubot (only the first joint actuated), model (16) of the paper.
# Design stated as M_d M^-1 = [[lambda1, lambda2], [lambda3, lambda4]] with lambda4 = k lambda3,
# k = -1.  lambda1 is a constant design parameter; lambda2 follows from symmetry of
# M_d = (M_d M^-1) M:  lambda1 M12 + lambda2 M22 = lambda3 M11 + lambda4 M12, i.e.
#   lambda2 = (lambda3 M11 + (lambda4 - lambda1) M12)/M22.
# With lambda3 unknown, the kinetic-energy condition (17) gives lambda3 = C/cos(q2) (ERRATA).
# ERRATA: the paper's C = -1 gives M_d22 = -c3 < 0 (M_d not positive definite); with C = +1,
# M_d22 = c3 > 0 and V_d = Phi(q1 + q2) - c5 g sin(q1 + q2) sin(q2).  The PE-PDE (18),
# lambda3 dV_d/dq1 + lambda4 dV_d/dq2 = c5 g sin(q1 + q2), is right.
#
# Sign convention: with V = -c4 g cos(q1) - c5 g cos(q1 + q2) (as printed, and consistent
# with the right side of (18)), V is MINIMAL at q = 0, so q = 0 is the hanging (downward)
# position; the upright position is q1 = Pi, q2 = 0.  We follow the stated model and use the
# upright point q1 = Pi, q2 = 0.
name: pendubot_tune
title: Pendubot (IDA-PBC total energy shaping)
source: "Harandi & Taghirad, Sec. IV-D"
parameters:
  # Block/Spong pendubot identification (c1..c5 = theta1..theta5), SI units
  c1: 0.0308
  c2: 0.0106
  c3: 0.0095
  c4: 0.2087
  c5: 0.0630
  g: 9.81
  lambda1: 10.0    # constant (1,1) entry of M_d M^-1; M_d > 0 at q2 = 0 (lambda3 = 1) iff lambda1 > (c1 + c3)/c3 = 4.24
assume:
  positive: [c1, c2, c3, c4, c5, g]
unknowns:
  lambda3: [q2]
let:
  lambda4: "-lambda3(q2)"
  lambda2: "(lambda3(q2)*(c1 + c2 + 2*c3*cos(q2)) + (lambda4 - lambda1)*(c2 + c3*cos(q2)))/c2"
mechanical:
  q: [q1, q2]
  M: [["c1 + c2 + 2*c3*cos(q2)", "c2 + c3*cos(q2)"], ["c2 + c3*cos(q2)", "c2"]]
  V: "-c4*g*cos(q1) - c5*g*cos(q1 + q2)"
  G: [[1], [0]]
design:
  Md_Minv: [["lambda1", "lambda2"], ["lambda3(q2)", "lambda4"]]
  equilibrium: {q1: "Pi", q2: 0}
  # No lambda1 helps: V_d = Phi(q1 + q2) - c5 g sin(q1 + q2) sin(q2) is flat along q1 + q2 = Pi
  # to second order (specs/NOTES.md), and the tool must prove it.
  tune: {lambda1: [1, 50]}

# What `idapbc solve` must report (checked by tests/golden/check_solution.py).
expect: {status: solved, invariants: 1, assignable: false}
