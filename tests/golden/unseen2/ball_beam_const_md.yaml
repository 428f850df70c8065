# Ball and beam, normalized model of Ortega, Spong, Gomez-Estern, Blankenstein, IEEE TAC
# 2002, Sec. on the ball and beam: q = (r, th) (ball position, beam angle),
#   M = diag(1, Lb^2 + r^2), V = g r sin(th), G = (0, 1)' (torque on the beam).
# Here a CONSTANT DIAGONAL M_d = diag(a1, a3) (not the paper's design).
# KE matching: G_perp = (1, 0); d/dr (p' M^-1 p) = -2 r p2^2/(Lb^2 + r^2)^2 is cancelled by a
# J_2 = [[0, j], [-j, 0]] with j = a3 r p2/(Lb^2 + r^2)^2, so the KE part is compatible
# (with a2 != 0 it would not be).
# PE-PDE: a1 dV_d/dr = g sin(th). Known answer: V_d = g r sin(th)/a1 + Phi(th), invariant th.
# At q* = 0 the Hessian of V_d is [[0, g/a1], [g/a1, Phi'']]: indefinite for every Phi, so the
# equilibrium is NOT assignable (the tool should say so, with a reason).
name: ball_beam_const_md
title: Ball and beam with a constant diagonal M_d (equilibrium not assignable)
source: "Ortega et al., IEEE TAC 2002 (model); M_d choice not in the paper"
parameters: {Lb: 1.0, g: 9.81, a1: 2.0, a3: 1.0}
assume:
  positive: [Lb, g, a1, a3]
mechanical:
  q: [r, th]
  M: [[1, 0], [0, "Lb^2 + r^2"]]
  V: "g*r*sin(th)"
  G: [[0], [1]]
design:
  M_d: [["a1", 0], [0, "a3"]]
  equilibrium: {r: 0, th: 0}
