# Acrobot-type planar two-link arm moving in a HORIZONTAL plane (no gravity), passive shoulder
# q1 restrained by a torsion spring ks, actuated elbow q2 (Spong's acrobot inertia matrix,
# Spong, IEEE Control Systems Magazine 1995; the elastic passive joint and the horizontal
# plane are own choices):
#   M = [[c1 + c2 + 2 c3 cos(q2), c2 + c3 cos(q2)], [c2 + c3 cos(q2), c2]],  V = ks q1^2/2,
#   G = (0, 1)'.
# M depends only on the actuated q2, so a constant M_d satisfies the KE matching (J_2 = 0).
# Design: M_d = [[2a, a], [a, a3]] (positive definite for a3 > a/2); the ratio 2 makes the
# characteristic direction integrable in closed form. PE-PDE (G_perp = (1, 0), SymPy):
#   a (c2 - c3 cos q2) Vd_q1 + a (c1 - c2) Vd_q2 = ks q1 (c1 c2 - c3^2 cos(q2)^2).
# KNOWN ANSWER (checked with SymPy; c1 != c2): 1 invariant
#   xi = q1 - (c2 q2 - c3 sin(q2))/(c1 - c2);  particular V_d = ks G(xi, q2)/(a (c1 - c2)^2) with
#   G = int_0^q2 (c1 c2 - c3^2 cos(s)^2) ((c1 - c2) xi + c2 s - c3 sin(s)) ds
#     = (c1 - c2) xi (c1 c2 q2 - c3^2 (q2/2 + sin(2 q2)/4))
#       + c2 (c1 c2 q2^2/2 - c3^2 (q2^2/4 + q2 sin(2 q2)/4 + cos(2 q2)/8 - 1/8))
#       - c3 (c1 c2 (1 - cos q2) - c3^2 (1 - cos(q2)^3)/3)   (elementary);
#   V_d = (that) + Phi(xi).
# Equilibrium q* = 0: the restricted Hessian is positive at these values (SymPy/mpmath,
# about 0.084): assignable.
name: elastic_acrobot_const_md
title: Horizontal acrobot-type arm with an elastic passive shoulder, constant M_d
source: "acrobot inertia matrix (Spong, IEEE CSM 1995); horizontal plane, spring and design own"
parameters: {c1: 0.5, c2: 0.2, c3: 0.15, ks: 2.0, a: 1.0, a3: 1.0}
assume:
  positive: [c1, c2, c3, ks, a, a3]
mechanical:
  q: [q1, q2]
  M: [["c1 + c2 + 2*c3*cos(q2)", "c2 + c3*cos(q2)"], ["c2 + c3*cos(q2)", "c2"]]
  V: "ks*q1^2/2"
  G: [[0], [1]]
design:
  M_d: [["2*a", "a"], ["a", "a3"]]
  equilibrium: {q1: 0, q2: 0}
