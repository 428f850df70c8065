# Quasi-linear in three variables: first integrals in (x, y, z, u), implicit general solution.
name: own_quasilinear
source: "idapbc: own case for quasi-linear equations"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["1", "1", "u"]
      rhs: "0"
expect: {status: solved, invariants: 3}
