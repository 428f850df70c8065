name: p
pde:
  variables: [x, y]
  equations:
    - coefficients: ["y", "-x"]
      rhs: "0"
design:
  equilibrium: {x: 0, y: 0}
