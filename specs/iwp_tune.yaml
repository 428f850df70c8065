# Inertia wheel pendulum (Ortega, Spong, Gomez-Estern, Blankenstein 2002) with a constant
# desired inertia whose off-diagonal entry the tool chooses (issue 13, design.tune). The written
# a2 = 4 makes M_d indefinite (a1 a3 - a2^2 = -10), so x* cannot be a strict minimum with it.
name: iwp_tune
title: Inertia wheel pendulum, constant M_d with its coupling a2 tuned
source: "model as in Ortega et al., IEEE TAC 47(8) 2002; not one of the paper's benchmarks"
parameters: {I1: 0.1, I2: 0.2, m3: 0.5, a1: 3.0, a2: 4.0, a3: 2.0}
assume:
  positive: [I1, I2, m3]
mechanical:
  q: [q1, q2]
  M: [[I1, I2], [I2, I2]]
  V: "m3*(cos(q1) - 1)"
  G: [[-1], [1]]
design:
  M_d: [[a1, a2], [a2, a3]]
  equilibrium: {q1: 0, q2: 0}
  tune: {a2: [-3, 3]}
expect: {status: solved, invariants: 1, assignable: true}
