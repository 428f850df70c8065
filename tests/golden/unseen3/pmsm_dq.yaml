# Permanent-magnet synchronous motor in the rotor (d, q) frame, PCH form (Petrovic, Ortega,
# Stankovic, IEEE TCST 2001 use this structure; restated here, no load torque):
#   x = (Ld id, Lq iq, Jm w), H = x1^2/(2Ld) + x2^2/(2Lq) + x3^2/(2Jm),
#   J = [[0, 0, np x2], [0, 0, -np (x1 + Pm)], [-np x2, np (x1 + Pm), 0]], R = diag(Rs, Rs, B),
#   inputs vd, vq: g = [e1, e2], g_perp = (0, 0, 1). (Checked with SymPy: this gives
#   Ld id' = -Rs id + np w Lq iq + vd, Lq iq' = -Rs iq - np w (Ld id + Pm) + vq,
#   Jm w' = np (Pm iq + (Ld - Lq) id iq) - B w.)
# Design: J_d = J, R_d = R (only the energy is reshaped). Matching PDE (homogeneous):
#   -np x2 Ha_x1 + np (x1 + Pm) Ha_x2 - B Ha_x3 = 0.
# Known answer (SymPy): 2 invariants (x1 + Pm)^2 + x2^2 and x3 + (B/np) atan(x2/(x1 + Pm));
# particular 0. Equilibrium id* = 0, w* = wd, iq* = B wd/(np Pm). Assignability not checked.
name: pmsm_dq
title: PMSM in dq coordinates, energy reshaping with the natural interconnection
source: "PMSM PCH model (Petrovic, Ortega, Stankovic 2001 structure); design not from a paper"
parameters: {Ld: 0.005, Lq: 0.006, Jm: 0.001, np: 4, Pm: 0.1, Rs: 0.4, B: 0.002, wd: 50.0}
assume:
  positive: [Ld, Lq, Jm, np, Pm, Rs, B, wd]
states: [x1, x2, x3]
H: "x1^2/(2*Ld) + x2^2/(2*Lq) + x3^2/(2*Jm)"
J: [[0, 0, "np*x2"], [0, 0, "-np*(x1 + Pm)"], ["-np*x2", "np*(x1 + Pm)", 0]]
R: [["Rs", 0, 0], [0, "Rs", 0], [0, 0, "B"]]
g: [[1, 0], [0, 1], [0, 0]]
design:
  J_d: [[0, 0, "np*x2"], [0, 0, "-np*(x1 + Pm)"], ["-np*x2", "np*(x1 + Pm)", 0]]
  R_d: [["Rs", 0, 0], [0, "Rs", 0], [0, 0, "B"]]
  equilibrium: {x1: 0, x2: "Lq*B*wd/(np*Pm)", x3: "Jm*wd"}
