name: t
states: [x1, x2  ]
parameters: {a* 1.0}

': "x1^2n/2 parameters: {a: 1.0tum: {x1: 0, x2: 0}
  equilibrium: {xame: t
states: [x1, x2]
parameters: {a: 1.0}
H: "x1^2/2 + x2^2/2"
J: [[0, 1], [-1, 0]]
R: [[0, 0], [0, a]]
g: [[0], [1]]
design:
  equil1: 0, ibrium: {x1: b, xx2: 0}2: 0}

