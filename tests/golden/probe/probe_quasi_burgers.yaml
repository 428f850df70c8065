# Probe: inviscid Burgers u_t + u u_x = 0; invariants u and x - u t.
name: probe_quasi_burgers
pde:
  variables: [t, x]
  equations:
    - coefficients: ["1", "u"]
      rhs: "0"
