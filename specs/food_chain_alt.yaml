# Third-order food chain, the solvable alternative design from ERRATA.md:
# R_d = I, J1 = 0, J2 = -1, J3 = -(x1^2 + 2 x1 x2 - 2 x2 x3 + 2 x2 - 2)/2.
# H_a = x1^2/2 - x1^2 x2/2 - 2 x1 solves both matching rows (checked by substitution).
# The two homogeneous operators do not commute and their bracket is not in their span, so there
# are no invariants: H_a is unique up to a constant and H_d = H + H_a has no curvature in x3,
# so no Phi can make the equilibrium a strict minimum (the controller stage must say so).
name: food_chain_alt
title: Third-order food-chain system (alternative solvable design)
source: "Harandi & Taghirad, Sec. IV-C (alternative design, ERRATA.md)"
parameters:
  x1s: 1.0
assume:
  positive: [x1s]
states: [x1, x2, x3]
H: "x1 + x2 + x3"
J: [[0, "x1*x2", 0], ["-x1*x2", 0, "x2*x3"], [0, "-x2*x3", 0]]
R: [["x1", 0, 0], [0, "x2", 0], [0, 0, "x3"]]
g: [[0], [0], [1]]
let:
  J1: "0"
  J2: "-1"
  J3: "-(x1^2 + 2*x1*x2 - 2*x2*x3 + 2*x2 - 2)/2"
design:
  J_d: [[0, "J1", "J2"], ["-J1", 0, "J3"], ["-J2", "-J3", 0]]
  R_d: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  equilibrium: {x1: "x1s", x2: 1, x3: "x1s + 1"}

# What `idapbc solve` must report (checked by tests/golden/check_solution.py).
expect: {status: solved, invariants: 0}
