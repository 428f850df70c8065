# Linear, rational coefficients: (1 + x^2) u_x + x y u_y = x.
# dy/dx = x y/(1 + x^2): invariant y^2/(1 + x^2) (y/sqrt(1 + x^2)); du/dx = x/(1 + x^2).
# Known answer (SymPy): u = log(1 + x^2)/2 + Phi(y^2/(1 + x^2)).
name: rational_sqrt
source: "own construction (rational coefficients, separable characteristic ODE)"
pde:
  variables: [x, y]
  equations:
    - coefficients: ["1 + x^2", "x*y"]
      rhs: "x"
