# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pde_1st_linear_constant_coeff (equation 5).
# Original: f(x, y) + log(x) + Derivative(f(x, y), x) + Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# Note: classify_pde only in the test
# The test asserts no explicit solution.
name: sympy_pde_1st_linear_constant_coeff_5
source: "SymPy test_pde.py: test_pde_1st_linear_constant_coeff"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["1", "1"]
      rhs: "-u - log(x)"
