# Cart-pole (cart actuated), pendulum angle theta from the upright.  A CONSTANT M_d
# cannot satisfy the kinetic-energy matching because M depends on theta: eliminating
# J_2 leaves one condition proportional to
#   (a1 a3 - a2^2) sin(theta) P1(theta) P2(theta) / (m_c + m_p sin^2 theta)^4
# (SymPy), which is not identically zero for these values.  Expected: incompatible.
name: cart_pole_const_md
title: Cart-pole with a constant desired inertia (KE matching fails)
source: "cart-pole model as in Acosta, Ortega, Astolfi, Mahindrakar, IEEE TAC 2005; not in the paper"
parameters: {m_c: 1.0, m_p: 0.1, l: 0.5, g: 9.81, a1: 2.0, a2: 0.3, a3: 0.2}
assume:
  positive: [m_c, m_p, l, g, a1, a2, a3]
mechanical:
  q: [x, theta]
  M: [["m_c + m_p", "m_p*l*cos(theta)"], ["m_p*l*cos(theta)", "m_p*l^2"]]
  V: "m_p*g*l*cos(theta)"
  G: [[1], [0]]
design:
  M_d: [[a1, a2], [a2, a3]]
  equilibrium: {x: 0, theta: 0}
expect: {status: incompatible, invariants: 0}
