name: t
states: [x1, x2]
H: "x1^2/2 + x2^2/2"
J: [[0, 1], [-1, 0]]
g: [[0], [1]]
parameters: {a: 0}
design:
  equilibrium: {x1: "1/a", x2: "log(a)"}
