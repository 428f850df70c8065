# DC motor driving a fan or propeller with a quadratic load torque cd w^2 (speed-dependent
# damping in the PCH structure matrix; fan/pump loads in e.g. Mohan, Electric Drives, 2003;
# PCH form own): x = (lam, p) armature flux L i and rotor momentum Jm w (w > 0),
#   H = lam^2/(2L) + p^2/(2 Jm),  J = [[0, -K], [K, 0]],  R = diag(Ra, cd p/Jm),  g = e1,
#   (R22 H_p = cd w^2 is the load torque).
# Design (own): enlarged coupling, J_d = [[0, -(K + kap)], [K + kap, 0]], R_d = R.
# Matching PDE (g_perp = e2', SymPy):
#   (K + kap) Ha_lam - (cd p/Jm) Ha_p = -kap lam/L.
# KNOWN ANSWER (checked with SymPy; p > 0): 1 invariant  lam + (K + kap) (Jm/cd) log(p);
#   particular  H_a = -kap lam^2/(2 L (K + kap)).
# Equilibrium: speed wd, p* = Jm wd, i* = cd wd^2/K (lam* = L cd wd^2/K). grad(H + H_a) is
# parallel to grad(invariant) there (by the torque balance) and H + H_a is convex:
# assignable.
name: dc_fan_drive
title: DC motor with a quadratic (fan) load, enlarged electromechanical coupling
source: "DC drive with fan load (Mohan, Electric Drives); PCH form and design own"
parameters: {L: 0.002, Jm: 0.001, K: 0.05, Ra: 0.5, cd: 0.00001, kap: 0.1, wd: 200.0}
assume:
  positive: [L, Jm, K, Ra, cd, kap, wd]
states: [lam, p]
H: "lam^2/(2*L) + p^2/(2*Jm)"
J: [[0, "-K"], ["K", 0]]
R: [["Ra", 0], [0, "cd*p/Jm"]]
g: [[1], [0]]
design:
  J_d: [[0, "-(K + kap)"], ["K + kap", 0]]
  R_d: [["Ra", 0], [0, "cd*p/Jm"]]
  equilibrium: {lam: "L*cd*wd^2/K", p: "Jm*wd"}
