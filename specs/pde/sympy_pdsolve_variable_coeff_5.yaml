# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pdsolve_variable_coeff (equation 5).
# Original: y*f(x, y) - f(x, y) + exp(2*x)*Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# Note: hint='1st_linear_variable_coeff'
# SymPy's expected solution (asserted in the test): f(x, y) = F(x)*exp(-y*(y - 2)*exp(-2*x)/2)
name: sympy_pdsolve_variable_coeff_5
source: "SymPy test_pde.py: test_pdsolve_variable_coeff"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["0", "exp(2*x)"]
      rhs: "-u*y + u"
