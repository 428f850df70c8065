# MEMS optical switch: x = [position, momentum, charge]; physical constraint x1 > 0.
# ERRATA: the rows K2 = 0 and -K1 - b K2 + alpha K3 = -alpha x3/(c1 (x1 + c0)) are right.
# WRONG in the paper: Phi(..., x2) (Phi may not depend on x2, since K2 = 0 is a matching row),
# and the printed particular solution, which is right only for beta = 1; a correct one is
# H_a = -(x3 + beta x1)^2/(2 c0 c1) - beta^2 x1/c1.
name: mems_switch
title: Micro electro-mechanical optical switch
source: "Harandi & Taghirad, Sec. IV-B"
parameters:
  m: 0.001       # actuator mass
  a1: 1.0        # spring terms (a1, a2 > 0)
  a2: 0.5
  b: 0.2         # resistive constants (b, r > 0)
  r: 10.0
  c0: 0.5        # capacitive elements (c0, c1 > 0)
  c1: 2.0
  beta: 1.5      # design constant in alpha = beta*(x1 + c0)/x1 (deliberately != 1, see ERRATA)
  x1s: 0.8       # the chosen equilibrium position x1* > 0
assume:
  positive: [m, a1, a2, b, r, c0, c1, x1s]
states: [x1, x2, x3]
H: "x2^2/(2*m) + a1*x1^2/2 + a2*x1^4/4 + x3^2/(2*c1*(x1 + c0))"
J: [[0, 1, 0], [-1, 0, 0], [0, 0, 0]]
R: [[0, 0, 0], [0, b, 0], [0, 0, "1/r"]]
g: [[0], [0], ["1/r"]]
let:
  alpha: "beta*(x1 + c0)/x1"
design:
  J_d: [[0, 1, 0], [-1, 0, "alpha"], [0, "-alpha", 0]]
  R_d: [[0, 0, 0], [0, b, 0], [0, 0, "1/r"]]
  # open-loop equilibria: x2* = 0, x3* = (c0 + x1*) sqrt(2 c1 x1* (a1 + a2 x1*^2))
  equilibrium: {x1: "x1s", x2: 0, x3: "(c0 + x1s)*sqrt(2*c1*x1s*(a1 + a2*x1s^2))"}

# What `idapbc solve` must report (checked by tests/golden/check_solution.py).
expect: {status: solved, invariants: 1}
