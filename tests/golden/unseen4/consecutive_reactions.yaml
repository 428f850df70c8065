# Linear, four variables (t, a, b, c) with two rate parameters: consecutive first-order
# reactions A -> B -> C (rates k1 != k2; e.g. Levenspiel, Chemical Reaction Engineering,
# ch. 3; Atkins, Physical Chemistry), as the transport equation of a quantity carried by the
# kinetics. u is the exposure to the intermediate, the integral of b along the motion:
#   u_t - k1 a u_a + (k1 a - k2 b) u_b + k2 b u_c = b.
# a exp(k1 t) and a + b + c (mass) are conserved; b - k1 a/(k2 - k1) decays like exp(-k2 t).
# KNOWN ANSWER (checked with SymPy): 3 invariants
#   a*exp(k1*t),  a + b + c,  (b - k1*a/(k2 - k1))*exp(k2*t);
#   particular  -(a + b)/k2;  u = -(a + b)/k2 + Phi(the three invariants).
name: consecutive_reactions
source: "consecutive first-order reactions A -> B -> C (Levenspiel ch. 3), restated"
parameters: {k1: 1.0, k2: 0.4}
assume:
  positive: [k1, k2]
pde:
  variables: [t, a, b, c]
  equations:
    - coefficients: ["1", "-k1*a", "k1*a - k2*b", "k2*b"]
      rhs: "b"
