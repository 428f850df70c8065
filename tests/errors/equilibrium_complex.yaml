name: t
states: [x1, x2]
parameters: {a: 1.0}
H: "x1^2/2 + x2^2/2"
J: [[0, 1], [-1, 0]]
R: [[0, 0], [0, a]]
g: [[0], [1]]
design:
  equilibrium: {x1: "sqrt(-1)", x2: 0}
