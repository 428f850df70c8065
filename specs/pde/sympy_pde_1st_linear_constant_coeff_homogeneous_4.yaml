# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_pde_1st_linear_constant_coeff_homogeneous (equation 4).
# Original: a*f(x, y) + b*Derivative(f(x, y), x) + c*Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# Note: checkpdesol only
# The test asserts no explicit solution.
name: sympy_pde_1st_linear_constant_coeff_homogeneous_4
source: "SymPy test_pde.py: test_pde_1st_linear_constant_coeff_homogeneous"
parameters: {a: 2, b: 3, c: 5}
assume: {nonzero: [a, b, c]}
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["b", "c"]
      rhs: "-a*u"
