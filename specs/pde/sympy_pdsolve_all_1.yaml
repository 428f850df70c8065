# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pdsolve_all (equation 1).
# Original: x**2*y + f(x, y) + Derivative(f(x, y), x) + Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# Note: hint='all', the '1st_linear_constant_coeff' entry
# SymPy's expected solution (asserted in the test): f(x, y) = -x^2*y + x^2 + 2*x*y - 4*x - 2*y + F(x - y)*exp(-x/2 - y/2) + 6
name: sympy_pdsolve_all_1
source: "SymPy test_pde.py: test_pdsolve_all"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["1", "1"]
      rhs: "-u - x^2*y"
