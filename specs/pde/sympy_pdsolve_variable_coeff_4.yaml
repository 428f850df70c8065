# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pdsolve_variable_coeff (equation 4).
# Original: y + exp(2*x)*Derivative(f(x, y), x) = 0   (f(x, y) is the unknown u)
# Note: hint='1st_linear_variable_coeff'
# SymPy's expected solution (asserted in the test): f(x, y) = y*exp(-2*x)/2 + F(y)
name: sympy_pdsolve_variable_coeff_4
source: "SymPy test_pde.py: test_pdsolve_variable_coeff"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["exp(2*x)", "0"]
      rhs: "-y"
