# Cart-pole (cart actuated) with M_d = [[a1, a2 cos(theta)], [a2 cos(theta), Md22(theta)]]
# (structure of Acosta, Ortega, Astolfi & Mahindrakar, IEEE TAC 2005).  Eliminating J_2 the
# KE condition is linear in Md22 (SymPy):
#   (m_c + m_p sin^2) Md22' - 2 m_p sin cos Md22 + 2 a2 l m_p sin cos = 0,
# so Md22 = a2 l + C (m_c + m_p sin(theta)^2); C = 0 gives M_d > 0 at theta = 0 iff
# a2 > 0 and a1 l > a2.
name: cart_pole_unknown_md22
title: Cart-pole, total energy shaping with one unknown entry of M_d
source: "Acosta et al., IEEE TAC 2005 (structure of M_d); not in the paper"
parameters: {m_c: 1.0, m_p: 0.1, l: 0.5, g: 9.81, a1: 2.0, a2: 0.3}
assume:
  positive: [m_c, m_p, l, g, a1, a2]
unknowns:
  Md22: [theta]
mechanical:
  q: [x, theta]
  M: [["m_c + m_p", "m_p*l*cos(theta)"], ["m_p*l*cos(theta)", "m_p*l^2"]]
  V: "m_p*g*l*cos(theta)"
  G: [[1], [0]]
design:
  M_d: [[a1, "a2*cos(theta)"], ["a2*cos(theta)", "Md22(theta)"]]
  equilibrium: {x: 0, theta: 0}
expect: {status: solved, invariants: 1}
