# Method 2: the pair (x1, x2) closes as a linear ODE dx2/dx1 = a*x2 + x1 (integrating factor exp(-a x1)).
name: own_closed_pair_linear
source: "idapbc: own case for method 2 (closed pair, linear ODE)"
parameters: {a: 2}
pde:
  variables: [x1, x2, x3]
  equations:
    - coefficients: ["1", "a*x2 + x1", "x3"]
      rhs: "exp(x1)"
expect: {status: solved, invariants: 2}
