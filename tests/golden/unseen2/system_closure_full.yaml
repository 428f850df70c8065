# A compatible system whose operators do not commute and whose closure has full rank:
#   u_x + z u_y = 2 x + z,   u_z = z.
# [d/dz, d/dx + z d/dy] = d/dy, so there are 0 invariants; known answer
# u = x^2 + y + z^2/2 + C (a constant).
name: system_closure_full
source: "own construction (non-commuting operators, full-rank closure)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["1", "z", "0"]
      rhs: "2*x + z"
    - coefficients: ["0", "0", "1"]
      rhs: "z"
