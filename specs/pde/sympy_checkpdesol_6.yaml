# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_checkpdesol (equation 6).
# Original: f(x, y) + Derivative(f(x, y), x) + 3*Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# Note: checkpdesol only
# The test asserts no explicit solution.
name: sympy_checkpdesol_6
source: "SymPy test_pde.py: test_checkpdesol"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["1", "3"]
      rhs: "-u"
