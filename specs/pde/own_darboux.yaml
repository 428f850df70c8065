# Darboux polynomials, a system in three variables: translations T and dilations D of the line
# acting on three points,
#   u_x + u_y + u_z = 0,   x u_x + y u_y + z u_z = 1.
# [T, D] = T, so the closure has rank 2 and there is 1 invariant. It is rational, not
# polynomial: the differences x - y, y - z are Darboux polynomials (T F = 0, D F = F), and the
# product of powers with zero cofactor sum is (x - y)/(y - z). The right sides are met by a
# sum of their logarithms: u = log(x - y) (T log(x - y) = 0, D log(x - y) = 1).
name: own_darboux
source: "idapbc: own case for Darboux polynomials (a rational invariant of a system)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["1", "1", "1"]
      rhs: "0"
    - coefficients: ["x", "y", "z"]
      rhs: "1"
expect: {status: solved, invariants: 1}
