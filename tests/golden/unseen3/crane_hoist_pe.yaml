# Overhead (gantry) crane with a hoisted load: q = (x, l, th) trolley position, cable length,
# swing angle from the downward vertical; trolley mass mc, payload mp, hoist drum equivalent
# mass mh; actuated: trolley force and hoist force (e.g. the model in Sun, Fang et al.,
# IEEE TIE 2012 family of crane papers, restated; Lagrangian derived here):
#   M = [[mc + mp, mp sin th, mp l cos th], [mp sin th, mp + mh, 0], [mp l cos th, 0, mp l^2]],
#   V = -mp g l cos(th), G = [e1, e2].
# Potential shaping only, M_d = M (J_2 = 0). PE-PDE (G_perp = e3'): dV_d/dth = dV/dth.
# Known answer: V_d = -mp g l cos(th) + Phi(x, l): 2 invariants x, l.
# Equilibrium (xd, ld, 0): Phi_l = mp g there, Phi convex in (x, l); the th-curvature is
# mp g ld > 0: assignable.
name: crane_hoist_pe
title: Gantry crane with hoisting, potential shaping only
source: "gantry crane with variable cable length (textbook Lagrangian); design not from a paper"
parameters: {mc: 5.0, mp: 1.0, mh: 0.5, g: 9.81, xd: 1.0, ld: 0.8}
assume:
  positive: [mc, mp, mh, g, xd, ld]
mechanical:
  q: [x, l, th]
  M: [["mc + mp", "mp*sin(th)", "mp*l*cos(th)"], ["mp*sin(th)", "mp + mh", 0], ["mp*l*cos(th)", 0, "mp*l^2"]]
  V: "-mp*g*l*cos(th)"
  G: [[1, 0], [0, 1], [0, 0]]
design:
  equilibrium: {x: "xd", l: "ld", th: 0}
