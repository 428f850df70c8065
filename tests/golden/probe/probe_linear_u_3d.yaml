# Probe: linear in u in three variables: u_x + u_y + u_z = u + x.
name: probe_linear_u_3d
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["1", "1", "1"]
      rhs: "u + x"
