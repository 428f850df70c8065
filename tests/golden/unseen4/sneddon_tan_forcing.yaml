# Linear with constant coefficients, right-hand side linear in u plus a forcing that is
# constant along the characteristics (Sneddon, Elements of Partial Differential Equations,
# ch. 2 exercises: p + 3q = 5z + tan(y - 3x); restated):
#   u_x + 3 u_y = 5 u + tan(y - 3x).
# Characteristics dy/dx = 3: invariant y - 3x; along them du/dx = 5u + tan(const).
# KNOWN ANSWER (checked with SymPy):
#   1 invariant  y - 3x;  particular  -tan(y - 3x)/5;
#   u = -tan(y - 3x)/5 + exp(5x) Phi(y - 3x).
#   Read as quasi-linear in (x, y, u): Phi(y - 3x, (5u + tan(y - 3x)) exp(-5x)) = 0 (2 integrals).
name: sneddon_tan_forcing
source: "Sneddon, Elements of PDEs, ch. 2 exercise (restated)"
pde:
  variables: [x, y]
  equations:
    - coefficients: ["1", "3"]
      rhs: "5*u + tan(y - 3*x)"
