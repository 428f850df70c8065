# Surface vessel (hovercraft-like) in the horizontal plane with added mass, one surge thruster
# along the heading and a yaw moment, held by a linear mooring spring (vessel models as in
# Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control, 2011, restated in the
# inertial frame; Coriolis terms come from the Lagrangian): q = (x, y, psi),
#   M = [[m11 cos^2 + m22 sin^2, (m11 - m22) sin cos, 0], [(m11 - m22) sin cos,
#        m11 sin^2 + m22 cos^2, 0], [0, 0, m33]]  (R(psi) diag(m11, m22) R(psi)', 2x2 block),
#   V = km (x^2 + y^2)/2,  G = [[cos(psi), 0], [sin(psi), 0], [0, 1]].
# Potential energy shaping only: M_d = M (J_2 = 0). G_perp = (-sin(psi), cos(psi), 0).
# PE-PDE (SymPy; the tool may scale it):  -sin(psi) Vd_x + cos(psi) Vd_y = km (y cos(psi) - x sin(psi)).
# KNOWN ANSWER (checked with SymPy): 2 invariants  psi,  x cos(psi) + y sin(psi);
#   particular  V_d = V;  V_d = km (x^2 + y^2)/2 + Phi(psi, x cos(psi) + y sin(psi)).
# Equilibrium q* = 0: the mooring gives curvature km in x and y, Phi shapes psi: assignable.
# (Without the mooring, V = 0, no Phi could give y-curvature: Brockett's obstruction.)
name: moored_vessel_pe
title: Moored surface vessel with added mass, surge thrust and yaw moment, potential shaping
source: "surface vessel with added mass (Fossen 2011), inertial-frame Lagrangian; design M_d = M"
parameters: {m11: 10.0, m22: 15.0, m33: 2.0, km: 3.0}
assume:
  positive: [m11, m22, m33, km]
mechanical:
  q: [x, y, psi]
  M: [["m11*cos(psi)^2 + m22*sin(psi)^2", "(m11 - m22)*sin(psi)*cos(psi)", 0], ["(m11 - m22)*sin(psi)*cos(psi)", "m11*sin(psi)^2 + m22*cos(psi)^2", 0], [0, 0, "m33"]]
  V: "km*(x^2 + y^2)/2"
  G: [["cos(psi)", 0], ["sin(psi)", 0], [0, 1]]
design:
  equilibrium: {x: 0, y: 0, psi: 0}
