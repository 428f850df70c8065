# An incompatible system of two equations in one unknown:
#   u_x + z u_y = y,   u_z = 0.
# [d/dz, d/dx + z d/dy] = d/dy: applying d/dz to the first gives u_y = 0, so u_x = y, and
# then u_xy = 1 contradicts u_y = 0. Known answer: no solution (incompatible).
name: system_incompatible
source: "own construction (non-commuting operators, Frobenius closure)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["1", "z", "0"]
      rhs: "y"
    - coefficients: ["0", "0", "1"]
      rhs: "0"
