# One axis of an active magnetic bearing: a rotor between two opposing electromagnets, each
# with inductance k0/gap (gaps g0 - x and g0 + x), voltage-driven coils (e.g. Schweitzer &
# Maslen (eds.), Magnetic Bearings, 2009, ch. 2 and 4; PCH form as for the levitated ball in
# Ortega, van der Schaft, Maschke & Escobar, Automatica 2002; own restatement):
#   x = (l1, l2, x, p) coil fluxes, rotor position and momentum,
#   H = l1^2 (g0 - x)/(2 k0) + l2^2 (g0 + x)/(2 k0) + p^2/(2m),  force -H_x = (l1^2 - l2^2)/(2 k0),
#   J = [[0,0,0,0],[0,0,0,0],[0,0,0,1],[0,0,-1,0]],  R = diag(r, r, 0, c),  g = [e1, e2].
# Design (own): flux-proportional couplings to the momentum, J_d14 = -bet l1, J_d24 = bet l2
#   (skew), R_d = R.
# Matching PDEs (g_perp rows e3', e4', SymPy):
#   Ha_p = 0,
#   bet l1 Ha_l1 - bet l2 Ha_l2 - Ha_x - c Ha_p = -bet (l1^2 (g0 - x) - l2^2 (g0 + x))/k0.
# KNOWN ANSWER (checked with SymPy): 2 invariants  l1 exp(bet x),  l2 exp(-bet x);  particular
#   H_a = -l1^2 (g0 - x)/(2 k0) - l2^2 (g0 + x)/(2 k0) + (l1^2 + l2^2)/(4 bet k0),
#   i.e. H_d = p^2/(2m) + (l1^2 + l2^2)/(4 bet k0) + Phi(l1 exp(bet x), l2 exp(-bet x)).
# Equilibrium: centred rotor with bias flux, x* = 0, p* = 0, l1* = l2* = l0. Gradient
# condition holds; the Hessian restricted to the kernel has eigenvalues 1/m and
# 2 bet l0^2/(k0 (1 + 2 bet^2 l0^2)) (normalised): assignable for bet > 0 (not for bet < 0).
name: magnetic_bearing
title: Active magnetic bearing axis (two opposing electromagnets), flux-momentum couplings
source: "AMB axis model (Schweitzer & Maslen 2009); PCH as in Ortega et al., Automatica 2002; design own"
parameters: {k0: 0.0001, g0: 0.001, m: 2.0, r: 1.0, c: 0.5, bet: 100.0, l0: 0.05}
assume:
  positive: [k0, g0, m, r, c, bet, l0]
states: [l1, l2, x, p]
H: "l1^2*(g0 - x)/(2*k0) + l2^2*(g0 + x)/(2*k0) + p^2/(2*m)"
J: [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1], [0, 0, -1, 0]]
R: [["r", 0, 0, 0], [0, "r", 0, 0], [0, 0, 0, 0], [0, 0, 0, "c"]]
g: [[1, 0], [0, 1], [0, 0], [0, 0]]
design:
  J_d: [[0, 0, 0, "-bet*l1"], [0, 0, 0, "bet*l2"], [0, 0, 0, 1], ["bet*l1", "-bet*l2", -1, 0]]
  R_d: [["r", 0, 0, 0], [0, "r", 0, 0], [0, 0, 0, 0], [0, 0, 0, "c"]]
  equilibrium: {l1: "l0", l2: "l0", x: 0, p: 0}
