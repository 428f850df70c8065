# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pdsolve_variable_coeff (equation 2).
# Original: x**2*f(x, y) + x*y*Derivative(f(x, y), y) + x*Derivative(f(x, y), x) = 0   (f(x, y) is the unknown u)
# Note: hint='1st_linear_variable_coeff'
# SymPy's expected solution (asserted in the test): f(x, y) = F(y*exp(-x))*exp(-x^2/2)
name: sympy_pdsolve_variable_coeff_2
source: "SymPy test_pde.py: test_pdsolve_variable_coeff"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["x", "x*y"]
      rhs: "-u*x^2"
