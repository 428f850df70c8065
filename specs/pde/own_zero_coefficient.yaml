# Method 1: a variable with zero coefficient is an invariant (x1), then a closed pair.
name: own_zero_coefficient
source: "idapbc: own case for method 1 (zero coefficients)"
pde:
  variables: [x1, x2, x3]
  equations:
    - coefficients: ["0", "1", "x1"]
      rhs: "x1"
expect: {status: solved, invariants: 2}
