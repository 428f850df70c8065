# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pde_1st_linear_constant_coeff (equation 1).
# Original: 5*f(x, y) - exp(x + 3*y) - 2*Derivative(f(x, y), x) + 4*Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# SymPy's expected solution (asserted in the test): f(x, y) = (F(4*x + 2*y)*exp(x/2) + exp(x + 4*y)/15)*exp(-y)
name: sympy_pde_1st_linear_constant_coeff_1
source: "SymPy test_pde.py: test_pde_1st_linear_constant_coeff"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["-2", "4"]
      rhs: "-5*u + exp(x + 3*y)"
