# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_checkpdesol (equation 1).
# Original: a*f(x, y) + b*Derivative(f(x, y), x) + c*Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# Note: checkpdesol(eq, pdsolve(eq)) only
# The test asserts no explicit solution.
name: sympy_checkpdesol_1
source: "SymPy test_pde.py: test_checkpdesol"
parameters: {a: 2, b: 3, c: 5}
assume: {nonzero: [a, b, c]}
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["b", "c"]
      rhs: "-a*u"
