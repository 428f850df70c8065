# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pdsolve_variable_coeff (equation 3).
# Original: x**2*y*f(x, y) + y*Derivative(f(x, y), x) + Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# Note: hint='1st_linear_variable_coeff'
# SymPy's expected solution (asserted in the test): f(x, y) = F(-2*x + y^2)*exp(-x^3/3)
name: sympy_pdsolve_variable_coeff_3
source: "SymPy test_pde.py: test_pdsolve_variable_coeff"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["y", "1"]
      rhs: "-u*x^2*y"
