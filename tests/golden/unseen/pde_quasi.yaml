name: pde_quasi
pde:
  variables: [x, y]
  unknown: w
  equations:
    - coefficients: ["w", "x/w"]
      rhs: "w^2 + 1/x"
    - coefficients: ["1", "0"]
      rhs: "y"
