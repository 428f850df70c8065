# Inertia wheel pendulum (Spong, Corke & Lozano 2001; IDA-PBC design in the style of
# Ortega, Spong, Gomez-Estern & Blankenstein, IEEE TAC 2002), absolute angles:
# q1 pendulum, q2 wheel, the motor torque acts between them (G = [-1, 1]').
# M_d22 is left unknown as a function of the unactuated angle; since M is constant
# the KE condition is (a1 M_d22 - a2^2) dM_d22/dq1 = 0, i.e. M_d22 = C (checked with
# SymPy).  C = 1 is the first candidate with M_d > 0 (a1 - a2^2 = 2 > 0).
# PE-PDE: (a1 + a2)/I1 dV_d/dq1 + (a2 + 1)/I2 dV_d/dq2 = -mgl sin(q1): one invariant.
name: iwp_unknown_md22
title: Inertia wheel pendulum, one unknown entry of M_d
source: "Spong, Corke, Lozano, Automatica 2001 (model); not in the paper"
parameters: {I1: 0.0246, I2: 0.0015, mgl: 0.2, a1: 3.0, a2: 1.0}
assume:
  positive: [I1, I2, mgl, a1, a2]
unknowns:
  Md22: [q1]
mechanical:
  q: [q1, q2]
  M: [[I1, 0], [0, I2]]
  V: "mgl*(cos(q1) - 1)"
  G: [[-1], [1]]
design:
  M_d: [[a1, a2], [a2, "Md22(q1)"]]
  equilibrium: {q1: 0, q2: 0}
expect: {status: solved, invariants: 1}
