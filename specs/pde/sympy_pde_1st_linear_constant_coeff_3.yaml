# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pde_1st_linear_constant_coeff (equation 3).
# Original: 2*f(x, y) + sin(x) - Derivative(f(x, y), x) + 3*Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# SymPy's expected solution (asserted in the test): f(x, y) = F(3*x + y)*exp(x/5 - 3*y/5) - 2*sin(x)/5 - cos(x)/5
name: sympy_pde_1st_linear_constant_coeff_3
source: "SymPy test_pde.py: test_pde_1st_linear_constant_coeff"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["-1", "3"]
      rhs: "-2*u - sin(x)"
