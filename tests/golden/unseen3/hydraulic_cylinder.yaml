# Single-chamber hydraulic cylinder against a spring, PCH in the stored fluid volume nu
# (pressure P = nu/Ch, Ch hydraulic capacitance), piston position y and momentum p:
#   H = nu^2/(2Ch) + k y^2/2 + p^2/(2m),
#   nu' = Q - A y' - cl P,  y' = p/m,  p' = A P - k y - b p/m,
#   J = [[0,0,-A],[0,0,1],[A,-1,0]], R = diag(cl, 0, b), input flow Q: g = (1,0,0)'.
# (Own PCH restatement of the standard valve-cylinder model, e.g. Merritt, Hydraulic Control
# Systems, 1967; Kugi, Non-linear Control Based on Physical Models, 2001.)
# Design: the hydraulic-mechanical coupling A is enlarged to A + alpha in J_d, R_d = R.
# Matching PDEs (g_perp rows e2', e3'; SymPy): Ha_p = 0 and
#   (A + alpha) Ha_nu - Ha_y - b Ha_p = -alpha nu/Ch.
# Known answer: 1 invariant nu + (A + alpha) y; particular H_a = -alpha nu^2/(2 Ch (A + alpha)).
# Equilibrium y* = yd, p* = 0, A P* = k yd, i.e. nu* = Ch k yd/A. Assignability not checked.
name: hydraulic_cylinder
title: Hydraulic cylinder with spring load, enlarged hydraulic coupling
source: "valve-cylinder model (Merritt 1967), PCH restated; design not from a paper"
parameters: {Ch: 0.002, k: 100.0, m: 2.0, A: 0.01, cl: 0.0001, b: 5.0, alpha: 0.02, yd: 0.1}
assume:
  positive: [Ch, k, m, A, cl, b, alpha, yd]
states: [nu, y, p]
H: "nu^2/(2*Ch) + k*y^2/2 + p^2/(2*m)"
J: [[0, 0, "-A"], [0, 0, 1], ["A", -1, 0]]
R: [["cl", 0, 0], [0, 0, 0], [0, 0, "b"]]
g: [[1], [0], [0]]
design:
  J_d: [[0, 0, "-(A + alpha)"], [0, 0, 1], ["A + alpha", -1, 0]]
  R_d: [["cl", 0, 0], [0, 0, 0], [0, 0, "b"]]
  equilibrium: {nu: "Ch*k*yd/A", y: "yd", p: 0}
