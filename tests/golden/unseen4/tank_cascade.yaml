# Linear, five variables (t, x1..x4) with one parameter: a cascade of three equal tanks
# (or compartments) with linear outflow k, x4 the collected outflow (compartmental models,
# e.g. Jacquez, Compartmental Analysis in Biology and Medicine; equal rates give the
# resonant t exp(-k t) terms). u is the integral of x2 along the motion:
#   u_t - k x1 u_x1 + k (x1 - x2) u_x2 + k (x2 - x3) u_x3 + k x3 u_x4 = x2.
# x1 exp(k t), the total x1 + x2 + x3 + x4, x2/x1 - k t and x3/x1 - (x2/x1)^2/2 are constant.
# KNOWN ANSWER (checked with SymPy; x1 > 0): 4 invariants
#   x1 + x2 + x3 + x4,  x1*exp(k*t),  x2/x1 - k*t,  x3/x1 - (x2/x1)^2/2;
#   particular  -(x1 + x2)/k;  u = -(x1 + x2)/k + Phi(the four invariants).
name: tank_cascade
source: "compartmental cascade with equal rates (Jacquez), restated"
parameters: {k: 0.5}
assume:
  positive: [k]
pde:
  variables: [t, x1, x2, x3, x4]
  equations:
    - coefficients: ["1", "-k*x1", "k*(x1 - x2)", "k*(x2 - x3)", "k*x3"]
      rhs: "x2"
