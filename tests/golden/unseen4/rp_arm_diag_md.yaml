# Underactuated RP arm / pendulum with a sliding mass: a passive revolute joint th (measured
# from the upright) carrying a rod (mass m0, centre l0) and a mass m that slides along it,
# driven by a force on the prismatic joint r (ball-and-beam-like, with the roles of the joints
# exchanged; e.g. the variable-length / telescopic pendulum studies; Lagrangian own):
#   M = diag(I0 + m r^2, m),  V = (m r + m0 l0) g cos(th),  G = (0, 1)'.
# M depends only on the actuated r, so a constant M_d satisfies the KE matching with J_2 = 0.
# Design: M_d = diag(a1, a2). PE-PDE (G_perp = (1, 0), SymPy):
#   (a1/(I0 + m r^2)) Vd_th = -(m r + m0 l0) g sin(th)   (= G_perp grad V).
# KNOWN ANSWER (checked with SymPy): 1 invariant  r;  particular
#   V_d = (I0 + m r^2)(m r + m0 l0) g cos(th)/a1;  V_d = (that) + Phi(r).
# Equilibrium upright, th* = 0, r* = rd: the th-curvature of V_d is
# -(I0 + m rd^2)(m rd + m0 l0) g/a1 < 0 and Phi(r) cannot change it: NOT assignable (the
# hanging position th = Pi would be).
name: rp_arm_diag_md
title: RP arm (pendulum with an actuated sliding mass), constant diagonal M_d, upright
source: "pendulum with a sliding mass (Lagrangian own); design not from a paper"
parameters: {I0: 0.05, m: 0.5, m0: 1.0, l0: 0.4, g: 9.81, a1: 2.0, a2: 1.0, rd: 0.5}
assume:
  positive: [I0, m, m0, l0, g, a1, a2, rd]
mechanical:
  q: [th, r]
  M: [["I0 + m*r^2", 0], [0, "m"]]
  V: "(m*r + m0*l0)*g*cos(th)"
  G: [[0], [1]]
design:
  M_d: [["a1", 0], [0, "a2"]]
  equilibrium: {th: 0, r: "rd"}
