# Method 2: the pair (x, y) is an exact ODE (2xy + 1) dy + (y^2 + 2x) dx = 0; z has a zero coefficient.
name: own_closed_pair_exact
source: "idapbc: own case for method 2 (closed pair, exact ODE)"
pde:
  variables: [x, y, z, w]
  equations:
    - coefficients: ["2*x*y + 1", "-(y^2 + 2*x)", "0", "2*x*y + 1"]
      rhs: "2*x*y + 1"
expect: {status: solved, invariants: 3}
