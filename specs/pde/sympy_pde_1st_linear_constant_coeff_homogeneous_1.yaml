# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pde_1st_linear_constant_coeff_homogeneous (equation 1).
# Original: 2*f(x, y) + Derivative(f(x, y), x) + Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# SymPy's expected solution (asserted in the test): f(x, y) = F(x - y)*exp(-x - y)
name: sympy_pde_1st_linear_constant_coeff_homogeneous_1
source: "SymPy test_pde.py: test_pde_1st_linear_constant_coeff_homogeneous"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["1", "1"]
      rhs: "-2*u"
