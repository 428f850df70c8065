# Method 3/4: no pair closes; the multipliers (1, 1, 1) and (x, y, z) give exact Pfaffian
# combinations (curl test 0): invariants x + y + z and x^2 + y^2 + z^2 (Sneddon's classic example).
name: own_multipliers
source: "idapbc: own case for methods 3-4 (multipliers, undetermined coefficients)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["y - z", "z - x", "x - y"]
      rhs: "0"
expect: {status: solved, invariants: 2}
