name: p
pde:
  equations:
    - coefficients: ["y", "-x"]
      rhs: "0"
