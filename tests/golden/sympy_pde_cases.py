#!/usr/bin/env python3
"""The first-order PDE cases of SymPy's own test suite (sympy/solvers/tests/test_pde.py,
SymPy 1.11), as ported to specs/pde/sympy_<test>_<k>.yaml.

    sympy_pde_cases.py --write DIR     (re)write the specs into DIR (default specs/pde)
    sympy_pde_cases.py --list          print the ported and the skipped cases

Each case keeps SymPy's original equation (a SymPy expression in f(x, y), = 0), the
expected solution asserted by the test (if any), and the parameter values used for the
symbolic constants a, b, c.  A PDE  P u_x + Q u_y + (rest) = 0  is written in the
quasi-linear form  coefficients [P, Q], rhs "-(rest)"  (the unknown u may appear in rhs).
Equations written with u in a denominator (e.g. 4 + 3 u_x/u + 2 u_y/u) are first
multiplied by u, as the test's pdsolve does.
"""

import argparse
import os
import re
import sys

import sympy as sp

x, y, a, b, c = sp.symbols("x y a b c")
f, F = sp.Function("f"), sp.Function("F")
u = f(x, y)
PARAMS = {"a": 2, "b": 3, "c": 5}

# (test function, equation, expected solution asserted in the test or None, note)
_CASES = [
    ("test_checkpdesol", a*u + b*u.diff(x) + c*u.diff(y), None,
     "checkpdesol(eq, pdsolve(eq)) only"),
    ("test_checkpdesol", 3*u + 2*u.diff(x) + u.diff(y), None, "checkpdesol only"),
    ("test_checkpdesol", a*u + b*u.diff(x) + 2*u.diff(y), None, "checkpdesol only"),
    ("test_checkpdesol", x*u + u.diff(x) + 3*u.diff(y), None, "checkpdesol only"),
    ("test_checkpdesol", 2*u + 1*u.diff(x) + 3*u.diff(y), None, "checkpdesol only"),
    ("test_checkpdesol", u + 1*u.diff(x) + 3*u.diff(y), None, "checkpdesol only"),
    ("test_solvefun", u + u.diff(x) + u.diff(y),
     "F(x - y)*exp(-x/2 - y/2)", None),
    ("test_pde_1st_linear_constant_coeff_homogeneous", 2*u + u.diff(x) + u.diff(y),
     "F(x - y)*exp(-x - y)", None),
    ("test_pde_1st_linear_constant_coeff_homogeneous",
     4 + (3*u.diff(x)/u) + (2*u.diff(y)/u),
     "F(2*x - 3*y)*exp(-12*x/13 - 8*y/13)", "multiplied by u"),
    ("test_pde_1st_linear_constant_coeff_homogeneous", u + (6*u.diff(x)) + (7*u.diff(y)),
     "F(7*x - 6*y)*exp(-6*x/85 - 7*y/85)", None),
    ("test_pde_1st_linear_constant_coeff_homogeneous", a*u + b*u.diff(x) + c*u.diff(y),
     None, "checkpdesol only"),
    ("test_pde_1st_linear_constant_coeff",
     -2*u.diff(x) + 4*u.diff(y) + 5*u - sp.exp(x + 3*y),
     "(F(4*x + 2*y)*exp(x/2) + exp(x + 4*y)/15)*exp(-y)", None),
    ("test_pde_1st_linear_constant_coeff",
     (u.diff(x)/u) + (u.diff(y)/u) + 1 - (sp.exp(x + y)/u),
     "F(x - y)*exp(-x/2 - y/2) + exp(x + y)/3", "multiplied by u"),
    ("test_pde_1st_linear_constant_coeff", 2*u + -u.diff(x) + 3*u.diff(y) + sp.sin(x),
     "F(3*x + y)*exp(x/5 - 3*y/5) - 2*sin(x)/5 - cos(x)/5", None),
    ("test_pde_1st_linear_constant_coeff", u + u.diff(x) + u.diff(y) + x*y,
     "x + y + (x - y)^2/4 - (x + y)^2/4 + F(x - y)*exp(-x/2 - y/2) - 2", "compared expanded"),
    ("test_pde_1st_linear_constant_coeff", u + u.diff(x) + u.diff(y) + sp.log(x), None,
     "classify_pde only in the test"),
    ("test_pdsolve_all", u + u.diff(x) + u.diff(y) + x**2*y,
     "-x^2*y + x^2 + 2*x*y - 4*x - 2*y + F(x - y)*exp(-x/2 - y/2) + 6",
     "hint='all', the '1st_linear_constant_coeff' entry"),
    ("test_pdsolve_variable_coeff", x*(u.diff(x)) - y*(u.diff(y)) + y**2*u - y**2,
     "F(x*y)*exp(y^2/2) + 1", "hint='1st_linear_variable_coeff'"),
    ("test_pdsolve_variable_coeff", x**2*u + x*u.diff(x) + x*y*u.diff(y),
     "F(y*exp(-x))*exp(-x^2/2)", "hint='1st_linear_variable_coeff'"),
    ("test_pdsolve_variable_coeff", y*x**2*u + y*u.diff(x) + u.diff(y),
     "F(-2*x + y^2)*exp(-x^3/3)", "hint='1st_linear_variable_coeff'"),
    ("test_pdsolve_variable_coeff", sp.exp(x)**2*(u.diff(x)) + y,
     "y*exp(-2*x)/2 + F(y)", "hint='1st_linear_variable_coeff'"),
    ("test_pdsolve_variable_coeff", sp.exp(2*x)*(u.diff(y)) + y*u - u,
     "F(x)*exp(-y*(y - 2)*exp(-2*x)/2)", "hint='1st_linear_variable_coeff'"),
]

SKIPPED = [
    ("test_pde_separate_add", "separation of variables (pde_separate_add), nonlinear"),
    ("test_pde_separate", "separation of variables (pde_separate), error case"),
    ("test_pde_separate_mul", "separation of variables; wave and Laplace equations are "
     "second order"),
    ("test_issue_11726", "second order, separation of variables"),
    ("test_pde_classify", "classification only (classify_pde); its equations are the "
     "same as in test_checkpdesol/test_pdsolve_variable_coeff"),
    ("test_checkpdesol (checkpdesol(eq4, sol4, solve_for_func=False))",
     "API error case, no new equation"),
]


def cases():
    """[(name, test, k, eq, expected, note)] with k counted per test function."""
    out = []
    count = {}
    for test, eq, expected, note in _CASES:
        count[test] = count.get(test, 0) + 1
        k = count[test]
        short = test[len("test_"):] if test.startswith("test_") else test
        out.append((f"sympy_{short}_{k}", test, k, eq, expected, note))
    return out


def ginac(expr):
    s = sp.sstr(expr, order="lex").replace("**", "^")
    s = re.sub(r"\bpi\b", "Pi", s)
    s = re.sub(r"\bE\b", "exp(1)", s)
    return s


def to_quasilinear(eq):
    """eq(f(x,y)) = 0  ->  ([P, Q], R) with P u_x + Q u_y = R, in the symbol u."""
    us, p, q = sp.symbols("u p q")
    e = eq.subs({u.diff(x): p, u.diff(y): q}).subs(u, us)
    e = sp.together(e)
    num, den = sp.fraction(e)
    if den.has(p) or den.has(q):
        raise ValueError(f"derivatives in a denominator: {eq}")
    num = sp.expand(num, power_exp=False)
    poly = sp.Poly(num, p, q, expand=False)
    if poly.total_degree() > 1:
        raise ValueError(f"not linear in the derivatives: {eq}")
    P = num.coeff(p)
    Q = num.coeff(q)
    R = -sp.expand(num - P * p - Q * q, power_exp=False)
    if R.has(p) or R.has(q):
        raise ValueError(f"not linear in the derivatives: {eq}")
    g = sp.gcd_list([P, Q, R])
    # cancel a common factor that is a power of u (e.g. from the /u form)
    if g != 0 and g.has(us) and not (g / us ** sp.degree(g, us)).has(us):
        k = sp.degree(g, us)
        P, Q, R = [sp.cancel(t / us ** k) for t in (P, Q, R)]
    return [sp.factor(P), sp.factor(Q)], sp.expand(R, power_exp=False), us


def yaml_text(name, test, k, eq, expected, note):
    (P, Q), R, us = to_quasilinear(eq)
    syms = {s.name for s in eq.free_symbols} - {"x", "y"}
    params = {n: PARAMS[n] for n in sorted(syms)}
    lines = [f"# Ported from SymPy {sp.__version__}, sympy/solvers/tests/test_pde.py, "
             f"{test} (equation {k}).",
             f"# Original: {sp.sstr(eq)} = 0   (f(x, y) is the unknown u)"]
    if note:
        lines.append(f"# Note: {note}")
    if expected:
        lines.append(f"# SymPy's expected solution (asserted in the test): f(x, y) = "
                     f"{expected}")
    else:
        lines.append("# The test asserts no explicit solution.")
    lines += [f"name: {name}",
              f"source: \"SymPy test_pde.py: {test}\""]
    if params:
        lines.append("parameters: {" + ", ".join(f"{n}: {v}" for n, v in params.items())
                     + "}")
        lines.append("assume: {nonzero: [" + ", ".join(params) + "]}")
    lines += ["pde:",
              "  variables: [x, y]",
              "  unknown: u",
              "  equations:",
              f"    - coefficients: [\"{ginac(P)}\", \"{ginac(Q)}\"]",
              f"      rhs: \"{ginac(R)}\""]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--write", nargs="?", const=None, default=False)
    ap.add_argument("--list", action="store_true")
    args = ap.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    if args.list or args.write is False:
        for name, test, k, eq, expected, note in cases():
            print(f"ported  {name:55s} {sp.sstr(eq)} = 0")
        for test, why in SKIPPED:
            print(f"skipped {test}: {why}")
        return 0
    outdir = args.write or os.path.join(here, "..", "..", "specs", "pde")
    os.makedirs(outdir, exist_ok=True)
    for case in cases():
        path = os.path.join(outdir, case[0] + ".yaml")
        with open(path, "w") as fh:
            fh.write(yaml_text(*case))
        print("wrote", os.path.relpath(path))
    return 0


if __name__ == "__main__":
    sys.exit(main())
