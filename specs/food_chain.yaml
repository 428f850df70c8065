# Third-order food chain (populations x1, x2, x3 > 0), the paper's final design:
# R_d = I, J1 = 0, J2 = f = -1, J3 = g = 0.
# ERRATA: the second matching row is misprinted in the paper; the correct one (J1 = 0,
# J3 = g) is -K2 + g K3 = -x1 x2 - x2 + x2 x3 + 1 - g.  With this design the two matching PDEs
# are INCOMPATIBLE (the operators commute but X_A(b) - X_B(a) = x1 + x2 (1 + f) != 0); the
# paper's printed H_a = Phi(x1 - x3) + x2^2/2 + x2^2 (x1 - x3)/2 - x2 solves only the second row.
# Expected status: incompatible.  See food_chain_alt.yaml for a solvable design.
name: food_chain
title: Third-order food-chain system (paper's design, incompatible)
source: "Harandi & Taghirad, Sec. IV-C"
parameters:
  x1s: 1.0       # equilibrium: x2* = 1, x3* = x1* + 1 (open-loop equilibria with u = 2 x3*)
assume:
  positive: [x1s]
states: [x1, x2, x3]
H: "x1 + x2 + x3"
J: [[0, "x1*x2", 0], ["-x1*x2", 0, "x2*x3"], [0, "-x2*x3", 0]]
R: [["x1", 0, 0], [0, "x2", 0], [0, 0, "x3"]]
g: [[0], [0], [1]]
let:
  J1: "0"
  J2: "-1"       # f(x1) = -1
  J3: "0"        # g(x2) = 0
design:
  J_d: [[0, "J1", "J2"], ["-J1", 0, "J3"], ["-J2", "-J3", 0]]
  R_d: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  equilibrium: {x1: "x1s", x2: 1, x3: "x1s + 1"}

# What `idapbc solve` must report (checked by tests/golden/check_solution.py).
expect: {status: incompatible}
