name: t
states: [x1, x2]
parameters: {a: "exp(exp(exp(100)))"}
H: "a*x1^2/2 + x2^2/2"
J: [[0, 1], [-1, 0]]
g: [[0], [1]]
