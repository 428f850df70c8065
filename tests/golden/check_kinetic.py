#!/usr/bin/env python3
"""Independent SymPy/mpmath check of the kinetic-energy matching printed by `idapbc solve`.

Usage:
    check_kinetic.py --idapbc BIN SPEC.yaml [--full]
        runs BIN solve SPEC --format json --emit solution (--full: the complete solve, which
        also fixes the family constant and reports design_choice)
    check_kinetic.py --json RESULT.json SPEC.yaml (a saved result)
    check_kinetic.py --self-test --idapbc BIN     (doctored pendubot results must be rejected)

The top-level M_d and J_2 of the result are read with SymPy (GiNaC syntax, `^`, `Pi`; every
identifier an explicit real symbol), the spec's parameter values, then kinetic.constants[].value
(where given) and design_choice.exact substituted; any name left free (e.g. a family constant
C) stays a symbol and is drawn at random.  With M, G from the spec (lets substituted), p = p1..pn unless
`mechanical.p`, and G_perp the transposed nullspace of G^T (SymPy, not the tool's G_perp):

  * M_d symmetric, J_2 skew-symmetric, J_2 linear (homogeneous of degree 1) in p;
  * the matching equation of Acosta, Ortega et al. (IEEE TAC 2005), for all p:
        E = G_perp (grad_q(p' M^-1 p) - M_d M^-1 grad_q(p' M_d^-1 p) + 2 J_2 M_d^-1 p) = 0;
    tried symbolically (numerators reduced mod sin^2 + cos^2 = 1, then simplify, within a
    time budget) and always checked at 8 random (q, p, free symbols) points, mpmath 30 digits,
    max_k |E_k| <= 1e-15 * max_k (|G_perp| (|t1| + |M_d| |M^-1 g2| + 2 |J_2| |M_d^-1 p|))_k
    (entrywise absolute values); the gradients t1, g2 are computed numerically as
    -(A^-1 p)' (dA/dq_k) (A^-1 p), not from the symbolic E;
  * kinetic.M_d_positive_at_equilibrium: true -> M_d(q*) positive definite (mpmath eigsy at
    design.equilibrium), false -> it is not; with kinetic.constant still free in M_d, every
    kinetic.admissible_constants value must give a positive definite M_d(q*).

Skipped (exit 0, "skip: ...") when the spec is not mechanical, the status is not solved, or
there is no M_d / J_2.  Exit 0 when every check holds, 1 naming the failed checks, 2 on usage.
"""

import argparse
import copy
import json
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import time

import mpmath
import sympy as sp
import yaml
from sympy.polys.matrices import DomainMatrix
from sympy.parsing.sympy_parser import (convert_xor, parse_expr, rationalize,
                                        standard_transformations)

mpmath.mp.dps = 30
TOL = mpmath.mpf(10) ** -15
NPOINTS = 8
TRANSFORMS = standard_transformations + (convert_xor, rationalize)
FUNCS = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "exp": sp.exp, "log": sp.log,
         "sqrt": sp.sqrt, "asin": sp.asin, "acos": sp.acos, "atan": sp.atan,
         "sinh": sp.sinh, "cosh": sp.cosh, "tanh": sp.tanh, "abs": sp.Abs}
IDENT = re.compile(r"(?<![0-9.A-Za-z_])[A-Za-z_][A-Za-z_0-9]*")


class Fail(Exception):
    pass


class Timeout(BaseException):     # not an Exception: SymPy's own `except Exception` passes it
    pass


class NS:
    """Identifier table: real symbols, the spec's unknown functions and lets."""

    def __init__(self):
        self.syms, self.funcs, self.lets = {}, {}, {}

    def sym(self, name):
        return self.syms.setdefault(name, sp.Symbol(name, real=True))

    def parse(self, text, where):
        if isinstance(text, bool) or text is None:
            raise Fail(f"{where}: expected an expression, got {text!r}")
        text = str(text)
        local = {}
        for ident in set(IDENT.findall(text)):
            local["QQ_" + ident] = (sp.pi if ident == "Pi" else FUNCS.get(ident)
                                    or self.funcs.get(ident) or self.lets.get(ident)
                                    or self.sym(ident))
        try:
            e = parse_expr(IDENT.sub(lambda m: "QQ_" + m.group(0), text), local_dict=local,
                           global_dict={"Integer": sp.Integer, "Float": sp.Float,
                                        "Rational": sp.Rational, "Symbol": sp.Symbol},
                           transformations=TRANSFORMS)
        except Exception as exc:  # noqa: BLE001
            raise Fail(f"{where}: cannot parse {text!r}: {exc}") from None
        return sp.sympify(e)

    def matrix(self, rows, where):
        if not isinstance(rows, list) or not rows or not all(isinstance(r, list) for r in rows):
            raise Fail(f"{where}: not a matrix")
        return sp.Matrix([[self.parse(e, f"{where}[{i}][{j}]") for j, e in enumerate(r)]
                          for i, r in enumerate(rows)])


def budget(seconds, fn, *args):
    """fn(*args), or Timeout after `seconds` (SIGALRM; SymPy is pure Python)."""
    def on_alarm(*_):
        raise Timeout()
    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, max(seconds, 0.01))
    try:
        return fn(*args)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def sym_zero(e):
    """True if e is proved identically 0: numerator expanded, sin/cos of the (expanded-trig)
    atoms reduced modulo sin^2 + cos^2 - 1, else simplify.  False: not proved."""
    num = sp.expand(sp.numer(sp.together(e)))
    if num == 0:
        return True
    num = sp.expand(sp.expand_trig(num))
    args = sorted({a.args[0] for a in num.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)
    S = [sp.Dummy(f"s{i}") for i in range(len(args))]
    C = [sp.Dummy(f"c{i}") for i in range(len(args))]
    red = num.xreplace({**{sp.sin(a): s for a, s in zip(args, S)},
                        **{sp.cos(a): c for a, c in zip(args, C)}})
    if args and not red.atoms(sp.sin, sp.cos):
        try:
            ideal = [s ** 2 + c ** 2 - 1 for s, c in zip(S, C)]
            gens = S + C + sorted(red.free_symbols - set(S) - set(C), key=str)
            _, rem = sp.reduced(sp.expand(red), ideal, *gens)
            if sp.expand(rem) == 0:
                return True
            # a polynomial over QQ in sin/cos of distinct symbols and other symbols: the
            # remainder is canonical, so nonzero means not identically zero
            if all(isinstance(a, sp.Symbol) for a in args) and \
                    sp.Poly(red, *gens).domain in (sp.ZZ, sp.QQ):
                return False
        except (sp.PolynomialError, sp.GeneratorsNeeded, sp.CoercionFailed):
            pass
    return sp.simplify(sp.trigsimp(num)) == 0


# --------------------------------------------------------------------------- spec / result

class Spec:
    def __init__(self, path):
        with open(path) as fh:
            raw = yaml.safe_load(fh)
        if not isinstance(raw, dict):
            raise Fail(f"{path}: not a YAML mapping")
        self.raw, self.ns = raw, NS()
        self.mech = raw.get("mechanical") if isinstance(raw.get("mechanical"), dict) else None
        params = raw.get("parameters") or {}
        self.values = {}                     # symbol -> exact value
        if isinstance(params, dict):
            for k, v in params.items():
                if isinstance(v, (int, float)) and not isinstance(v, bool):
                    self.values[self.ns.sym(str(k))] = sp.Rational(str(v))
                elif isinstance(v, str):
                    self.values[self.ns.sym(str(k))] = self.ns.parse(v, f"parameters.{k}")
        self.ns.funcs = {str(u): sp.Function(str(u)) for u in (raw.get("unknowns") or {})}
        for k, v in (raw.get("let") or {}).items():
            self.ns.lets[str(k)] = self.ns.parse(v, f"let.{k}")
        if not self.mech:
            return
        self.q = [self.ns.sym(str(n)) for n in self.mech.get("q") or []]
        n = len(self.q)
        self.p = [self.ns.sym(str(n_)) for n_ in (self.mech.get("p") or
                                                  [f"p{i + 1}" for i in range(n)])]
        self.M = self.ns.matrix(self.mech.get("M"), "mechanical.M")
        self.G = self.ns.matrix(self.mech.get("G"), "mechanical.G")
        if self.M.shape != (n, n) or self.G.rows != n or len(self.p) != n:
            raise Fail(f"mechanical: M {self.M.shape}, G {self.G.shape}, p {len(self.p)} for "
                       f"n = {n} coordinates")
        eq = (raw.get("design") or {}).get("equilibrium") or {}
        self.qstar = None
        if isinstance(eq, dict) and all(str(s) in eq for s in self.q):
            self.qstar = {s: self.ns.parse(eq[str(s)], f"design.equilibrium.{s}")
                          for s in self.q}


def run_tool(binary, path, full, timeout=60):
    cmd = [binary, "solve", path, "--format", "json"] + ([] if full else ["--emit", "solution"])
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except (subprocess.TimeoutExpired, OSError) as exc:
        raise Fail(f"running {' '.join(cmd)}: {exc}") from None
    try:
        return json.loads(proc.stdout)
    except json.JSONDecodeError:
        raise Fail(f"{' '.join(cmd)}: unreadable output (exit {proc.returncode}): "
                   f"{proc.stdout[:200]!r} {proc.stderr[:300]!r}") from None


# --------------------------------------------------------------------------- numerics

def to_mp(fn, args):
    try:
        v = fn(*args)
    except (ZeroDivisionError, ValueError, OverflowError, TypeError):
        return None
    m = mpmath.matrix(v) if not isinstance(v, mpmath.matrix) else v
    for x in m:
        x = mpmath.mpmathify(x)
        if not mpmath.isfinite(x.real) or not mpmath.isfinite(x.imag) or abs(x) > 1e40:
            return None
    return m


def absmat(m):
    return mpmath.matrix([[abs(m[i, j]) for j in range(m.cols)] for i in range(m.rows)])


def total(m):
    return sum(abs(x) for x in m)


def posdef(Md_star, where):
    """None if Md_star (exact, no free symbols) is positive definite, else a message."""
    if Md_star.free_symbols:
        return f"{where}: M_d(q*) still contains {sorted(map(str, Md_star.free_symbols))}"
    A = mpmath.matrix([[mpmath.mpmathify(sp.N(e, 40)) for e in row]
                       for row in Md_star.tolist()])
    if any(abs(mpmath.im(x)) > 0 for x in A):
        return f"{where}: M_d(q*) is complex"
    A = mpmath.matrix([[mpmath.re(x) for x in row] for row in A.tolist()])
    eig = mpmath.eigsy((A + A.T) / 2, eigvals_only=True)
    if min(eig) <= mpmath.mpf(10) ** -20 * max(abs(x) for x in eig):
        return (f"{where}: M_d(q*) is not positive definite, eigenvalues "
                f"{[mpmath.nstr(x, 6) for x in eig]}")
    return None


# --------------------------------------------------------------------------- the check

def g_perp(G):
    """Rows spanning the left nullspace of G: the nullspace of G^T over the rational functions
    (SymPy DomainMatrix) with the non-polynomial atoms of G (sin(q), sqrt(...), ...) standing
    in as independent symbols (then G_perp G = 0 holds identically; the numeric check of
    the rank n - rank G is in check()).  Denominators of G's columns and of G_perp's rows are
    cleared (scaling does not change the annihilator).  None if G_perp is empty."""
    atoms = sorted(G.atoms(sp.Function) | {e for e in G.atoms(sp.Pow)
                                           if not e.exp.is_Integer}, key=sp.default_sort_key)
    dum = [sp.Dummy(f"a{i}") for i in range(len(atoms))]
    Gd = G.xreplace(dict(zip(atoms, dum)))

    def clear(vec):
        vec = [sp.together(e) for e in vec]
        den = sp.lcm([sp.fraction(e)[1] for e in vec]) if vec else 1
        return [sp.expand(sp.cancel(e * den)) for e in vec]
    A = sp.Matrix([clear(list(Gd[:, j])) for j in range(G.cols)])       # m x n, = scaled G^T
    try:
        N = DomainMatrix.from_Matrix(A).to_field().nullspace().to_Matrix()
        rows = [clear(list(N[i, :])) for i in range(N.rows)]
    except Exception:  # noqa: BLE001  (not a polynomial matrix: SymPy's own nullspace)
        rows = [clear(list(v)) for v in A.nullspace(simplify=False)]
    if not rows:
        return None
    return sp.Matrix(rows).xreplace(dict(zip(dum, atoms)))


def num_rank(A):
    if A.rows == 0 or A.cols == 0:
        return 0
    sv = mpmath.svd_r(A, compute_uv=False)
    return sum(1 for x in sv if x > mpmath.mpf(10) ** -20 * max(max(sv), 1))


def check(spec, res, seed=1, sym_seconds=2.5, log=print):
    """Returns (skip_reason or None, list of failures)."""
    if not spec.mech or res.get("kind") not in (None, "mechanical"):
        return "skip: not mechanical / no M_d", []
    if res.get("status") != "solved":
        return f"skip: not mechanical / no M_d (status {res.get('status')})", []
    if not res.get("M_d") or not res.get("J_2"):
        return "skip: not mechanical / no M_d (no M_d / J_2 in the result)", []
    ns, q, p, n = spec.ns, spec.q, spec.p, len(spec.q)
    fails = []
    vals = dict(spec.values)
    for c in (res.get("kinetic") or {}).get("constants") or []:     # [{name, role, value?}]
        if isinstance(c, dict) and c.get("name") and c.get("value") is not None:
            vals[ns.sym(c["name"])] = ns.parse(c["value"], f"kinetic.constants.{c['name']}")
    exact = (res.get("design_choice") or {}).get("exact") or {}
    for k, v in exact.items():
        vals[ns.sym(k)] = ns.parse(v, f"design_choice.exact.{k}")
    for _ in range(5):       # parameter values given in terms of others
        vals = {k: sp.sympify(v).xreplace(vals) for k, v in vals.items()}

    def fix(m):
        return m.xreplace(vals)
    Md = fix(ns.matrix(res["M_d"], "M_d"))
    J2 = fix(ns.matrix(res["J_2"], "J_2"))
    M, G = fix(spec.M), fix(spec.G)
    if Md.shape != (n, n) or J2.shape != (n, n):
        return None, [f"shape: M_d {Md.shape}, J_2 {J2.shape}, expected {(n, n)}"]
    if Md.atoms(sp.core.function.AppliedUndef) or J2.atoms(sp.core.function.AppliedUndef):
        fails.append("M_d / J_2 still contain unknown functions")
        return None, fails
    Gp = g_perp(G)
    if Gp is None:
        return "skip: fully actuated (G_perp empty), nothing to match", fails
    pv = sp.Matrix(p)

    # ---- symbolic attempts (informational; the numeric checks decide)
    t_end = time.monotonic() + sym_seconds
    proved = {}

    def attempt(name, exprs_fn):
        if sym_seconds <= 0:
            return
        try:
            proved[name] = budget(t_end - time.monotonic(),
                                  lambda: all(sym_zero(e) for e in exprs_fn()))
        except Timeout:
            proved[name] = None
        except Exception:  # noqa: BLE001  (SymPy internal trouble: not proved)
            proved[name] = False

    attempt("M_d symmetric", lambda: list(Md - Md.T))
    attempt("J_2 skew-symmetric", lambda: list(J2 + J2.T))
    t = sp.Dummy("t")

    def lin_exprs():
        out = []
        for e in J2:
            num, den = sp.fraction(sp.together(e))
            if den.free_symbols & set(p):
                out.append(e.xreplace({s: t * s for s in p}) - t * e)
                continue
            poly = sp.Poly(sp.expand(num), *p)
            out += [c for mon, c in poly.terms() if sum(mon) != 1]
        return out
    attempt("J_2 linear in p", lin_exprs)

    def E_exprs():
        Mi, Mdi = M.inv(), Md.inv()
        t1 = sp.Matrix([(pv.T * sp.diff(Mi, x) * pv)[0] for x in q])
        t2 = Md * Mi * sp.Matrix([(pv.T * sp.diff(Mdi, x) * pv)[0] for x in q])
        return list(Gp * (t1 - t2 + 2 * J2 * Mdi * pv))
    attempt("kinetic matching E = 0", E_exprs)

    # ---- numeric checks at random points
    free = sorted((Md.free_symbols | J2.free_symbols | M.free_symbols | G.free_symbols
                   | Gp.free_symbols) - set(q) - set(p), key=str)
    args = q + p + free
    lam = {k: sp.lambdify(args, v, "mpmath") for k, v in
           {"M": M, "Md": Md, "J2": J2, "Gp": Gp, "G": G}.items()}
    dlam = {k: [sp.lambdify(args, sp.diff(v, x), "mpmath") for x in q]
            for k, v in (("M", M), ("Md", Md))}
    rng = random.Random(seed)
    centre = [0.0] * n
    if spec.qstar:
        try:
            centre = [float(sp.N(spec.qstar[s].xreplace(vals))) for s in q]
        except TypeError:
            pass
    worst = {k: mpmath.mpf(0) for k in ("sym", "skew", "lin", "E")}
    bad = {}
    good = 0
    for _ in range(20 * NPOINTS):
        qv = [mpmath.mpf(c + rng.uniform(-1, 1)) for c in centre]
        pp = [mpmath.mpf(rng.choice((-1, 1)) * rng.uniform(0.2, 2)) for _ in p]
        p2 = [mpmath.mpf(rng.uniform(-2, 2)) for _ in p]
        fv = [mpmath.mpf(rng.uniform(0.5, 2)) for _ in free]
        a = qv + pp + fv
        Mv, Mdv, Jv, Gpv, Gv = (to_mp(lam[k], a) for k in ("M", "Md", "J2", "Gp", "G"))
        dM = [to_mp(f, a) for f in dlam["M"]]
        dMd = [to_mp(f, a) for f in dlam["Md"]]
        if any(x is None for x in [Mv, Mdv, Jv, Gpv, Gv] + dM + dMd):
            continue
        if any(abs(mpmath.im(x)) > 0 for x in list(Gv) + list(Gpv)):
            continue         # outside the real domain of G (square roots)
        Gv = mpmath.matrix([[mpmath.re(Gv[i, j]) for j in range(Gv.cols)] for i in range(n)])
        Gpv = mpmath.matrix([[mpmath.re(Gpv[i, j]) for j in range(n)] for i in range(Gpv.rows)])
        if num_rank(Gpv) < Gpv.rows or Gpv.rows + num_rank(Gv) != n:
            continue         # a singular point of G or of this G_perp
        if total(Gpv * Gv) > TOL * total(absmat(Gpv) * absmat(Gv)):
            fails.append("checker: G_perp G != 0 numerically (bug in g_perp)")
            return None, fails
        try:
            x1 = mpmath.lu_solve(Mv, mpmath.matrix(pp))         # M^-1 p
            x2 = mpmath.lu_solve(Mdv, mpmath.matrix(pp))        # M_d^-1 p
            if abs(mpmath.det(Mdv)) < 1e-20 * total(Mdv) ** n:
                continue
        except ZeroDivisionError:
            continue
        g1 = mpmath.matrix([-(x1.T * dM[k] * x1)[0] for k in range(n)])
        g2 = mpmath.matrix([-(x2.T * dMd[k] * x2)[0] for k in range(n)])
        y = mpmath.lu_solve(Mv, g2)
        E = Gpv * (g1 - Mdv * y + 2 * Jv * x2)
        # one scale for all rows: the size of the terms before any cancellation
        scale = max(absmat(Gpv) * (absmat(g1) + absmat(Mdv) * absmat(y)
                                   + 2 * absmat(Jv) * absmat(x2)))
        rel = max(abs(x) for x in E) / max(scale, mpmath.mpf(10) ** -40)
        # symmetry, skewness, linearity J(a p + b p2) = a J(p) + b J(p2)
        ca, cb = mpmath.mpf(rng.uniform(0.5, 2)), mpmath.mpf(-rng.uniform(0.5, 2))
        Jp2 = to_mp(lam["J2"], qv + p2 + fv)
        Jmix = to_mp(lam["J2"], qv + [ca * u + cb * v for u, v in zip(pp, p2)] + fv)
        if Jp2 is None or Jmix is None:
            continue
        good += 1
        tiny = mpmath.mpf(10) ** -40
        here = {"sym": total(Mdv - Mdv.T) / max(total(Mdv), tiny),
                "skew": total(Jv + Jv.T) / max(total(Jv), tiny),
                "lin": total(Jmix - ca * Jv - cb * Jp2) / max(total(ca * Jv) + total(cb * Jp2),
                                                              tiny),
                "E": rel}
        for k, r in here.items():
            worst[k] = max(worst[k], r)
            if r > TOL and k not in bad:
                bad[k] = (r, ", ".join(f"{s}={mpmath.nstr(v, 6)}" for s, v in
                                       zip(args, qv + pp + fv)))
        if good >= NPOINTS:
            break
    if good < NPOINTS:
        fails.append(f"only {good} of {NPOINTS} random points evaluable (poles everywhere, "
                     f"or G_perp of the wrong rank?)")
    names = {"sym": "M_d symmetric", "skew": "J_2 skew-symmetric", "lin": "J_2 linear in p",
             "E": "kinetic matching E = 0"}
    for k, name in names.items():
        if proved.get(name) is True and k in bad:
            fails.append(f"{name}: proved symbolically but fails numerically (checker bug?)")
        if k in bad:
            r, at = bad[k]
            fails.append(f"{name}: FAILS, relative residual {mpmath.nstr(r, 3)} > 1e-15 at "
                         f"({at})")
        sym_s = {True: "symbolic: 0", False: "symbolic: not proved",
                 None: "symbolic: time budget" if sym_seconds > 0 else "symbolic: skipped"
                 }[proved.get(name)]
        log(f"  {name:26s} {'ok  ' if k not in bad else 'FAIL'} ({sym_s}; numeric max "
            f"{mpmath.nstr(worst[k], 3)} at {good} points)")

    # ---- M_d(q*) positive definite
    kin = res.get("kinetic") or {}
    claim = kin.get("M_d_positive_at_equilibrium")
    const = kin.get("constant")
    if spec.qstar is None:
        if claim is not None or const:
            fails.append("M_d(q*) positive definite: design.equilibrium does not give q*")
    else:
        Mds = Md.xreplace({s: v.xreplace(vals) for s, v in spec.qstar.items()})
        if claim is True:
            msg = posdef(Mds, "kinetic.M_d_positive_at_equilibrium is true")
            fails += [msg] if msg else []
            log(f"  {'M_d(q*) positive definite':26s} {'FAIL' if msg else 'ok  '} (claimed)")
        elif claim is False and not Mds.free_symbols:
            msg = posdef(Mds, "")
            if msg is None:
                fails.append("kinetic.M_d_positive_at_equilibrium is false, but M_d(q*) is "
                             "positive definite")
            log(f"  {'M_d(q*) not pos. definite':26s} {'ok  ' if msg else 'FAIL'} (claimed)")
        if const and ns.sym(const) in Mds.free_symbols:
            for c in kin.get("admissible_constants") or []:
                msg = posdef(Mds.xreplace({ns.sym(const): sp.Integer(c)}),
                             f"kinetic.admissible_constants: {const} = {c}")
                fails += [msg] if msg else []
                log(f"  {f'M_d(q*) pos. def. {const}={c}':26s} {'FAIL' if msg else 'ok  '} "
                    f"(admissible constant)")
    return None, fails


def check_one(spec, res, log=print, sym_seconds=2.5):
    return check(spec if isinstance(spec, Spec) else Spec(spec), res, sym_seconds=sym_seconds,
                 log=log)


# --------------------------------------------------------------------------- self-test

def self_test(binary):
    here = os.path.dirname(os.path.abspath(__file__))
    spec_path = os.path.join(here, "..", "..", "specs", "pendubot.yaml")
    good = run_tool(binary, spec_path, False)
    spec = Spec(spec_path)
    J01, J10 = good["J_2"][0][1], good["J_2"][1][0]

    def mut(**edits):
        d = copy.deepcopy(good)
        for k, v in edits.items():
            keys = k.split("__")
            obj = d
            for key in keys[:-1]:
                obj = obj[int(key)] if isinstance(obj, list) else obj[key]
            obj[int(keys[-1]) if isinstance(obj, list) else keys[-1]] = v
        return d
    cases = [
        ("unmodified pendubot result", good, None),
        ("J_2 scaled by 2", mut(J_2=[["0", f"2*({J01})"], [f"2*({J10})", "0"]]),
         "kinetic matching E = 0"),
        ("J_2 with its sign flipped", mut(J_2=[["0", f"-({J01})"], [f"-({J10})", "0"]]),
         "kinetic matching E = 0"),
        ("J_2 set to zero", mut(J_2=[["0", "0"], ["0", "0"]]), "kinetic matching E = 0"),
        ("M_d(2,2) perturbed by 1e-6", mut(M_d__1__1=f"({good['M_d'][1][1]}) + 1/1000000"),
         "kinetic matching E = 0"),
        ("M_d(1,2) perturbed (not symmetric)", mut(M_d__0__1=f"({good['M_d'][0][1]}) + 1/1000"),
         "M_d symmetric"),
        ("non-skew J_2 (J_2(2,1) := J_2(1,2))", mut(J_2__1__0=J01), "J_2 skew-symmetric"),
        ("J_2 quadratic in p (entries times p1)",
         mut(J_2=[["0", f"p1*({J01})"], [f"p1*({J10})", "0"]]), "J_2 linear in p"),
        ("admissible constant -1 (M_d22 = -c3 < 0)",
         mut(kinetic__admissible_constants=[1, 2, -1]), "kinetic.admissible_constants: C = -1"),
        ("M_d_positive_at_equilibrium true for C = -1",
         mut(kinetic__M_d_positive_at_equilibrium=True,
             design_choice={"exact": {"C": "-1"}, "values": {"C": -1.0}, "margin": 0.0,
                            "method": "selftest"}),
         "kinetic.M_d_positive_at_equilibrium is true"),
    ]
    allok = True
    t0 = time.monotonic()
    with tempfile.TemporaryDirectory() as tmp:
        # the command line, once accepting and once rejecting
        procs = []
        for k, (label, res, expect) in enumerate(cases[:2]):
            path = os.path.join(tmp, f"r{k}.json")
            with open(path, "w") as fh:
                json.dump(res, fh)
            procs.append((label, expect, subprocess.Popen(
                [sys.executable, os.path.abspath(__file__), "--json", path, spec_path,
                 "--symbolic-seconds", "0"],          # (symbolic: in-process below)
                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)))
        for label, res, expect in cases:
            # symbolic attempts only for the unmodified result (time); numerics decide
            skip, fails = check_one(spec, res, log=lambda *_: None,
                                    sym_seconds=2.5 if expect is None else 0)
            passed = not fails and not skip
            ok = passed if expect is None else any(f.startswith(expect) for f in fails)
            allok &= ok
            print(f"[{'ok' if ok else 'BAD'}] {label}: "
                  f"{'accepted' if passed else 'rejected'}"
                  f" (expected {'accept' if expect is None else 'reject by ' + repr(expect)})")
            for f in fails[:3] if not ok or not passed else []:
                print(f"        {f[:160]}")
            if skip:
                print(f"        {skip}")
        for label, expect, proc in procs:
            out, _ = proc.communicate()
            want = 0 if expect is None else 1
            ok = proc.returncode == want
            allok &= ok
            print(f"[{'ok' if ok else 'BAD'}] command line on '{label}': exit "
                  f"{proc.returncode} (expected {want})")
            if not ok:
                print(out[-1500:])
    print(f"self-test {'PASSED' if allok else 'FAILED'} ({len(cases)} cases, "
          f"{time.monotonic() - t0:.1f} s)")
    return 0 if allok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--idapbc")
    ap.add_argument("--json")
    ap.add_argument("--full", action="store_true", help="run the complete solve")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--symbolic-seconds", type=float, default=2.5,
                    help="time budget of the symbolic attempts (0: numeric only)")
    ap.add_argument("spec", nargs="?")
    a = ap.parse_args()
    if a.self_test:
        if not a.idapbc:
            ap.error("--self-test needs --idapbc BIN")
        return self_test(a.idapbc)
    if not a.spec or bool(a.idapbc) == bool(a.json):
        ap.print_usage(sys.stderr)
        return 2
    name = os.path.splitext(os.path.basename(a.spec))[0]
    try:
        if a.json:
            with open(a.json) as fh:
                res = json.load(fh)
        else:
            res = run_tool(a.idapbc, a.spec, a.full)
            if (res.get("status") == "solved" and res.get("kind") == "mechanical"
                    and not a.full and not (res.get("M_d") and res.get("J_2"))):
                res = run_tool(a.idapbc, a.spec, True)
        print(f"{name}:")
        skip, fails = check_one(a.spec, res, sym_seconds=a.symbolic_seconds)
    except Fail as exc:
        print(f"FAIL {name}: {exc}")
        return 1
    except Exception as exc:  # noqa: BLE001
        print(f"FAIL {name}: checker error {type(exc).__name__}: {exc}")
        return 1
    if skip:
        print(f"{skip} ({name})")
        return 0
    if fails:
        for f in fails:
            print(f"FAIL {name}: {f}")
        return 1
    print(f"PASS {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
