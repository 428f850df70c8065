# Four states, two inputs, a state-dependent input matrix and damping.
name: two_input_pch
states: [x1, x2, x3, x4]
parameters: {r1: 1, r2: 2, a: 0.5}
H: "x1^2/2 + x2^2/2 + a*x3^2*x4^2 + x4^2/2"
J: [[0, 1, 0, 0], [-1, 0, "x3", 0], [0, "-x3", 0, 1], [0, 0, -1, 0]]
R: [[r1, 0, 0, 0], [0, 0, 0, 0], [0, 0, "r2*x1^2", 0], [0, 0, 0, 0]]
g: [[1, 0], [0, 0], [0, "cos(x2)"], [0, 1]]
design:
  J_d: [[0, 1, "x1", 0], [-1, 0, 1, 0], ["-x1", -1, 0, "sin(x4)"], [0, 0, "-sin(x4)", 0]]
  R_d: [[r1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]]
