# Three masses in a chain on a horizontal line, wall spring k1 at mass 1, springs k2 (1-2)
# and a hardening spring k3, h (2-3); only mass 1 is actuated (a standard one-actuator
# chain, e.g. the benchmark families in Khalil, Nonlinear Systems, restated):
#   M = diag(m1, m2, m3), V = k1 q1^2/2 + k2 (q2 - q1)^2/2 + k3 (q3 - q2)^2/2 + h (q3 - q2)^4/4,
#   G = (1, 0, 0)'. Potential energy shaping only: M_d = M (KE matching trivial, J_2 = 0).
# PE-PDEs (G_perp rows e2', e3'): dV_d/dq2 = dV/dq2, dV_d/dq3 = dV/dq3.
# Known answer: V_d = V + Phi(q1), one invariant q1.
# Equilibrium q* = (d, d, d): dV/dq2 = dV/dq3 = 0 there, Phi'(d) = -k1 d, and V + Phi is
# convex for Phi'' >= 0: assignable.
name: spring_chain3_pe
title: Three-mass spring chain, one actuator, potential shaping only
source: "textbook mass-spring chain; design not from a paper"
parameters: {m1: 1.0, m2: 0.5, m3: 0.8, k1: 4.0, k2: 2.0, k3: 3.0, h: 1.0, d: 0.2}
assume:
  positive: [m1, m2, m3, k1, k2, k3, h, d]
mechanical:
  q: [q1, q2, q3]
  M: [["m1", 0, 0], [0, "m2", 0], [0, 0, "m3"]]
  V: "k1*q1^2/2 + k2*(q2 - q1)^2/2 + k3*(q3 - q2)^2/2 + h*(q3 - q2)^4/4"
  G: [[1], [0], [0]]
design:
  equilibrium: {q1: "d", q2: "d", q3: "d"}
