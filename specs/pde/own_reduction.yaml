# Method 5: x2 - x1^2/2 is an invariant; on its level sets the pair (x1, x3) closes.
name: own_reduction
source: "idapbc: own case for method 5 (reduction)"
pde:
  variables: [x1, x2, x3, x4]
  equations:
    - coefficients: ["1", "x1", "x2", "x3"]
      rhs: "x1"
expect: {status: solved, invariants: 3}
