# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_checkpdesol (equation 3).
# Original: a*f(x, y) + b*Derivative(f(x, y), x) + 2*Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# Note: checkpdesol only
# The test asserts no explicit solution.
name: sympy_checkpdesol_3
source: "SymPy test_pde.py: test_checkpdesol"
parameters: {a: 2, b: 3}
assume: {nonzero: [a, b]}
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["b", "2"]
      rhs: "-a*u"
