# Time functions (X tau = 1), four variables: a rotation in (x, y) at the rate w, advancing in z,
# with v decaying at the rate b along the way:
#   -w y u_x + w x u_y + u_z - b v u_v = x^2 + y^2.
# No pair closes except (x, y), which gives x^2 + y^2; z is a time function (X z = 1), so is
# the angle atan(y/x)/w and so is -log(v)/b: their differences are the other two invariants,
# z - atan(y/x)/w and v exp(b z). The right side is an invariant, so u = (x^2 + y^2) z.
name: own_time_functions
source: "idapbc: own case for the time functions (helical characteristics, an angle invariant)"
parameters: {w: 2, b: 3}
pde:
  variables: [x, y, z, v]
  equations:
    - coefficients: ["-w*y", "w*x", "1", "-b*v"]
      rhs: "x^2 + y^2"
expect: {status: solved, invariants: 3}
