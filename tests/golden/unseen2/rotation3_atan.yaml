# Linear, three variables: rotation in (x, y) advancing in z (a helix field):
#   y u_x - x u_y + u_z = x^2 + y^2.
# Known answer u = z (x^2 + y^2) + Phi(x^2 + y^2, z - atan(x/y)): the second invariant
# needs an inverse trigonometric function (the characteristics are helices).
name: rotation3_atan
source: "own construction (helical characteristics)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["y", "-x", "1"]
      rhs: "x^2 + y^2"
