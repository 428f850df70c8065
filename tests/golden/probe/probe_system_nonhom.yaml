# Probe: two commuting operators with a bracket-compatible rhs, u = x^2*y + log(z).
name: probe_system_nonhom
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["x", "0", "z"]
      rhs: "2*x^2*y + 1"
    - coefficients: ["0", "y", "0"]
      rhs: "x^2*y"
