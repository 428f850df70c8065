# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pde_1st_linear_constant_coeff_homogeneous (equation 3).
# Original: f(x, y) + 6*Derivative(f(x, y), x) + 7*Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# SymPy's expected solution (asserted in the test): f(x, y) = F(7*x - 6*y)*exp(-6*x/85 - 7*y/85)
name: sympy_pde_1st_linear_constant_coeff_homogeneous_3
source: "SymPy test_pde.py: test_pde_1st_linear_constant_coeff_homogeneous"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["6", "7"]
      rhs: "-u"
