name: p
pde:
  variables: [x, y]
  equations:
    - coefficients: ["y", "-x", "1"]
      rhs: "0"
