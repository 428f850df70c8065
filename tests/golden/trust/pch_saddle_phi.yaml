# Issue 12 (Trust): a port-Hamiltonian design with the user's Phi = -xi1^2, which
# makes x* a saddle of H_d = H + Phi(x1): not assignable, and no code is emitted.
name: pch_saddle_phi
states: [x1, x2]
H: "x1^2/2 + x2^2/2"
J: [[0, 1], [-1, 0]]
R: [[0, 0], [0, 0]]
g: [[0], [1]]
design:
  J_d: [[0, 1], [-1, 0]]
  R_d: [[0, 0], [0, 1]]
  equilibrium: {x1: 0, x2: 0}
  Phi: "-xi1^2"
expect: {status: solved, invariants: 1, assignable: false}
