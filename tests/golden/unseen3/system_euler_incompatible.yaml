# An incompatible system, non-commuting operators whose closure stays of rank 2:
#   u_x + u_y + u_z = 1,   x u_x + y u_y + z u_z = 0.
# With X1 = d_x + d_y + d_z and the Euler operator X2, [X1, X2] = X1, so a solution needs
# X1 f2 - X2 f1 = f1, i.e. 0 = 1. (Equivalently: u homogeneous of degree 0 has X1 u of
# degree -1, never the constant 1.) Known answer: incompatible, no solution.
name: system_euler_incompatible
source: "own construction (non-commuting operators, compatibility with [X1, X2] = X1)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["1", "1", "1"]
      rhs: "1"
    - coefficients: ["x", "y", "z"]
      rhs: "0"
