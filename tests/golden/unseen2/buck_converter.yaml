# Buck (step-down) DC-DC converter, averaged PCH model (e.g. Ortega, van der Schaft,
# Mareels, Maschke, IEEE CSM 2001; Sira-Ramirez & Silva-Ortigoza 2006):
#   x1 = L i_L (inductor flux), x2 = C v_C (capacitor charge), u = duty ratio,
#   x1' = -x2/C + E u,  x2' = x1/L - x2/(Rl C).
# J = [[0,-1],[1,0]], R = diag(0, 1/Rl) >= 0, g = [E, 0]', g_perp = [0, 1].
# Design: J_d = [[0, -(1+j)], [1+j, 0]] (extra coupling j), R_d = diag(ra, 1/Rl).
# Matching PDE (row 2): (1 + j) K1 - K2/Rl = -j x1/L.
# Known answer: invariant x1 + (1 + j) Rl x2, particular H_a = -j x1^2/(2 L (1 + j)).
# Equilibrium (output voltage Vd): x1* = L Vd/Rl, x2* = C Vd; grad H_d(x*) = 0 is reachable
# with a Phi linear in the invariant and H_d is convex for j > -1, so x* is assignable.
name: buck_converter
title: Buck converter, IDA-PBC with an added interconnection
source: "averaged buck model (Ortega et al., IEEE CSM 2001); design not from a paper"
parameters: {L: 0.01, C: 0.001, Rl: 10.0, E: 12.0, Vd: 6.0, j: 0.5, ra: 1.0}
assume:
  positive: [L, C, Rl, E, Vd, j, ra]
states: [x1, x2]
H: "x1^2/(2*L) + x2^2/(2*C)"
J: [[0, -1], [1, 0]]
R: [[0, 0], [0, "1/Rl"]]
g: [["E"], [0]]
design:
  J_d: [[0, "-(1 + j)"], ["1 + j", 0]]
  R_d: [["ra", 0], [0, "1/Rl"]]
  equilibrium: {x1: "L*Vd/Rl", x2: "C*Vd"}
