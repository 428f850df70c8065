name: p
pde:
  variables: [x, y]
  equations:
    - coefficients: ["y", "-x"]
