# Planar vertical take-off and landing (PVTOL) aircraft with the rolling-moment/lateral-force
# coupling eps (Hauser, Sastry & Meyer, Automatica 1992; restated with mass m and inertia Jt):
#   q = (x, y, th),  M = diag(m, m, Jt),  V = m g y,
#   G = [[-sin(th), eps cos(th)], [cos(th), eps sin(th)], [0, 1]]  (thrust, rolling moment).
# Potential energy shaping only: M_d = M (M constant, so the KE matching holds with J_2 = 0).
# G_perp = (cos(th), sin(th), -eps). PE-PDE (SymPy; the tool may scale it):
#   cos(th) Vd_x + sin(th) Vd_y - eps Vd_th = m g sin(th).
# KNOWN ANSWER (checked with SymPy): 2 invariants  x + sin(th)/eps,  y - cos(th)/eps
#   (the coordinates of the centre of oscillation); particular  V_d = m g y;
#   V_d = m g y + Phi(x + sin(th)/eps, y - cos(th)/eps).
# Equilibrium q* = 0 (hover): the gradient condition fixes Phi_2 = -m g, and the Hessian
# restricted to the kernel of the invariants' Jacobian is -m g eps/(1 + eps^2) < 0 for
# eps > 0: NOT assignable with M_d = M (it would be for eps < 0).
name: pvtol_pe
title: PVTOL aircraft, potential energy shaping only
source: "PVTOL model (Hauser, Sastry, Meyer, Automatica 1992); design M_d = M"
parameters: {m: 1.0, Jt: 0.1, g: 9.81, eps: 0.2}
assume:
  positive: [m, Jt, g, eps]
mechanical:
  q: [x, y, th]
  M: [["m", 0, 0], [0, "m", 0], [0, 0, "Jt"]]
  V: "m*g*y"
  G: [["-sin(th)", "eps*cos(th)"], ["cos(th)", "eps*sin(th)"], [0, 1]]
design:
  equilibrium: {x: 0, y: 0, th: 0}
