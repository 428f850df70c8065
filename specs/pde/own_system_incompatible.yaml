# Commuting operators whose right-hand sides violate X1 f2 - X2 f1 = 0: incompatible,
# obstruction -x3 (up to sign).
name: own_system_incompatible
source: "idapbc: own case for systems (compatibility)"
pde:
  variables: [x1, x2, x3]
  equations:
    - coefficients: ["1", "0", "0"]
      rhs: "x2*x3"
    - coefficients: ["0", "1", "0"]
      rhs: "0"
expect: {status: incompatible}
