# Method 3 (multiplier combinations): X = grad(a log x + b log y + c log z) x grad(x + y + z),
# cleared of denominators. No pair closes; x + y + z is found by undetermined coefficients,
# but x^a y^b z^c is no polynomial for symbolic a, b, c. The multipliers
# (a/x, b/y, c/z) give sum lambda_i P_i = 0 and an exact form (curl 0): the invariant
# a log x + b log y + c log z. The right side is P_1, so u = x is a particular solution.
name: own_multipliers_log
source: "idapbc: own case for method 3 (logarithmic multipliers, symbolic exponents)"
parameters: {a: 1.5, b: 2, c: 0.5}
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["x*(b*z - c*y)", "y*(c*x - a*z)", "z*(a*y - b*x)"]
      rhs: "x*(b*z - c*y)"
expect: {status: solved, invariants: 2}
