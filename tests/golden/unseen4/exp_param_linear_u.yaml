# Linear, two variables, exponential coefficient with four symbolic parameters, right-hand
# side linear in u (the handbook class u_x + f(x) y u_y = c u + g(x), e.g. Polyanin et al.,
# Handbook of First-Order PDEs, equations with exponential coefficients; own instance):
#   u_x + (a exp(lam x) + b) y u_y = c u + exp(lam x).
# Characteristics: d(log y)/dx = a exp(lam x) + b, so y exp(-a exp(lam x)/lam - b x) is
# constant; along them du/dx = c u + exp(lam x).
# KNOWN ANSWER (checked with SymPy; lam != 0, lam != c):
#   1 invariant  y*exp(-a*exp(lam*x)/lam - b*x);  particular  exp(lam*x)/(lam - c);
#   u = exp(lam x)/(lam - c) + exp(c x) Phi(y exp(-a exp(lam x)/lam - b x)).
name: exp_param_linear_u
source: "handbook class with exponential coefficients (Polyanin et al.), own instance"
parameters: {a: 0.5, b: -1.0, c: 2.0, lam: 1.5}
assume:
  nonzero: [lam]
pde:
  variables: [x, y]
  equations:
    - coefficients: ["1", "(a*exp(lam*x) + b)*y"]
      rhs: "c*u + exp(lam*x)"
