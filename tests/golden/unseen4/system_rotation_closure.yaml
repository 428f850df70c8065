# A compatible system of two equations in one unknown, four variables (x, y, z, t): the
# infinitesimal rotation about the x axis, and the rotation about the y axis combined with a
# time shift (angular-momentum operators, any quantum/classical mechanics text; own system):
#   z u_y - y u_z = -y,
#   -z u_x + x u_z + u_t = x + 1.
# The bracket of the two fields is (up to sign) the rotation about the z axis; since
# x L1 + y L2 + z L3 = 0, the closure contains d/dt and has rank 3: 4 - 3 = 1 invariant
# (not 4 - 2 = 2). u = t + z solves both equations, so the system is compatible.
# KNOWN ANSWER (checked with SymPy): 1 invariant  x^2 + y^2 + z^2;  particular  t + z;
#   u = t + z + Phi(x^2 + y^2 + z^2).
name: system_rotation_closure
source: "own system built from the rotation generators (angular momentum algebra)"
pde:
  variables: [x, y, z, t]
  equations:
    - coefficients: ["0", "z", "-y", "0"]
      rhs: "-y"
    - coefficients: ["-z", "0", "x", "1"]
      rhs: "x + 1"
