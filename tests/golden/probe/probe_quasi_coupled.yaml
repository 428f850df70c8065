# Probe: quasi-linear, coefficients and rhs depend on u: x u_x + u u_y = y  (invariants exist:
# characteristic system dx/x = dy/u = du/y gives u^2 - y^2 and (u + y)/x).
name: probe_quasi_coupled
pde:
  variables: [x, y]
  equations:
    - coefficients: ["x", "u"]
      rhs: "y"
