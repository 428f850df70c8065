# Probe: non-commuting pair with bracket in span, incompatible rhs.
# X1 = d/dx + y d/dz, X2 = d/dy; [X1, X2] = -d/dz: not in span -> closure rank 3, rhs f1 = 0, f2 = x
# Compatibility: u_y = x, u_x + y u_z = 0, and u_z from the bracket: [X1,X2]u = X1 f2 - X2 f1 = 1
# so u_z = -1: u = x*y - z + c? check X1: y + y*(-1) = 0 ok. X2: x ok. So COMPATIBLE, u = x*y - z.
name: probe_incompatible3
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["1", "0", "y"]
      rhs: "0"
    - coefficients: ["0", "1", "0"]
      rhs: "x"
expect: {status: solved, invariants: 0}
