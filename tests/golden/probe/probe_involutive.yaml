# Probe: two commuting operators in 4 variables, compatible rhs: u = x*y + z*w solves both.
name: probe_involutive
pde:
  variables: [x, y, z, w]
  equations:
    - coefficients: ["1", "0", "0", "0"]
      rhs: "y"
    - coefficients: ["0", "0", "1", "0"]
      rhs: "w"
