# Linear, six variables, exponential/logarithmic first integrals and two parameters: the
# stationary Liouville (transport) equation of a projectile with linear air drag k and
# gravity g (phase space x, y, z, vx, vy, vz; e.g. Goldstein, Classical Mechanics, Liouville's
# theorem; projectile with linear drag in any mechanics text), with u the time of flight:
#   vx u_x + vy u_y + vz u_z - k vx u_vx - k vy u_vy - (g + k vz) u_vz = 1.
# Along the motion vx = c exp(-k t), x + vx/k and y + vy/k are constant, and t = -log(vx)/k + c.
# KNOWN ANSWER (checked with SymPy; vx > 0): 5 invariants
#   x + vx/k,  y + vy/k,  vy/vx,  (vz + g/k)/vx,  z + vz/k - g log(vx)/k^2;
#   particular  -log(vx)/k;  u = -log(vx)/k + Phi(the five invariants).
name: drag_projectile_steady
source: "projectile with linear drag, stationary Liouville equation (mechanics textbook), restated"
parameters: {k: 0.3, g: 9.81}
assume:
  positive: [k, g]
pde:
  variables: [x, y, z, vx, vy, vz]
  equations:
    - coefficients: ["vx", "vy", "vz", "-k*vx", "-k*vy", "-(g + k*vz)"]
      rhs: "1"
