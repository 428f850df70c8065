# A system whose operators do not commute: [X1, X2] = d/dx3 is not in their span, so the
# closure has rank 3 and there is 4 - 3 = 1 invariant (x4), not 4 - 2 = 2.
name: own_system_closure
source: "idapbc: own case for systems (Lie closure)"
pde:
  variables: [x1, x2, x3, x4]
  equations:
    - coefficients: ["1", "0", "x2", "0"]
      rhs: "x2"
    - coefficients: ["0", "1", "0", "0"]
      rhs: "x1"
expect: {status: solved, invariants: 1}
