# Linear, two variables, polynomial coefficients; the characteristic ODE is a Bernoulli
# equation (exercise type of Zwillinger, Handbook of Differential Equations, and of Polyanin,
# Zaitsev & Moussiaux, Handbook of First-Order PDEs: u_x + f(x, y) u_y = g(x); own instance):
#   x u_x + (y + x^2 y^3) u_y = x^2.
# Characteristics: dy/dx = y/x + x y^3; with v = 1/y^2, (x^2 v)' = -2 x^3, so
# x^2/y^2 + x^4/2 is constant. Along them du/dx = x.
# KNOWN ANSWER (checked with SymPy by substitution):
#   1 invariant  x^2/y^2 + x^4/2;  particular  x^2/2;
#   u = x^2/2 + Phi(x^2/y^2 + x^4/2).
name: bernoulli_characteristic
source: "textbook type: Bernoulli characteristic ODE (Zwillinger; Polyanin et al.), own instance"
pde:
  variables: [x, y]
  equations:
    - coefficients: ["x", "y + x^2*y^3"]
      rhs: "x^2"
