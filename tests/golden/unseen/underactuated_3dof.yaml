# A three-link arm with one unactuated joint and a state-dependent G.
name: underactuated_3dof
parameters: {m1: 1, m2: 0.8, m3: 0.5, g: 9.81}
mechanical:
  q: [q1, q2, q3]
  M: [["m1 + m2 + m3", "m2*cos(q2)", 0], ["m2*cos(q2)", "m2 + m3", "m3*cos(q3)"], [0, "m3*cos(q3)", m3]]
  V: "g*(m2*sin(q2) + m3*sin(q2 + q3))"
  G: [[1, 0], [0, 1], [0, "sin(q3)"]]
design:
  equilibrium: {q1: 0, q2: 0, q3: 0}
