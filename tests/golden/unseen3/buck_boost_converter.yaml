# Buck-boost DC-DC converter, averaged model (Sira-Ramirez & Silva-Ortigoza, Control Design
# Techniques in Power Electronics Devices, 2006; inverted output taken positive):
#   x1 = L i, x2 = C v, u = duty ratio,
#   x1' = -(1 - u) x2/C + u E,  x2' = (1 - u) x1/L - x2/(Rl C).
# PCH: H = x1^2/(2L) + x2^2/(2C), J = [[0,-1],[1,0]], R = diag(0, 1/Rl),
#   g(x) = (x2/C + E, -x1/L)' (checked with SymPy), g_perp = (x1/L, x2/C + E).
# Design: J_d = J, R_d = diag(ra, 1/Rl) (damping injected on the inductor).
# Matching PDE (SymPy):
#   (x2/C + E - ra x1/L) Ha_x1 - (x1/L + x2/(C Rl) + E/Rl) Ha_x2 = ra x1^2/L^2.
# Known answer: 1 invariant, a first integral of the affine linear field in (x1, x2 + C E); at
# these values its eigenvalues are complex (-100 +- 316 i), so the invariant is a quadratic form
# times exp(c atan(...)), not algebraic. Particular (SymPy, quadratic):
#   H_a = -ra (L x1^2 + C Rl (Rl + ra) x1^2 + 2 L Rl x1 x2 + L Rl^2 x2^2
#          + 2 C E L Rl x1 + 2 C E L Rl^2 x2) / (2 L (Rl + ra) (C Rl ra + L)).
# Equilibrium output voltage Vd: x2* = C Vd, x1* = L Vd (Vd + E)/(E Rl). Assignability not checked.
name: buck_boost_converter
title: Buck-boost converter, damping injection on the inductor
source: "averaged buck-boost model (Sira-Ramirez & Silva-Ortigoza 2006); design not from a paper"
parameters: {L: 0.01, C: 0.001, Rl: 10.0, E: 12.0, ra: 1.0, Vd: 20.0}
assume:
  positive: [L, C, Rl, E, ra, Vd]
states: [x1, x2]
H: "x1^2/(2*L) + x2^2/(2*C)"
J: [[0, -1], [1, 0]]
R: [[0, 0], [0, "1/Rl"]]
g: [["x2/C + E"], ["-x1/L"]]
design:
  J_d: [[0, -1], [1, 0]]
  R_d: [["ra", 0], [0, "1/Rl"]]
  equilibrium: {x1: "L*Vd*(Vd + E)/(E*Rl)", x2: "C*Vd"}
