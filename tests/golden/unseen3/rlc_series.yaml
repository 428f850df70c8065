# Series RLC circuit driven by a voltage source (PCH, e.g. van der Schaft, L2-Gain and
# Passivity Techniques, ch. 4; Ortega et al., IEEE CSM 2001): x = (phi, q) inductor flux and
# capacitor charge, H = phi^2/(2L) + q^2/(2C), J = [[0,-1],[1,0]], R = diag(Rr, 0), g = (1, 0)'.
# Design: J_d = J, R_d = diag(Rr, ra) (damping injected on the capacitor port), g_perp = (0, 1).
# Matching PDE (SymPy): dHa/dphi - ra dHa/dq = ra q/C.
# Known answer: invariant ra phi + q; particular H_a = -q^2/(2C);
#   H_d = phi^2/(2L) + Phi(ra phi + q).
# Equilibrium (capacitor voltage Vd, zero current): phi* = 0, q* = C Vd; with Phi quadratic in
# (ra phi + q - C Vd) H_d has a strict minimum there, so x* is assignable.
name: rlc_series
title: Series RLC circuit, damping injection on the capacitor
source: "series RLC PCH model (textbook); design not from a paper"
parameters: {L: 0.1, C: 0.01, Rr: 2.0, ra: 5.0, Vd: 3.0}
assume:
  positive: [L, C, Rr, ra, Vd]
states: [phi, q]
H: "phi^2/(2*L) + q^2/(2*C)"
J: [[0, -1], [1, 0]]
R: [["Rr", 0], [0, 0]]
g: [[1], [0]]
design:
  J_d: [[0, -1], [1, 0]]
  R_d: [["Rr", 0], [0, "ra"]]
  equilibrium: {phi: 0, q: "C*Vd"}
