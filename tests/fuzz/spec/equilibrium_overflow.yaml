name: t
states: [x1, x2]
parameters: {a: 100}
H: "x1^2/2 + x2^2/2"
J: [[0, 1], [-1, 0]]
g: [[0], [1]]
design:
  equilibrium: {x1: "-exp(exp(exp(a)))", x2: 0}
