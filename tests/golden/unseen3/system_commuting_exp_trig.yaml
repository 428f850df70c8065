# A compatible system of two equations in one unknown, three variables:
#   u_x + y u_z = y + exp(x),   u_y + x u_z = x + cos(y).
# [X1, X2] = 0 and X1 f2 - X2 f1 = 1 - 1 = 0 (compatible). Invariant z - x y (3 - 2 = 1).
# Known answer (SymPy): u = z + exp(x) + sin(y) + Phi(z - x y).
name: system_commuting_exp_trig
source: "own construction (commuting operators, compatible)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["1", "0", "y"]
      rhs: "y + exp(x)"
    - coefficients: ["0", "1", "x"]
      rhs: "x + cos(y)"
