# Underactuated planar cable-driven robot: a bar of half-length a (pose x, y, theta), cable 1
# from A1 = (0,0) to the point (x,y) - a (cos theta, sin theta), cable 2 from A2 = (b,0) to
# (x,y) + a (cos theta, sin theta).  G is the transpose of the paper's G^T; its rows are the unit
# cable directions and the moment arms, which fixes l1, l2 as the two cable lengths below.
# Potential shaping only (M_d = M).
# ERRATA: the PE-PDE (42) and the first invariant
# (4 a cos(theta) - 2 b) x + 4 a sin(theta) y - 2 a b cos(theta) are right; the paper's second
# invariant x^2 + y^2 - b x/2 - a b cos(theta)/2 is WRONG, an invariant is
# x^2 + y^2 - b x - a b cos(theta).  Particular part V_d = m g y.
name: cable_planar
title: Underactuated planar cable-driven robot (potential energy shaping)
source: "Harandi & Taghirad, Sec. IV-F"
parameters: {m: 1.0, Iz: 0.05, g: 9.81, a: 0.1, b: 2.0}
assume:
  positive: [m, Iz, g, a, b]
let:
  l1: "sqrt((x - a*cos(theta))^2 + (y - a*sin(theta))^2)"
  l2: "sqrt((x - b + a*cos(theta))^2 + (y + a*sin(theta))^2)"
mechanical:
  q: [x, y, theta]
  M: [["m", 0, 0], [0, "m", 0], [0, 0, "Iz"]]
  V: "m*g*y"
  G:
    - ["(x - a*cos(theta))/l1", "(x - b + a*cos(theta))/l2"]
    - ["(y - a*sin(theta))/l1", "(y + a*sin(theta))/l2"]
    - ["(-a*cos(theta)*(y - a*sin(theta)) + a*sin(theta)*(x - a*cos(theta)))/l1",
       "(a*cos(theta)*(y + a*sin(theta)) - a*sin(theta)*(x - b + a*cos(theta)))/l2"]
design:
  # on the equilibrium manifold -2xy cos + by cos + ab sin cos + 2x^2 sin - 2bx sin = 0:
  # theta = 0, x = b/2 and any y; the bar hangs below the anchors (y < 0)
  equilibrium: {x: "b/2", y: -1, theta: 0}

# What `idapbc solve` must report (checked by tests/golden/check_solution.py).
expect: {status: solved, invariants: 2}
