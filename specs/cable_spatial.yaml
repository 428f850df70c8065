# Underactuated spatial cable-driven robot: two cables from A1 = (0,0,0) and A2 = (b,0,0) to a
# point mass; gravity along -y (V = m g y), z is the out-of-plane swing.
# ERRATA: M_d12 = M_d13 = 0 (the paper's "undefined" entries DO appear in the potential-energy
# PDE unless they are zero).  M_d22 = y^2/2 + k1, M_d33 = z^2/2 + k2 (k1, k2 > 0); M_d23 is left
# unknown here: the kinetic-energy PDE determines it (M_d23 = y z/2 + c0 solves it, the paper
# takes c0 = 0; the paper's intermediate step before M_d23 = yz/2 drops a factor 1/2).
# After M_d23 = y z/2 the PE-PDE is -m^2 g z = -k1 z dV_d/dy + k2 y dV_d/dz (up to scaling),
# invariants x and k2 y^2 + k1 z^2, particular V_d = m^2 g y/k1.
name: cable_spatial
title: Underactuated spatial cable-driven robot (total energy shaping)
source: "Harandi & Taghirad, Sec. IV-E"
parameters: {m: 1.0, g: 9.81, b: 2.0, k0: 1.0, k1: 1.0, k2: 1.0}
assume:
  positive: [m, g, b, k0, k1, k2]
unknowns:
  Md23: [y, z]
let:
  l1: "sqrt(x^2 + y^2 + z^2)"
  l2: "sqrt((x - b)^2 + y^2 + z^2)"
mechanical:
  q: [x, y, z]
  M: [["m", 0, 0], [0, "m", 0], [0, 0, "m"]]
  V: "m*g*y"
  G: [["x/l1", "(x - b)/l2"], ["y/l1", "y/l2"], ["z/l1", "z/l2"]]
design:
  M_d: [["k0", 0, 0], [0, "y^2/2 + k1", "Md23(y, z)"], [0, "Md23(y, z)", "z^2/2 + k2"]]
  # natural equilibria q* = [x*, y*, 0]; the mass hangs below the anchors (y* < 0)
  equilibrium: {x: "b/2", y: -1, z: 0}

# What `idapbc solve` must report (checked by tests/golden/check_solution.py).
expect: {status: solved, invariants: 2}
