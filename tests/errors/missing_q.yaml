name: m
parameters: {a: 2.0}
mechanical:
  M: [[a, 0], [0, 1]]
  V: "cos(q1) + q2^2"
  G: [[1], [0]]
