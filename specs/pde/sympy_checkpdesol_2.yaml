# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_checkpdesol (equation 2).
# Original: 3*f(x, y) + 2*Derivative(f(x, y), x) + Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# Note: checkpdesol only
# The test asserts no explicit solution.
name: sympy_checkpdesol_2
source: "SymPy test_pde.py: test_checkpdesol"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["2", "1"]
      rhs: "-3*u"
