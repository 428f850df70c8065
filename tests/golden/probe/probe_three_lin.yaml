# Probe: x u_x + y u_y + z u_z = 2 u (Euler, homogeneous of degree 2), quasi-linear form.
name: probe_three_lin
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["x", "y", "z"]
      rhs: "2*u"
