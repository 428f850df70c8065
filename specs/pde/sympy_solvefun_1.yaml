# Ported from SymPy 1.11.1, sympy/solvers/tests/test_pde.py, test_solvefun (equation 1).
# Original: f(x, y) + Derivative(f(x, y), x) + Derivative(f(x, y), y) = 0   (f(x, y) is the unknown u)
# SymPy's expected solution (asserted in the test): f(x, y) = F(x - y)*exp(-x/2 - y/2)
name: sympy_solvefun_1
source: "SymPy test_pde.py: test_solvefun"
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["1", "1"]
      rhs: "-u"
