# Probe: two non-commuting operators in 3 variables; [X1, X2] = d/dz, closure rank 3.
name: probe_noncommuting
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["1", "0", "y"]
      rhs: "0"
    - coefficients: ["0", "1", "0"]
      rhs: "0"
expect: {status: solved, invariants: 0}
