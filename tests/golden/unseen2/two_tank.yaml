# Two cascaded tanks with laminar (linear) flow resistances, PCH in the stored volumes
# (mass-balance PCH as in Ortega, van der Schaft, Maschke, Escobar, Automatica 2002, and
# Johnsen & Allgower, ACC 2007): tank 1 is a V-shaped trough (area A1 h, volume
# x1 = A1 h1^2/2), tank 2 is cylindrical (x2 = A2 h2); pump flow u into tank 1.
#   H = (2/3) x1 sqrt(2 x1/A1) + x2^2/(2 A2)  (potential energy / (rho g)), grad H = (h1, h2),
#   x1' = u - (h1 - h2)/r12,  x2' = (h1 - h2)/r12 - h2/r2,
#   J = 0, R = [[1/r12, -1/r12], [-1/r12, 1/r12 + 1/r2]] >= 0, g = (1, 0)', g_perp = (0, 1).
# Design: J_d = [[0, j], [-j, 0]], R_d = R. Matching PDE:
#   (1/r12 - j) K1 - (1/r12 + 1/r2) K2 = j sqrt(2 x1/A1).
# Known answer: invariant (1/r12 + 1/r2) x1 + (1/r12 - j) x2, particular
#   H_a = j/(1/r12 - j) * (2/3) x1 sqrt(2 x1/A1).
# Equilibrium h2* = hs, h1* = hs (1 + r12/r2): x1* = A1 h1*^2/2, x2* = A2 hs; assignable
# (needs 1 - j r12 > 0).
name: two_tank
title: Two cascaded tanks (mass-balance PCH) with an added interconnection
source: "mass-balance PCH (Ortega et al., Automatica 2002); this model and design are own"
parameters: {A1: 0.5, A2: 1.0, r12: 1.0, r2: 2.0, j: 0.5, hs: 1.0}
assume:
  positive: [A1, A2, r12, r2, j, hs]
states: [x1, x2]
H: "2*x1*sqrt(2*x1/A1)/3 + x2^2/(2*A2)"
J: [[0, 0], [0, 0]]
R: [["1/r12", "-1/r12"], ["-1/r12", "1/r12 + 1/r2"]]
g: [[1], [0]]
design:
  J_d: [[0, "j"], ["-j", 0]]
  R_d: [["1/r12", "-1/r12"], ["-1/r12", "1/r12 + 1/r2"]]
  equilibrium: {x1: "A1*(hs*(1 + r12/r2))^2/2", x2: "A2*hs"}
