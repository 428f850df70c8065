# A series DC motor with a flux-dependent coupling; one input.
name: dc_motor
states: [phi, pm]
parameters: {L: 0.5, Jm: 0.01, Rs: 1.2, Bm: 0.1, km: 0.3}
H: "phi^2/(2*L) + pm^2/(2*Jm)"
J: [[0, "-km*phi/L"], ["km*phi/L", 0]]
R: [[Rs, 0], [0, Bm]]
g: [[1], [0]]
let:
  j12: "-km*phi/L - 1"
design:
  J_d: [[0, j12], ["-j12", 0]]
  R_d: [[Rs, 0], [0, "2*Bm"]]
