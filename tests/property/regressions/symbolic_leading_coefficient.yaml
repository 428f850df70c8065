# Found by tests/property under LeakSanitizer (seed 1, problem 33): partial fractions of
# x2^3/(1 + c x2)^3 (c standing for an invariant) called GiNaC::quo/rem, which take
# polynomials over the rationals only and returned a `fail` object for the leading
# coefficient c^3; the quadrature went on with it (GiNaC objects leaked, and the particular
# solution was not found: status partial). Now divided over the parameters' field.
name: symbolic_leading_coefficient
source: "tests/property regression"
pde:
  variables: [x1, x2]
  equations:
    - coefficients: ["1", "-x2^2/2"]
      rhs: "(x1*x2^2 + 4*x2)/x1^3"
expect: {status: solved, invariants: 1}
