# Rational and logarithmic coefficients with parameters; the pair integrates to logs.
name: own_log_rational
source: "idapbc: own case for rational/log quadrature"
parameters: {a: 1.5, b: 0.5}
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["x", "a*y", "b*z"]
      rhs: "log(x)"
expect: {status: solved, invariants: 2}
