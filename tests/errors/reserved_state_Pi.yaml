name: t
states: [x1, Pi]
parameters: {a: 1.0}
H: "x1^2/2 + x2^2/2"
J: [[0, 1], [-1, 0]]
R: [[0, 0], [0, a]]
g: [[0], [1]]
