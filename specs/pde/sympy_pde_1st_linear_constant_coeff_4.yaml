# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pde_1st_linear_constant_coeff (equation 4).
# Original: x*y + f(x, y) + Derivative(f(x, y), x) + Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# Note: compared expanded
# SymPy's expected solution (asserted in the test): f(x, y) = x + y + (x - y)^2/4 - (x + y)^2/4 + F(x - y)*exp(-x/2 - y/2) - 2
name: sympy_pde_1st_linear_constant_coeff_4
source: "SymPy test_pde.py: test_pde_1st_linear_constant_coeff"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["1", "1"]
      rhs: "-u - x*y"
