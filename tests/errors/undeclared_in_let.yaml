name: t
states: [x1, x2]
parameters: {a: 1.0}
H: "x1^2/2 + beta"
J: [[0, 1], [-1, 0]]
R: [[0, 0], [0, a]]
let:
  beta: "alpha*x1"
g: [[0], [1]]
