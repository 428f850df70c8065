# Inertia wheel pendulum (Ortega et al. 2002), potential shaping with a
# chosen constant M_d (a1 > a3: then V_d has a minimum at the upright position);
# not one of the paper's benchmarks. With a1 < a3 (inertia_wheel.yaml) no Phi can
# make the upright position a strict minimum.
name: inertia_wheel_tuned
parameters: {I1: 0.1, I2: 0.2, m3: 0.5, a1: 3.0, a2: 1.0, a3: 2.0}
mechanical:
  q: [q1, q2]
  M: [[I1, I2], [I2, I2]]
  V: "m3*(cos(q1) - 1)"
  G: [[-1], [1]]
design:
  M_d: [[a1, a2], [a2, a3]]
  equilibrium: {q1: 0, q2: 0}
