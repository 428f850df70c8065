# Linear homogeneous, four variables: first integrals of two harmonic oscillators in 1:2
# resonance, q1' = p1, p1' = -q1, q2' = p2, p2' = -4 q2 (the resonant integral of classical
# mechanics texts on normal forms; own instance):
#   p1 u_q1 - q1 u_p1 + p2 u_q2 - 4 q2 u_p2 = 0.
# With z1 = q1 + i p1 ~ exp(-i t), z2 = 2 q2 + i p2 ~ exp(-2 i t), z1^2 conj(z2) is constant.
# KNOWN ANSWER (checked with SymPy): 3 functionally independent invariants
#   q1^2 + p1^2,  p2^2 + 4 q2^2,  2 q2 (q1^2 - p1^2) + 2 q1 p1 p2
#   (Im of z1^2 conj(z2), p2 (p1^2 - q1^2) + 4 q1 p1 q2, is a dependent fourth one);
#   particular 0;  u = Phi(q1^2 + p1^2, p2^2 + 4*q2^2, 2*q2*(q1^2 - p1^2) + 2*q1*p1*p2).
name: resonant_oscillators_1_2
source: "1:2 resonant harmonic oscillators (classical mechanics, resonant integral), own instance"
pde:
  variables: [q1, p1, q2, p2]
  equations:
    - coefficients: ["p1", "-q1", "p2", "-4*q2"]
      rhs: "0"
