# Found by tests/property (seed 2, problem 2): an invariant whose coefficients are irrational
# (log(x1) - 2/sqrt(44)*atan((6*x2 - 2)/sqrt(44)), from the partial fraction of
# 1/(3*x2^2 - 2*x2 + 4)) made the tidy-up of invariants call GiNaC::gcd on sqrt(44):
# "internal error: gcd: arguments must be polynomials over the rationals" (exit 4).
name: irrational_content
source: "tests/property regression"
pde:
  variables: [x1, x2]
  equations:
    - coefficients: ["x1", "3*x2^2 - 2*x2 + 4"]
      rhs: "x1"
expect: {status: solved, invariants: 1}
