# Furuta (rotary inverted) pendulum, point-mass pendulum model (e.g. Fantoni & Lozano,
# Non-linear Control for Underactuated Mechanical Systems, 2002): q = (ph, th) arm and
# pendulum angle (th from the upright), arm actuated:
#   M = [[J0 + m1 (L0^2 + l1^2 sin^2 th), m1 L0 l1 cos th], [m1 L0 l1 cos th, J1 + m1 l1^2]],
#   V = m1 g l1 cos(th), G = (1, 0)'.
# A CONSTANT M_d = [[a1, a2], [a2, a3]]: the KE matching needs the quadratic form
# d/dth (p' M^-1 p) to vanish on the line (M_d^-1 p)_1 = 0, i.e. v' (dM/dth) v = 0 with
# v = M^-1 (a2, a3)'; that is m1 l1 sin(th) (2 l1 cos(th) v1^2 - 2 L0 v1 v2), not identically 0.
# Known answer: incompatible (no J_2 makes the KE matching hold), as for the cart-pole.
name: furuta_const_md
title: Furuta pendulum with a constant M_d (KE matching fails)
source: "Fantoni & Lozano 2002 (model); not from an IDA-PBC paper"
parameters: {J0: 0.01, J1: 0.002, m1: 0.1, L0: 0.2, l1: 0.15, g: 9.81, a1: 1.0, a2: 0.2, a3: 0.3}
assume:
  positive: [J0, J1, m1, L0, l1, g, a1, a2, a3]
mechanical:
  q: [ph, th]
  M: [["J0 + m1*(L0^2 + l1^2*sin(th)^2)", "m1*L0*l1*cos(th)"], ["m1*L0*l1*cos(th)", "J1 + m1*l1^2"]]
  V: "m1*g*l1*cos(th)"
  G: [[1], [0]]
design:
  M_d: [["a1", "a2"], ["a2", "a3"]]
  equilibrium: {ph: 0, th: 0}
