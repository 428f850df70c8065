# Euler-type linear equation in three variables with a symbolic parameter n:
#   x u_x + y u_y + z u_z = n u + x y z.
# Known answer (n != 3): u = x*y*z/(3 - n) + x^n Phi(y/x, z/x): 2 invariants
# (y/x, z/x) and the particular x*y*z/(3 - n) (plus the u-linear part). Read as a quasi-linear
# equation in (x, y, z, u) the implicit answer has 3 invariants:
#   Phi(y/x, z/x, (u - x*y*z/(3 - n))/x^n) = 0.
name: euler3_param
source: "textbook: homogeneous functions / Euler's theorem (own instance)"
parameters: {n: 2}
assume:
  nonzero: [n]
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["x", "y", "z"]
      rhs: "n*u + x*y*z"
