name: m
parameters: {a: 2.0}
mechanical:
  q: [q1, q2]
  V: "cos(q1) + q2^2"
  G: [[1], [0]]
