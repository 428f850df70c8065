# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pde_1st_linear_constant_coeff (equation 2).
# Original: 1 - exp(x + y)/f(x, y) + Derivative(f(x, y), x)/f(x, y) + Derivative(f(x, y), y)/f(x, y) = 0   (f(x, y) is the unknown u)
# Note: multiplied by u
# SymPy's expected solution (asserted in the test): f(x, y) = F(x - y)*exp(-x/2 - y/2) + exp(x + y)/3
name: sympy_pde_1st_linear_constant_coeff_2
source: "SymPy test_pde.py: test_pde_1st_linear_constant_coeff"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["1", "1"]
      rhs: "-u + exp(x + y)"
