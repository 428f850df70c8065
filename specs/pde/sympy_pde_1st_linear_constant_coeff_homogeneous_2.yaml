# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pde_1st_linear_constant_coeff_homogeneous (equation 2).
# Original: 4 + 3*Derivative(f(x, y), x)/f(x, y) + 2*Derivative(f(x, y), y)/f(x, y) = 0   (f(x, y) is the unknown u)
# Note: multiplied by u
# SymPy's expected solution (asserted in the test): f(x, y) = F(2*x - 3*y)*exp(-12*x/13 - 8*y/13)
name: sympy_pde_1st_linear_constant_coeff_homogeneous_2
source: "SymPy test_pde.py: test_pde_1st_linear_constant_coeff_homogeneous"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["3", "2"]
      rhs: "-4*u"
