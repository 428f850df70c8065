# Found by tests/property (seed 1, problem 661): a constant log(2) in the right-hand side
# reached GiNaC::rem in the undetermined-coefficient ansatz (its reduction modulo r^2 = h for
# the sqrt atom): "internal error: rem: arguments must be polynomials over the rationals"
# (exit 4).
name: irrational_constant_ansatz
source: "tests/property regression"
pde:
  variables: [x, y]
  equations:
    - coefficients: ["1", "0"]
      rhs: "log(2)*sqrt(x + y^2) + 1/sqrt(x + y^2)"
expect: {status: solved, invariants: 1}
