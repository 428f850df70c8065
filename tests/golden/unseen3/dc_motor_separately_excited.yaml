# Separately excited DC motor, PCH (e.g. Ortega, Loria, Nicklasson, Sira-Ramirez, Passivity-
# based Control of Euler-Lagrange Systems, 1998, ch. on electromechanical systems; own PCH
# restatement): x = (la, lf, p) armature flux La ia, field flux Lf if, rotor momentum Jm w,
#   H = la^2/(2La) + lf^2/(2Lf) + p^2/(2Jm),
#   J = [[0, 0, -K lf/Lf], [0, 0, 0], [K lf/Lf, 0, 0]]  (torque K if ia, back-emf K if w),
#   R = diag(Ra, Rf, B), two inputs: armature and field voltage, g = [e1, e2], g_perp = (0, 0, 1).
# Design: J_d = J plus a field-mechanical coupling j (J_d23 = -j, J_d32 = j), R_d = R.
# Matching PDE (SymPy): (K lf/Lf) Ha_la + j Ha_lf - B Ha_p = -j lf/Lf.
# Known answer: invariants la - K lf^2/(2 Lf j) and p + B lf/j; particular H_a = -lf^2/(2Lf).
# Equilibrium: if* = 1 (lf* = Lf), speed w* = 10, ia* = B w*/(K if*) (torque balance).
# grad H_d(x*) = 0 is reachable with Phi linear in the invariants; the curvature along the
# characteristic direction is positive for j > 0, ia* > 0 (my estimate), so assignable.
name: dc_motor_separately_excited
title: Separately excited DC motor, added field-mechanical interconnection
source: "separately excited DC machine (textbook model); design not from a paper"
parameters: {La: 0.02, Lf: 1.5, Jm: 0.05, K: 0.8, Ra: 0.5, Rf: 30.0, B: 0.01, j: 2.0, wd: 10.0}
assume:
  positive: [La, Lf, Jm, K, Ra, Rf, B, j, wd]
states: [la, lf, p]
H: "la^2/(2*La) + lf^2/(2*Lf) + p^2/(2*Jm)"
J: [[0, 0, "-K*lf/Lf"], [0, 0, 0], ["K*lf/Lf", 0, 0]]
R: [["Ra", 0, 0], [0, "Rf", 0], [0, 0, "B"]]
g: [[1, 0], [0, 1], [0, 0]]
design:
  J_d: [[0, 0, "-K*lf/Lf"], [0, 0, "-j"], ["K*lf/Lf", "j", 0]]
  R_d: [["Ra", 0, 0], [0, "Rf", 0], [0, 0, "B"]]
  equilibrium: {la: "La*B*wd/K", lf: "Lf", p: "Jm*wd"}
