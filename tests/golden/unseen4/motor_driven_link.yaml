# Single-link robot arm (a pendulum) driven by a DC motor with its electrical dynamics, PCH
# form (electrically driven manipulators, e.g. Ortega, Loria, Nicklasson & Sira-Ramirez,
# Passivity-based Control of Euler-Lagrange Systems, 1998; PCH restatement own):
#   x = (lam, q, p) armature flux, link angle (0 = hanging), momentum,
#   H = lam^2/(2L) + p^2/(2 Jl) + m g l (1 - cos(q)),
#   J = [[0, 0, -K], [0, 0, 1], [K, -1, 0]],  R = diag(Ra, 0, b),  g = e1 (armature voltage).
# Design (own): a state-dependent electromechanical coupling alpha(q) = K + kap cos(q) in J_d,
#   J_d = [[0, 0, -alpha], [0, 0, 1], [alpha, -1, 0]],  R_d = R.
# Matching PDEs (g_perp rows e2', e3', SymPy):
#   Ha_p = 0,   (K + kap cos(q)) Ha_lam - Ha_q - b Ha_p = -kap cos(q) lam/L.
# KNOWN ANSWER (checked with SymPy): 1 invariant  lam + K q + kap sin(q);  particular
#   H_a = (kap/L) (lam sin(q) - K cos(q) + kap sin(q)^2/2).
# Equilibrium: q* = qd (arm held against gravity), p* = 0, current i* = m g l sin(qd)/K.
# Gradient condition holds and the restricted Hessian is positive at these values
# (SymPy/mpmath): assignable.
name: motor_driven_link
title: Electrically driven single-link arm, angle-dependent electromechanical coupling
source: "electrically driven link (Ortega et al. 1998 type), PCH restatement and design own"
parameters: {L: 0.05, Jl: 0.02, m: 0.5, g: 9.81, l: 0.3, K: 0.5, Ra: 2.0, b: 0.01, kap: 0.2, qd: 0.7}
assume:
  positive: [L, Jl, m, g, l, K, Ra, b, kap, qd]
states: [lam, q, p]
let:
  alpha: "K + kap*cos(q)"
H: "lam^2/(2*L) + p^2/(2*Jl) + m*g*l*(1 - cos(q))"
J: [[0, 0, "-K"], [0, 0, 1], ["K", -1, 0]]
R: [["Ra", 0, 0], [0, 0, 0], [0, 0, "b"]]
g: [[1], [0], [0]]
design:
  J_d: [[0, 0, "-alpha"], [0, 0, 1], ["alpha", -1, 0]]
  R_d: [["Ra", 0, 0], [0, 0, 0], [0, 0, "b"]]
  equilibrium: {lam: "L*m*g*l*sin(qd)/K", q: "qd", p: 0}
