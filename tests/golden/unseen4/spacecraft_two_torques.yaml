# Rigid spacecraft with only two control torques (axes 1 and 2), Euler's equations in PCH form
# with the angular momenta p = (p1, p2, p3) as states (underactuated attitude rate control,
# e.g. Krishnan, Reyhanoglu & McClamroch, Automatica 1994; PCH form as in van der Schaft &
# Jeltsema, Port-Hamiltonian Systems Theory, 2014, rigid-body example; restated):
#   H = p1^2/(2 I1) + p2^2/(2 I2) + p3^2/(2 I3),  p' = p x grad H + (tau1, tau2, 0)',
#   J(p) = [[0, -p3, p2], [p3, 0, -p1], [-p2, p1, 0]],  R = 0,  g = [e1, e2].
# Design (own): the third row of J is rescaled, J_d13 = sg1 p2, J_d23 = -sg2 p1 (skew),
#   R_d = diag(r1, r2, 0) (damping on the actuated axes).
# Matching PDE (g_perp = e3', SymPy):
#   -sg1 p2 Ha_p1 + sg2 p1 Ha_p2 = ((sg1 - 1)/I1 + (1 - sg2)/I2) p1 p2.
# KNOWN ANSWER (checked with SymPy): 2 invariants  sg2 p1^2 + sg1 p2^2,  p3;  particular
#   H_a = (1 - sg1)/sg1 p1^2/(2 I1) + (1 - sg2)/sg2 p2^2/(2 I2),
#   so H_d = p1^2/(2 sg1 I1) + p2^2/(2 sg2 I2) + p3^2/(2 I3) + Phi(sg2 p1^2 + sg1 p2^2, p3).
# Equilibrium: a pure spin about the unactuated axis, p* = (0, 0, hs). With sg1, sg2 > 0 and
# Phi = -hs p3/I3 + a quadratic in p3, H_d has a strict minimum there: assignable.
name: spacecraft_two_torques
title: Rigid spacecraft with two torques, rescaled gyroscopic interconnection
source: "rigid-body Euler equations in PCH form (van der Schaft & Jeltsema 2014; Krishnan, Reyhanoglu, McClamroch 1994); design own"
parameters: {I1: 2.0, I2: 1.5, I3: 1.0, sg1: 2.0, sg2: 0.5, r1: 1.0, r2: 1.0, hs: 1.0}
assume:
  positive: [I1, I2, I3, sg1, sg2, r1, r2, hs]
states: [p1, p2, p3]
H: "p1^2/(2*I1) + p2^2/(2*I2) + p3^2/(2*I3)"
J: [[0, "-p3", "p2"], ["p3", 0, "-p1"], ["-p2", "p1", 0]]
R: [[0, 0, 0], [0, 0, 0], [0, 0, 0]]
g: [[1, 0], [0, 1], [0, 0]]
design:
  J_d: [[0, "-p3", "sg1*p2"], ["p3", 0, "-sg2*p1"], ["-sg1*p2", "sg2*p1", 0]]
  R_d: [["r1", 0, 0], [0, "r2", 0], [0, 0, 0]]
  equilibrium: {p1: 0, p2: 0, p3: "hs"}
