# Found by tests/property (seed 1, problem 191): the field's rows, over the common
# denominator x1^b*(x3 - 2*x1)^b, are complex at most random points; the numeric rank took
# three points only and, when none was real, reported closure_rank 0 (expected_invariants 3
# instead of 2) in about 2 of 3 runs.  Known invariants: a*x2^2 + x1, x1*exp(a*(2*x1 - x3)).
name: rank_at_complex_points
source: "tests/property regression"
parameters: {a: null, b: null}
pde:
  variables: [x1, x2, x3]
  equations:
    - coefficients: ["2*a*x1*x2", "-x1", "4*a*x1*x2 + 2*x2"]
      rhs: "(-4*a*b*x1*x2^2*(-2*x1 + x3)^b + 2*a*b*x2^2*x3*(-2*x1 + x3)^b + 2*b*x1^b*x2^2 - 2*x1^2*x1^b - 2*x1^2*(-2*x1 + x3)^b + x1*x1^b*x3 + x1*x3*(-2*x1 + x3)^b)/(2*x1*x1^b*(-2*x1 + x3)^b - x1^b*x3*(-2*x1 + x3)^b)"
expect: {invariants: 2}
