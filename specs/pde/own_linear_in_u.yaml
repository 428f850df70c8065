# Linear in u: x u_x + y u_y = 2 u (homogeneous functions of degree 2), as a quasi-linear equation.
name: own_linear_in_u
source: "idapbc: own case for R = a(x) u + b(x)"
pde:
  variables: [x, y]
  equations:
    - coefficients: ["x", "y"]
      rhs: "2*u"
expect: {status: solved, invariants: 1}
