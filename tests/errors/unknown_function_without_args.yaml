name: m
unknowns:
  lambda3: [q2]
parameters: {a: 2.0}
mechanical:
  q: [q1, q2]
  M: [[a, 0], [0, 1]]
  V: "cos(q1) + q2^2"
  G: [[1], [0]]
design:
  M_d: [[1, 0], [0, "lambda3"]]
