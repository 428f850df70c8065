# Method 3, integrable but not exact (Sneddon's staged method): X = grad psi1 x grad psi2 with
# psi1 = (x - z)/(y - z) and psi2 = x^2 + y^2 + z^2. No pair closes; the undetermined
# coefficients find psi2, but psi1 is no polynomial and psi2 is linear in no variable (no
# reduction). The multipliers (y - z, z - x, x - y) give sum lambda_i P_i = 0 with a form that
# is not exact but passes the curl test X . curl X = 0; holding one variable fixed, the staged
# method integrates it. The right side is P_1, so u = x is a particular solution.
name: own_staged
source: "idapbc: own case for method 3 (Pfaffian form integrable, not exact)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["y^2 + z^2 - x*y - x*z", "x^2 + z^2 - x*y - y*z", "x^2 + y^2 - x*z - y*z"]
      rhs: "y^2 + z^2 - x*y - x*z"
expect: {status: solved, invariants: 2}
