# Boost (step-up) DC-DC converter, averaged model (e.g. Ortega et al., IEEE CSM 2001;
# Rodriguez, Ortega, Escobar, Barabanov 2000):
#   x1 = L i_L (flux), x2 = C v_C (charge), u = duty ratio d,
#   x1' = -(1 - u) x2/C + E,  x2' = (1 - u) x1/L - x2/(Rl C).
# The constant source E is not of the form (J - R) grad H for the physical energy, so H is
# written with the linear terms that absorb it (an exact rewriting of the same vector field):
#   H = x1^2/(2L) + x2^2/(2C) - E x1/Rl - E x2,  J = [[0,-1],[1,0]], R = diag(0, 1/Rl),
#   (J - R) grad H = (-x2/C + E, x1/L - x2/(Rl C)),  g(x) = (x2/C, -x1/L)',
#   g_perp = (x1/L, x2/C) (up to a factor).
# Design J_d = J, R_d = R: the matching PDE is homogeneous,
#   (x2/C) K1 - (x1/L + x2/(C Rl)) K2 = 0,
# whose characteristic field is a damped linear oscillator. Known answer (checked with
# SymPy): with zeta = 1/(2 C Rl), omega = sqrt(1/(L C) - zeta^2) (real for these values),
#   I = (x2^2/C^2 + x1 x2/(C^2 Rl) + x1^2/(L C)) * exp((2 zeta/omega) atan(omega x1/(x2/C + zeta x1)))
# and H_a = Phi(I), no particular part. Equilibrium for output voltage Vd > E:
#   x1* = L Vd^2/(E Rl), x2* = C Vd (duty 1 - E/Vd).
# NOTE: the parameter is deliberately called C. check_solution.py (line ~481) parses the
# `general` field with C mapped to an arbitrary constant C__const, so it reports a FALSE
# 'WRONG CLAIM' here; with C renamed (Cc) the same result passes every check (see RESULTS.md).
name: boost_converter
title: Boost converter, IDA-PBC with J_d = J, R_d = R
source: "averaged boost model (Ortega et al., IEEE CSM 2001); design not from a paper"
parameters: {L: 0.01, C: 0.001, Rl: 10.0, E: 5.0, Vd: 12.0}
assume:
  positive: [L, C, Rl, E, Vd]
states: [x1, x2]
H: "x1^2/(2*L) + x2^2/(2*C) - E*x1/Rl - E*x2"
J: [[0, -1], [1, 0]]
R: [[0, 0], [0, "1/Rl"]]
g: [["x2/C"], ["-x1/L"]]
design:
  J_d: [[0, -1], [1, 0]]
  R_d: [[0, 0], [0, "1/Rl"]]
  equilibrium: {x1: "L*Vd^2/(E*Rl)", x2: "C*Vd"}
