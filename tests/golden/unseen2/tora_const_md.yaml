# TORA (translational oscillator with a rotational actuator; Bupp, Bernstein & Coppola 1998;
# Jankovic, Fontaine & Kokotovic 1996), horizontal plane: q = (z, th), cart on a spring k,
# eccentric rotor (mass m2, eccentricity e, inertia I) driven by the torque:
#   M = [[m1 + m2, m2 e cos(th)], [m2 e cos(th), I + m2 e^2]], V = k z^2/2, G = (0, 1)'.
# M depends only on the actuated angle, so a CONSTANT M_d satisfies the KE matching with
# J_2 = 0. Design M_d = diag(a1, a3). With c1 = m1 + m2, c3 = I + m2 e^2 the PE-PDE is
#   c3 dV_d/dz - m2 e cos(th) dV_d/dth = k z (c1 c3 - m2^2 e^2 cos^2 th)/a1  (times det M/a1).
# Known answer (SymPy): invariant z + (c3/(m2 e)) log((1 + sin th)/cos th), particular
#   V_d = k c1 z^2/(2 a1) + k m2 e z sin(th)/a1 - k c3 log(cos th)/a1,
# positive definite at q* = 0 already (Hessian k/a1 [[c1, m2 e], [m2 e, c3]] > 0): assignable.
name: tora_const_md
title: TORA with a constant diagonal M_d
source: "TORA benchmark (Bupp, Bernstein, Coppola 1998); IDA-PBC design not from a paper"
parameters: {m1: 1.0, m2: 0.2, e: 0.1, I: 0.005, k: 5.0, a1: 2.0, a3: 0.5}
assume:
  positive: [m1, m2, e, I, k, a1, a3]
mechanical:
  q: [z, th]
  M: [["m1 + m2", "m2*e*cos(th)"], ["m2*e*cos(th)", "I + m2*e^2"]]
  V: "k*z^2/2"
  G: [[0], [1]]
design:
  M_d: [["a1", 0], [0, "a3"]]
  equilibrium: {z: 0, th: 0}
