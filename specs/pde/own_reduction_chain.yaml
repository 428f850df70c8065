# Reduction, several variables eliminated in turn: a chain of integrators,
#   u_x1 + x1 u_x2 + x2 u_x3 + x3 u_x4 + x4 u_x5 = x1.
# Only (x1, x2) closes: x1^2 - 2 x2. The pair (x1, x3) closes on that invariant's level sets
# (x2 = (x1^2 - c)/2), giving an invariant cubic in x1; the pair (x1, x4) needs x3 and then x2
# eliminated, (x1, x5) needs x4, x3 and x2: each invariant found serves the next. The right
# side is P_1 times x1: u = x1^2/2 is a particular solution.
name: own_reduction_chain
source: "idapbc: own case for the reduction on several level sets (a chain of integrators)"
pde:
  variables: [x1, x2, x3, x4, x5]
  equations:
    - coefficients: ["1", "x1", "x2", "x3", "x4"]
      rhs: "x1"
expect: {status: solved, invariants: 4}
