# Magnetic levitation with the rational inductance model L(th) = L1 + L0 a/(a + th)
# (th = air gap, measured downward; e.g. Woodson & Melcher; used in many maglev papers),
# instead of the k/(1 - th) model of the shipped maglev spec. States (lam, th, p):
#   H = lam^2/(2 L(th)) + p^2/(2m) - m g th,   1/L(th) = (a + th)/(L1 (a + th) + L0 a),
#   J = [[0,0,0],[0,0,1],[0,-1,0]], R = diag(r, 0, 0), g = (1, 0, 0)', voltage input.
#   Force balance: p' = lam^2 L'(th)/(2 L^2) + m g, L' < 0 (attraction), gravity down.
# Design (Ortega, van der Schaft, Maschke, Escobar, Automatica 2002, Sec. 5, with a CONSTANT
# coupling alpha): J_d = [[0,0,-alpha],[0,0,1],[alpha,-1,0]], R_d = R.
# Matching PDEs: K3 = 0 and alpha K1 - K2 = -alpha lam (a + th)/(L1 (a + th) + L0 a).
# Known answer (SymPy): invariant lam + alpha th; a particular part
#   H_a = alpha (2 L1 th (L0 a alpha + L1 (alpha th + lam)) - L1^2 alpha th^2
#         - 2 L0 a (L0 a alpha + L1 a alpha + L1 (alpha th + lam)) log(L0 a + L1 a + L1 th))/(2 L1^3)
# (elementary, with a logarithm). Equilibrium: th* = th0, p* = 0,
#   lam* = (L1 (a + th0) + L0 a) sqrt(2 m g/(L0 a)).
name: maglev_rational_inductance
title: Magnetic levitation, rational inductance, constant alpha
source: "Ortega et al., Automatica 2002 (design structure); inductance model not in the paper"
parameters: {L0: 0.05, L1: 0.02, a: 0.005, m: 0.1, g: 9.81, r: 1.0, alpha: 2.0, th0: 0.01}
assume:
  positive: [L0, L1, a, m, g, r, alpha, th0]
states: [lam, th, p]
H: "lam^2*(a + th)/(2*(L1*(a + th) + L0*a)) + p^2/(2*m) - m*g*th"
J: [[0, 0, 0], [0, 0, 1], [0, -1, 0]]
R: [["r", 0, 0], [0, 0, 0], [0, 0, 0]]
g: [[1], [0], [0]]
design:
  J_d: [[0, 0, "-alpha"], [0, 0, 1], ["alpha", -1, 0]]
  R_d: [["r", 0, 0], [0, 0, 0], [0, 0, 0]]
  equilibrium: {lam: "(L1*(a + th0) + L0*a)*sqrt(2*m*g/(L0*a))", th: "th0", p: 0}
