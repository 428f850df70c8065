# DC motor driving an inertial load through an elastic shaft with a hardening stiffness
# (two-mass drive train; e.g. Ortega, Loria, Nicklasson & Sira-Ramirez, Passivity-based
# Control of Euler-Lagrange Systems, 1998, electromechanical examples; PCH form own):
#   x = (lam, phi, p1, p2): armature flux L i, shaft twist, motor and load momenta,
#   H = lam^2/(2L) + ks phi^2/2 + kh phi^4/4 + p1^2/(2 J1) + p2^2/(2 J2),
#   J = [[0, 0, -K, 0], [0, 0, 1, -1], [K, -1, 0, 0], [0, 1, 0, 0]],
#   R = diag(Ra, 0, b1, b2),  g = e1 (armature voltage).
# Design (own): the electromechanical coupling K is enlarged to K + kap in J_d, R_d = R.
# Matching PDEs (g_perp rows e2', e3', e4', SymPy), constant coefficients, 3 PDEs in 4 variables:
#   Ha_p1 - Ha_p2 = 0,  (K + kap) Ha_lam - Ha_phi - b1 Ha_p1 = -kap lam/L,  Ha_phi - b2 Ha_p2 = 0.
# KNOWN ANSWER (checked with SymPy): 1 invariant  (b1 + b2) lam/(K + kap) + b2 phi + p1 + p2;
#   particular  H_a = -kap lam^2/(2 L (K + kap)).
# Equilibrium: constant speed wd = (ks phid + kh phid^3)/b2, twist phid, current
# i* = (b1 + b2) wd/K (torque balance). grad(H + H_a) = wd * grad(invariant) there, and
# H + H_a is convex (K/(L (K + kap)) > 0): assignable.
name: flexible_drive_train
title: DC motor with an elastic shaft and load, enlarged electromechanical coupling
source: "two-mass electromechanical drive (Ortega et al. 1998 type), PCH form and design own"
parameters: {L: 0.01, ks: 50.0, kh: 200.0, J1: 0.01, J2: 0.05, K: 0.1, Ra: 1.0, b1: 0.001, b2: 0.01, kap: 0.2, phid: 0.02}
assume:
  positive: [L, ks, kh, J1, J2, K, Ra, b1, b2, kap, phid]
states: [lam, phi, p1, p2]
H: "lam^2/(2*L) + ks*phi^2/2 + kh*phi^4/4 + p1^2/(2*J1) + p2^2/(2*J2)"
J: [[0, 0, "-K", 0], [0, 0, 1, -1], ["K", -1, 0, 0], [0, 1, 0, 0]]
R: [["Ra", 0, 0, 0], [0, 0, 0, 0], [0, 0, "b1", 0], [0, 0, 0, "b2"]]
g: [[1], [0], [0], [0]]
design:
  J_d: [[0, 0, "-(K + kap)", 0], [0, 0, 1, -1], ["K + kap", -1, 0, 0], [0, 1, 0, 0]]
  R_d: [["Ra", 0, 0, 0], [0, 0, 0, 0], [0, 0, "b1", 0], [0, 0, 0, "b2"]]
  equilibrium:
    lam: "L*(b1 + b2)*(ks*phid + kh*phid^3)/(b2*K)"
    phi: "phid"
    p1: "J1*(ks*phid + kh*phid^3)/b2"
    p2: "J2*(ks*phid + kh*phid^3)/b2"
