# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pdsolve_variable_coeff (equation 1).
# Original: x*Derivative(f(x, y), x) + y**2*f(x, y) - y**2 - y*Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# Note: hint='1st_linear_variable_coeff'
# SymPy's expected solution (asserted in the test): f(x, y) = F(x*y)*exp(y^2/2) + 1
name: sympy_pdsolve_variable_coeff_1
source: "SymPy test_pde.py: test_pdsolve_variable_coeff"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["x", "-y"]
      rhs: "-u*y^2 + y^2"
