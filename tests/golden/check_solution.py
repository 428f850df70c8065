#!/usr/bin/env python3
"""Independent SymPy/mpmath verifier of the SOLUTIONS printed by `idapbc solve`.

Usage:
    check_solution.py --idapbc BIN SPEC.yaml [SPEC.yaml ...]
    check_solution.py --json RESULT.json SPEC.yaml      (check a saved result instead)
    check_solution.py --self-test [--idapbc BIN]        (shows that doctored results are rejected)

Options: --points N (random points, default 12), --seed S, --timeout SECONDS, -v (details).

Nothing the tool claims is trusted (its `verified` flag in particular).  For every spec:

* the result is parsed with SymPy, every identifier mapped explicitly (`Pi` -> pi; names
  such as I, E, S, N, beta, gamma, lambda stay plain real symbols);
* the PDEs are the ones in the JSON (`pdes`); they are also compared, by row space at random
  points, with an independent derivation from the spec (check_pdes.Spec, when it can be
  imported), and every check below is repeated against those independently derived rows;
* for each invariant phi and EVERY pde a of its unknown: X_a phi = 0 (for `implicit`
  solutions X_a = sum P_i d/dx_i + R d/du over the variables and the unknown);
* for the particular u_p: X_a u_p = rhs_a (with u := u_p when the rhs contains u);
* the general solution, with Phi replaced by a concrete random function, solves every pde
  (explicit) or is annihilated by every X_a (implicit);
* the invariants are functionally independent (numerical Jacobian rank == count);
* the number of invariants is compared with an independent count n - rank(Lie closure)
  (brackets computed here symbolically, ranks numerically) and with `expected_invariants`;
* `incompatible` is checked independently: the closure of the augmented fields
  X_a + f_a d/du has larger rank than that of the X_a (a vertical direction is generated);
  the obstruction must not vanish identically, and for two commuting operators it is
  compared with X_1 f_2 - X_2 f_1;
* `expect: {status, invariants}` in the spec, and the exit status of the tool.

All numerical checks: mpmath at 50 digits, >= 10 random points with random positive
parameter values in [0.3, 2], poles skipped, relative tolerance 1e-30.

A `verified: true` solution that fails any check is reported as a WRONG CLAIM.
Exit 0 only if every spec passes; 1 otherwise; 2 on usage errors.
"""

import argparse
import json
import os
import random
import re
import subprocess
import sys
import tempfile

import mpmath
import sympy as sp
import yaml
from sympy.core.function import AppliedUndef
from sympy.parsing.sympy_parser import (convert_xor, parse_expr,
                                        standard_transformations)

DPS = 50
mpmath.mp.dps = DPS
TOL = mpmath.mpf(10) ** -30
RANK_TOL = mpmath.mpf(10) ** -25
MIN_POINTS = 10
TRANSFORMS = standard_transformations + (convert_xor,)
FUNCS = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "exp": sp.exp, "log": sp.log,
         "sqrt": sp.sqrt, "asin": sp.asin, "acos": sp.acos, "atan": sp.atan,
         "sinh": sp.sinh, "cosh": sp.cosh, "tanh": sp.tanh, "abs": sp.Abs}
PARSER_GLOBALS = {"Integer": sp.Integer, "Float": sp.Float, "Rational": sp.Rational,
                  "Symbol": sp.Symbol, "Function": sp.Function}
IDENT = re.compile(r"(?<![0-9.A-Za-z_])[A-Za-z_][A-Za-z_0-9]*")

HERE = os.path.dirname(os.path.abspath(__file__))


class Fail(Exception):
    pass


def sym(name):
    return sp.Symbol(name, real=True)


# --------------------------------------------------------------------------- parsing

class Parser:
    """Parse GiNaC-syntax strings with an explicit table for every identifier."""

    def __init__(self, funcs=None, lets=None):
        self.funcs = dict(funcs or {})          # unknown functions of the spec
        self.lets = dict(lets or {})            # let name -> expression
        self.syms = {}

    def symbol(self, name):
        if name not in self.syms:
            self.syms[name] = sym(name)
        return self.syms[name]

    def parse(self, text, where="", extra=None):
        if isinstance(text, bool) or text is None:
            raise Fail(f"{where}: expected an expression, got {text!r}")
        if isinstance(text, (int, float)):
            return sp.nsimplify(text, rational=True) if isinstance(text, float) \
                else sp.Integer(text)
        if not isinstance(text, str):
            raise Fail(f"{where}: expected an expression string, got {text!r}")
        # every identifier is renamed to a private token first, so that names that are
        # Python keywords or SymPy names (lambda, I, E, S, N, beta, ...) stay plain symbols
        local = {}
        for ident in set(IDENT.findall(text)):
            tok = "QQ_" + ident
            if extra and ident in extra:
                local[tok] = extra[ident]
            elif ident in FUNCS:
                local[tok] = FUNCS[ident]
            elif ident == "Pi":
                local[tok] = sp.pi
            elif ident in self.funcs:
                local[tok] = self.funcs[ident]
            elif ident in self.lets:
                local[tok] = self.lets[ident]
            else:
                local[tok] = self.symbol(ident)
        safe = IDENT.sub(lambda m: "QQ_" + m.group(0), text)
        try:
            expr = parse_expr(safe, local_dict=local, global_dict=dict(PARSER_GLOBALS),
                              transformations=TRANSFORMS, evaluate=True)
        except Exception as exc:  # noqa: BLE001
            raise Fail(f"{where}: cannot parse {text!r}: {exc}") from None
        if not isinstance(expr, sp.Expr):
            raise Fail(f"{where}: {text!r} is not an expression")
        return expr


class SpecInfo:
    def __init__(self, path):
        with open(path) as fh:
            raw = yaml.safe_load(fh)
        if not isinstance(raw, dict):
            raise Fail(f"{path}: not a mapping")
        self.raw = raw
        self.path = path
        self.params = [str(p) for p in (raw.get("parameters") or {})]
        self.funcs = {str(u): sp.Function(str(u)) for u in (raw.get("unknowns") or {})}
        self.parser = Parser(self.funcs)
        lets = {}
        for name, text in (raw.get("let") or {}).items():
            lets[str(name)] = self.parser.parse(text, f"let.{name}")
            self.parser.lets = dict(lets)
        self.expect = raw.get("expect") if isinstance(raw.get("expect"), dict) else None


def independent_rows(path, parser):
    """Rows [P..., R] derived from the spec by check_pdes.py (independent of the tool)."""
    try:
        sys.path.insert(0, HERE)
        import check_pdes  # noqa: E402
    except Exception as exc:  # noqa: BLE001
        return None, f"check_pdes.py not importable ({exc})"
    try:
        spec = check_pdes.Spec(path)
    except Exception as exc:  # noqa: BLE001
        return None, f"check_pdes could not derive the PDEs ({exc})"
    rows = []
    for r in spec.rows:
        repl = {s: parser.symbol(s.name) for r_ in [r] for e in r_
                for s in sp.sympify(e).free_symbols}
        rows.append([sp.sympify(e).xreplace(repl) for e in r])
    return (spec.unknown, list(spec.variables), rows), None


# --------------------------------------------------------------------------- numerics

class Points:
    """Random evaluation points: every symbol except those given is drawn in [0.3, 2]."""

    def __init__(self, rng):
        self.rng = rng

    def draw(self, symbols):
        return {s: mpmath.mpf(self.rng.uniform(0.3, 2.0)) for s in symbols}


def ev(expr, point):
    """Evaluate at 50 digits; None on a pole / non-finite value."""
    try:
        e = sp.sympify(expr).xreplace({s: sp.Float(mpmath.nstr(v, DPS + 5), DPS + 5)
                                       for s, v in point.items()})
        val = sp.N(e, DPS)
    except (ZeroDivisionError, ValueError, TypeError, OverflowError):
        return None
    if val.has(sp.zoo, sp.oo, -sp.oo, sp.nan) or val.free_symbols:
        return None
    try:
        c = mpmath.mpc(complex(0)) + mpmath.mpmathify(sp.Float(sp.re(val), DPS)) \
            + 1j * mpmath.mpmathify(sp.Float(sp.im(val), DPS))
    except (TypeError, ValueError):
        return None
    if not mpmath.isfinite(c.real) or not mpmath.isfinite(c.imag):
        return None
    if abs(c) > mpmath.mpf(10) ** 40:
        return None
    return c


def residual_zero(terms, point):
    """terms: expressions whose sum should vanish.  Returns (ok, rel) or None at a pole."""
    vals = [ev(t, point) for t in terms]
    if any(v is None for v in vals):
        return None
    total = abs(sum(vals))
    scale = max([abs(v) for v in vals] + [mpmath.mpf(0)])
    if scale == 0:
        return True, mpmath.mpf(0)
    rel = total / scale
    return rel <= TOL, rel


def num_rank(rows_vals):
    normed = []
    for r in rows_vals:
        nr = mpmath.sqrt(sum(abs(v) ** 2 for v in r))
        if nr > mpmath.mpf(10) ** -40:
            normed.append([v / nr for v in r])
    if not normed:
        return 0
    m = mpmath.matrix(normed)
    sv = mpmath.svd_c(m, compute_uv=False)
    return sum(1 for s in sv if abs(s) > RANK_TOL)


def rank_at_points(fields, coords, free, pts, npts=3):
    """Max numerical rank of the list of fields (lists of expressions) over npts points."""
    best = 0
    got = 0
    for _ in range(npts * 10):
        p = pts.draw(free)
        vals = []
        bad = False
        for f in fields:
            row = [ev(e, p) for e in f]
            if any(v is None for v in row):
                bad = True
                break
            vals.append(row)
        if bad:
            continue
        best = max(best, num_rank(vals))
        got += 1
        if got >= npts:
            break
    return best


def apply_field(field, coords, f):
    return [c * sp.diff(f, x) for c, x in zip(field, coords) if c != 0]


def bracket(A, B, coords):
    return [sum(A[i] * sp.diff(B[j], coords[i]) - B[i] * sp.diff(A[j], coords[i])
                for i in range(len(coords))) for j in range(len(coords))]


def closure_rank(fields, coords, free, pts, max_rounds=4, max_ops=4000):
    """Rank of the Lie closure of `fields` (numerical ranks at random points)."""
    dim = len(coords)
    basis = []
    rank = 0
    for f in fields:
        r = rank_at_points(basis + [f], coords, free, pts)
        if r > rank:
            basis.append(f)
            rank = r
    new = list(basis)
    rounds = 0
    closed = True
    while new and rank < dim:
        rounds += 1
        if rounds > max_rounds:
            closed = False
            break
        nxt = []
        for a in new:
            for b in basis:
                if a is b:
                    continue
                br = bracket(a, b, coords)
                if sum(sp.count_ops(e) for e in br) > max_ops:
                    br = [sp.cancel(sp.together(e)) for e in br]
                r = rank_at_points(basis + [br], coords, free, pts)
                if r > rank:
                    basis.append(br)
                    nxt.append(br)
                    rank = r
                    if rank == dim:
                        break
            if rank == dim:
                break
        new = nxt
    return rank, closed


# --------------------------------------------------------------------------- checks

class Report:
    def __init__(self, name, verbose):
        self.name = name
        self.fails = []
        self.wrong_claims = []
        self.notes = []
        self.verbose = verbose

    def fail(self, msg, claim=False):
        self.fails.append(msg)
        if claim:
            self.wrong_claims.append(msg)

    def note(self, msg):
        self.notes.append(msg)


def check_identity(rep, what, terms_fn, free, pts, claim_verified, npoints):
    """terms_fn(point-independent) -> list of expressions whose sum must vanish."""
    terms = terms_fn
    good = 0
    worst = mpmath.mpf(0)
    for _ in range(npoints * 8):
        p = pts.draw(free)
        r = residual_zero(terms, p)
        if r is None:
            continue
        ok, rel = r
        good += 1
        worst = max(worst, rel)
        if not ok:
            pt = ", ".join(f"{k}={mpmath.nstr(v, 8)}" for k, v in p.items())
            rep.fail(f"{what}: residual relative {mpmath.nstr(rel, 5)} at ({pt})",
                     claim=claim_verified)
            return False
        if good >= npoints:
            break
    if good < MIN_POINTS:
        rep.fail(f"{what}: only {good} evaluable points (poles everywhere?)",
                 claim=False)
        return False
    return True


def concrete_phi(k, rng):
    zs = sp.symbols(f"z0:{k}") if k else ()
    c = [sp.Rational(rng.randint(1, 9), rng.randint(1, 9)) for _ in range(2 * k + 2)]
    body = c[0]
    for i, z in enumerate(zs):
        body += c[1 + i] * z + c[1 + k + i] * z ** 2 / 3
    if k >= 2:
        body += c[-1] * zs[0] * zs[1]
    return sp.Lambda(zs, body) if k else None, body


def check_solution_entry(rep, sol, pdes, parser, all_params, pts, rng, npoints,
                         label, indep=None):
    unk = sol.get("unknown")
    claimed = sol.get("verified") is True
    implicit = bool(sol.get("implicit"))
    my = [p for p in pdes if p.get("unknown") == unk]
    if not my:
        rep.fail(f"{unk}: no pde in `pdes` has this unknown", claim=claimed)
        return {}
    u = parser.symbol(unk)
    pvars = [parser.symbol(v) for v in my[0]["variables"]]
    for p in my:
        if [parser.symbol(v) for v in p["variables"]] != pvars:
            rep.fail(f"{unk}: pdes with different variable lists")
    ops = []
    for k, p in enumerate(my):
        co = [parser.parse(c, f"pdes.{unk}[{k}].coefficients") for c in p["coefficients"]]
        rhs = parser.parse(p["rhs"], f"pdes.{unk}[{k}].rhs")
        if len(co) != len(pvars):
            rep.fail(f"{unk}: pde {k} has {len(co)} coefficients for {len(pvars)} variables")
            return {}
        ops.append((co, rhs))
    sets = [("json pdes", ops)]
    if indep is not None:
        sets.append(("independently derived pdes", indep))
    has_u_coef = any(u in sp.sympify(e).free_symbols for co, r in ops for e in co)
    has_funcs = any(sp.sympify(e).atoms(AppliedUndef) for co, r in ops for e in co + [r])

    coords = pvars + [u] if implicit else pvars
    svars = [parser.symbol(v) for v in (sol.get("variables") or [])]
    if sol.get("status") in ("solved", "partial") and svars and svars != coords:
        rep.fail(f"{unk}: solution variables {sol.get('variables')} != "
                 f"{[str(c) for c in coords]} expected for implicit={implicit}")
    if has_u_coef and not implicit:
        rep.fail(f"{unk}: coefficients contain {unk} but the solution is not implicit",
                 claim=claimed)
    info = {"n_inv": len(sol.get("invariants") or []),
            "particular": sol.get("particular") is not None}
    if has_funcs:
        rep.note(f"{unk}: pdes contain unknown functions; solution checks skipped")
        return info

    def free_of(exprs):
        fs = set(all_params)
        for e in exprs:
            fs |= sp.sympify(e).free_symbols
        fs |= set(coords) | {u}
        return fs

    invs = []
    for i, s in enumerate(sol.get("invariants") or []):
        phi = parser.parse(s, f"{unk}.invariants[{i}]")
        if not implicit and u in phi.free_symbols:
            rep.fail(f"{unk}: invariant {s!r} contains {unk} but the solution is not "
                     f"implicit", claim=claimed)
        invs.append((s, phi))
    part = sol.get("particular")
    up = parser.parse(part, f"{unk}.particular") if part is not None else None

    for setname, ops_ in sets:
        for a, (co, rhs) in enumerate(ops_):
            field = co + [rhs] if implicit else co
            for s, phi in invs:
                terms = apply_field(field, coords, phi)
                free = free_of(terms)
                check_identity(rep, f"{unk}: invariant {s!r} is not annihilated by "
                               f"X_{a} ({setname})", terms, free, pts, claimed, npoints)
            if up is not None:
                if implicit:
                    rep.fail(f"{unk}: particular given for an implicit solution")
                    continue
                terms = [c.xreplace({u: up}) * sp.diff(up, x) for c, x in zip(co, coords)]
                terms.append(-rhs.xreplace({u: up}))
                free = free_of(terms)
                check_identity(rep, f"{unk}: particular {part!r} fails X_{a} u_p = rhs_{a}"
                               f" ({setname})", terms, free, pts, claimed, npoints)
        # the general solution with a concrete Phi
        gen = sol.get("general")
        if gen and sol.get("status") in ("solved", "partial"):
            lam, _ = concrete_phi(len(invs), rng)
            extra = {"Phi": sp.Function("Phi"), "C": parser.symbol("C__const")}
            text = gen
            m = re.match(rf"^\s*{re.escape(unk)}\s*=(?!=)", text)
            if m:
                text = text[m.end():]
            try:
                if "=" in text:
                    lhs, rhs_ = text.split("=", 1)
                    g = parser.parse(lhs, f"{unk}.general", extra) - \
                        parser.parse(rhs_, f"{unk}.general", extra)
                else:
                    g = parser.parse(text, f"{unk}.general", extra)
            except Fail as exc:
                if setname == "json pdes":
                    rep.fail(f"{exc} (the `general` field is not in the expression syntax)")
                continue
            phis = g.atoms(AppliedUndef)
            phis = [f for f in phis if f.func.__name__ == "Phi"]
            for f in phis:
                if len(f.args) != len(invs):
                    rep.fail(f"{unk}: general {gen!r}: Phi has {len(f.args)} arguments, "
                             f"{len(invs)} invariants")
            if lam is not None:
                g = g.replace(sp.Function("Phi"), lam)
            elif phis:
                g = g.xreplace({f: sp.Integer(3) for f in phis})
            for a, (co, rhs) in enumerate(ops_):
                if implicit:
                    terms = apply_field(co + [rhs], coords, g)
                else:
                    terms = [c * sp.diff(g, x) for c, x in zip(co, coords)]
                    terms.append(-rhs.xreplace({u: g}))
                free = free_of(terms)
                check_identity(rep, f"{unk}: general solution {gen!r} (Phi := concrete) fails"
                               f" pde {a} ({setname})", terms, free, pts, claimed, npoints)

    # functional independence
    if invs:
        jac = [[sp.diff(phi, x) for x in coords] for _, phi in invs]
        r = rank_at_points(jac, coords, free_of([e for row in jac for e in row]), pts)
        if r != len(invs):
            rep.fail(f"{unk}: the {len(invs)} invariants are not functionally independent "
                     f"(Jacobian rank {r})", claim=claimed)

    # independent count of invariants (Lie closure) and compatibility
    fields_x = [co for co, _ in ops]
    base_free = free_of([e for co, r in ops for e in co + [r]])
    if implicit:
        rk, closed = closure_rank([co + [r] for co, r in ops], coords, base_free, pts)
        expected = len(coords) - rk
        info["indep_expected"] = expected
        info["compatible"] = rk <= len(pvars)
    else:
        rk, closed = closure_rank(fields_x, pvars, base_free, pts)
        expected = len(pvars) - rk
        info["indep_expected"] = expected
        aug = [co + [r] for co, r in ops]
        rk_aug, closed2 = closure_rank(aug, pvars + [u], base_free, pts)
        info["compatible"] = rk_aug == rk
        closed = closed and closed2
    info["closed"] = closed
    if not closed:
        rep.note(f"{unk}: Lie closure not finished within the round limit; counts are lower "
                 f"bounds on the rank")
    st = sol.get("status")
    if st in ("solved", "partial"):
        if len(invs) > expected and closed:
            rep.fail(f"{unk}: {len(invs)} invariants but the Lie closure (rank {rk}) allows "
                     f"only {expected}", claim=claimed)
        if sol.get("expected_invariants") is not None and closed and \
                sol.get("expected_invariants") != expected:
            rep.fail(f"{unk}: expected_invariants {sol.get('expected_invariants')} (closure "
                     f"rank {sol.get('closure_rank')}) but the independent Lie closure has "
                     f"rank {rk}, i.e. {expected} invariants")
        if len(invs) > (sol.get("expected_invariants") or 0):
            rep.fail(f"{unk}: {len(invs)} invariants > expected_invariants "
                     f"{sol.get('expected_invariants')}")
        if not info["compatible"] and closed:
            rep.fail(f"{unk}: status {st} but the system is INCOMPATIBLE "
                     f"(closure of the augmented fields X_a + f_a d/d{unk} contains "
                     f"d/d{unk}" + (": no integral surface exists)" if implicit else ")"),
                     claim=True)
        if st == "solved":
            if closed and len(invs) < expected:
                rep.fail(f"{unk}: status solved with {len(invs)} of {expected} invariants",
                         claim=True)
            nonhom = any(sp.simplify(r) != 0 for _, r in ops)
            if not implicit and nonhom and up is None:
                rep.fail(f"{unk}: status solved but no particular solution", claim=True)
            if implicit and not invs:
                rep.fail(f"{unk}: status solved but an implicit solution with no invariant "
                         f"(general {sol.get('general')!r}) is empty", claim=True)
    return info


def check_obstruction(rep, result, pdes, parser, all_params, pts, npoints, infos):
    obs = result.get("obstruction")
    sols = result.get("solutions") or []
    bad = [s for s in sols if s.get("status") == "incompatible"]
    if not bad:
        return
    # A kinetic-energy incompatibility (mechanical specs) is not a property of the
    # potential-energy PDE checked here; its obstruction must still be nonzero (below).
    kinetic_incompatible = (result.get("kinetic") or {}).get("status") == "incompatible"
    for s in bad:
        info = infos.get(s.get("unknown"), {})
        if info.get("compatible") is True and info.get("closed") and not kinetic_incompatible:
            rep.fail(f"{s.get('unknown')}: claimed incompatible, but the independent closure "
                     f"test finds the system compatible (no vertical direction generated)",
                     claim=True)
    if obs is None:
        obs = next((s.get("obstruction") for s in bad if s.get("obstruction")), None)
    if obs is None:
        rep.fail("status incompatible without an obstruction")
        return
    o = parser.parse(obs, "obstruction")
    free = set(all_params) | o.free_symbols
    nz = 0
    tries = 0
    for _ in range(40):
        v = ev(o, pts.draw(free))
        if v is None:
            continue
        tries += 1
        if abs(v) > mpmath.mpf(10) ** -30:
            nz += 1
    if nz == 0:
        rep.fail(f"obstruction {obs!r} vanishes at all {tries} points (identically zero?)",
                 claim=True)
        return
    # two commuting operators: compare with X_1 f_2 - X_2 f_1
    unk = bad[0].get("unknown")
    my = [p for p in pdes if p.get("unknown") == unk]
    if len(my) == 2:
        xs = [parser.symbol(v) for v in my[0]["variables"]]
        (c1, f1), (c2, f2) = [([parser.parse(c) for c in p["coefficients"]],
                               parser.parse(p["rhs"])) for p in my]
        br = bracket(c1, c2, xs)
        freeb = set(all_params) | set(xs)
        comm = rank_at_points([br], xs, freeb, pts) == 0
        if comm:
            cc = sum(a * sp.diff(f2, x) for a, x in zip(c1, xs)) - \
                sum(a * sp.diff(f1, x) for a, x in zip(c2, xs))
            ratios = []
            for _ in range(40):
                p = pts.draw(freeb | o.free_symbols)
                a, b = ev(o, p), ev(cc, p)
                if a is None or b is None:
                    continue
                if abs(b) < mpmath.mpf(10) ** -30:
                    if abs(a) > mpmath.mpf(10) ** -30:
                        rep.fail(f"obstruction {obs!r} nonzero where X_1 f_2 - X_2 f_1 = 0")
                        return
                    continue
                ratios.append(a / b)
                if len(ratios) >= 8:
                    break
            if ratios and all(abs(r - ratios[0]) <= mpmath.mpf(10) ** -25 * abs(ratios[0])
                              for r in ratios):
                rep.note(f"obstruction = {mpmath.nstr(ratios[0].real, 6)} * "
                         f"(X_1 f_2 - X_2 f_1) (commuting operators)")
            else:
                rep.note("obstruction is X_1 f_2 - X_2 f_1 times a NON-constant factor")


def compare_rows(rep, pdes, indep, parser, all_params, pts):
    """Row space of the JSON pdes == row space of the independent derivation."""
    unk, vars_, rows = indep
    my = [p for p in pdes if p.get("unknown") == unk]
    if not my:
        rep.note(f"no JSON pde for {unk}; row comparison skipped")
        return False
    if [str(v) for v in my[0]["variables"]] != list(vars_):
        rep.fail(f"pdes variables {my[0]['variables']} != spec variables {vars_}")
        return False
    theirs = [[parser.parse(c) for c in p["coefficients"]] + [parser.parse(p["rhs"])]
              for p in my]
    if any(sp.sympify(e).atoms(AppliedUndef) for r in rows + theirs for e in r):
        rep.note("pdes contain unknown functions: row comparison skipped")
        return False
    free = set(all_params) | {e_ for r in rows + theirs for e in r
                              for e_ in sp.sympify(e).free_symbols}
    for _ in range(3):
        r1 = rank_at_points(rows, None, free, pts, 1)
        r2 = rank_at_points(theirs, None, free, pts, 1)
        r3 = rank_at_points(rows + theirs, None, free, pts, 1)
        if not (r1 == r2 == r3):
            rep.fail(f"JSON pdes differ from the independent derivation (row ranks ours "
                     f"{r1}, theirs {r2}, stacked {r3})", claim=True)
            return False
    return True


def check_result(path, result, rc, npoints, seed, verbose):
    name = os.path.splitext(os.path.basename(path))[0]
    rep = Report(name, verbose)
    rng = random.Random(seed)
    pts = Points(rng)
    try:
        spec = SpecInfo(path)
    except Exception as exc:  # noqa: BLE001
        rep.fail(f"cannot read spec: {exc}")
        return rep, {}
    parser = spec.parser
    all_params = [parser.symbol(p) for p in spec.params]
    status = result.get("status")
    summary = {"status": status, "timing_ms": result.get("timing_ms"),
               "n_inv": 0, "particular": False}
    if status == "error":
        rep.fail(f"tool error: {result.get('error')}")
        return rep, summary
    if rc is not None:
        want = {"solved": 0, "partial": 1, "incompatible": 1, "unsolved": 1}.get(status)
        if want is not None and rc != want:
            rep.fail(f"exit status {rc} but status {status} (want {want})")
    pdes = result.get("pdes") or []
    sols = result.get("solutions") or []
    if status in ("solved", "partial", "incompatible", "unsolved") and not sols:
        rep.fail("no `solutions` entry")
    indep, why = independent_rows(path, parser)
    if indep is None and isinstance(spec.raw.get("pde"), dict):
        # our own reading of a `pde:` spec (the equations as given)
        try:
            pde = spec.raw["pde"]
            rows = [[parser.parse(c, "spec coefficients") for c in eq["coefficients"]]
                    + [parser.parse(eq["rhs"], "spec rhs")] for eq in pde["equations"]]
            indep = (pde.get("unknown", "u"), [str(v) for v in pde["variables"]], rows)
            rep.note(why + "; using this checker's own reading of the pde spec")
            why = None
        except Exception as exc:  # noqa: BLE001
            why = f"{why}; own reading failed too ({exc})"
    indep_ops = {}
    if indep is None:
        rep.note(why)
    else:
        if compare_rows(rep, pdes, indep, parser, all_params, pts):
            unk, _, rows = indep
            rep.note(f"JSON pdes for {unk} match the independent derivation (row space)")
            indep_ops[unk] = [(r[:-1], r[-1]) for r in rows]
    infos = {}
    for sol in sols:
        st = sol.get("status")
        if st == "error":
            rep.fail(f"{sol.get('unknown')}: error {sol.get('reason')}")
        try:
            infos[sol.get("unknown")] = check_solution_entry(
                rep, sol, pdes, parser, all_params, pts, rng, npoints, name,
                indep=indep_ops.get(sol.get("unknown")))
        except Fail as exc:
            rep.fail(str(exc), claim=sol.get("verified") is True)
        except Exception as exc:  # noqa: BLE001
            rep.fail(f"{sol.get('unknown')}: checker exception {type(exc).__name__}: {exc}")
        if sol.get("status") in ("partial", "unsolved"):
            rep.note(f"{sol.get('unknown')}: {sol.get('status')}: {sol.get('reason')}")
    try:
        check_obstruction(rep, result, pdes, parser, all_params, pts, npoints, infos)
    except Fail as exc:
        rep.fail(str(exc))
    # top-level status consistent with the solutions
    st_sol = [s.get("status") for s in sols]
    if status == "solved" and any(s != "solved" for s in st_sol):
        rep.fail(f"status solved but solution statuses {st_sol}", claim=True)
    summary["n_inv"] = sum(len(s.get("invariants") or []) for s in sols)
    summary["particular"] = any(s.get("particular") is not None for s in sols)
    summary["indep_expected"] = [i.get("indep_expected") for i in infos.values()]
    if spec.expect:
        es = spec.expect.get("status")
        if es is not None and es != status:
            rep.fail(f"expect.status {es} but got {status}")
        ei = spec.expect.get("invariants")
        if ei is not None and ei != summary["n_inv"]:
            rep.fail(f"expect.invariants {ei} but got {summary['n_inv']}")
    return rep, summary


def run_tool(binary, path, timeout):
    try:
        proc = subprocess.run([binary, "solve", path, "--format", "json"],
                              capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, None, f"timed out after {timeout}s"
    try:
        return json.loads(proc.stdout), proc.returncode, None
    except json.JSONDecodeError:
        return None, proc.returncode, (f"unreadable output (rc {proc.returncode}): "
                                       f"{proc.stdout[:200]!r} {proc.stderr[:300]!r}")


def print_report(path, rep, summary):
    ok = not rep.fails
    s = summary or {}
    tm = s.get("timing_ms")
    tm = f"{tm:.1f}" if isinstance(tm, (int, float)) else "-"
    print(f"{'OK  ' if ok else 'FAIL'} {rep.name:32s} status={s.get('status')!s:12s} "
          f"invariants={s.get('n_inv', 0)} (independent count {s.get('indep_expected')}) "
          f"particular={'yes' if s.get('particular') else 'no'} timing_ms={tm}")
    for w in rep.wrong_claims:
        print(f"    WRONG CLAIM: {w}")
    for f in rep.fails:
        if f not in rep.wrong_claims:
            print(f"    failure: {f}")
    if rep.verbose or not ok:
        for n in rep.notes:
            print(f"    note: {n}")
    elif rep.notes:
        for n in rep.notes:
            if "partial" in n or "unsolved" in n or "obstruction" in n:
                print(f"    note: {n}")
    return ok


# --------------------------------------------------------------------------- self-test

SELF_SPEC = """name: selftest_lin
parameters: {a: 1.5}
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["x", "a*y"]
      rhs: "x^2"
"""

SELF_GOOD = {
    "kind": "pde", "name": "selftest_lin", "status": "solved", "timing_ms": 1.0,
    "pdes": [{"unknown": "u", "variables": ["x", "y"], "coefficients": ["x", "a*y"],
              "rhs": "x^2"}],
    "pfaffian": [],
    "solutions": [{"unknown": "u", "status": "solved", "variables": ["x", "y"],
                   "implicit": False, "closure_rank": 1, "expected_invariants": 1,
                   "invariants": ["y*x^(-a)"], "invariant_methods": [],
                   "particular": "x^2/2", "particular_method": "",
                   "general": "Phi(y*x^(-a)) + x^2/2", "verified": True,
                   "verified_by": "symbolic"}]}

SELF_INCOMPAT_SPEC = """name: selftest_inc
pde:
  variables: [x, y]
  equations:
    - coefficients: [1, 0]
      rhs: "y"
    - coefficients: [0, 1]
      rhs: "0"
"""


def self_test(binary):
    import copy
    cases = []
    good = copy.deepcopy(SELF_GOOD)
    cases.append(("correct result", SELF_SPEC, good, True))
    d = copy.deepcopy(SELF_GOOD)
    d["solutions"][0]["invariants"] = ["y*x^a"]
    d["solutions"][0]["general"] = "Phi(y*x^a) + x^2/2"
    cases.append(("wrong invariant y*x^a", SELF_SPEC, d, False))
    d = copy.deepcopy(SELF_GOOD)
    d["solutions"][0]["particular"] = "x^2/2 + 1e-20*x*y"
    cases.append(("particular off by 1e-20*x*y", SELF_SPEC, d, False))
    d = copy.deepcopy(SELF_GOOD)
    d["solutions"][0]["particular"] = "x^2"
    d["solutions"][0]["general"] = "Phi(y*x^(-a)) + x^2"
    cases.append(("wrong particular x^2", SELF_SPEC, d, False))
    d = copy.deepcopy(SELF_GOOD)
    d["solutions"][0]["invariants"] = ["y*x^(-a)", "y^2*x^(-2*a) + 1"]
    d["solutions"][0]["general"] = "Phi(y*x^(-a), y^2*x^(-2*a) + 1) + x^2/2"
    cases.append(("dependent second invariant", SELF_SPEC, d, False))
    d = copy.deepcopy(SELF_GOOD)
    d["pdes"][0]["rhs"] = "x^3"
    d["solutions"][0]["particular"] = "x^3/3"
    d["solutions"][0]["general"] = "Phi(y*x^(-a)) + x^3/3"
    cases.append(("consistent with a WRONG pde (rhs x^3)", SELF_SPEC, d, False))
    d = copy.deepcopy(SELF_GOOD)
    d["solutions"][0]["general"] = "Phi(y*x^(-a)) + x^2"
    cases.append(("wrong general solution", SELF_SPEC, d, False))
    inc = {"kind": "pde", "name": "selftest_inc", "status": "incompatible",
           "obstruction": "1", "timing_ms": 1.0,
           "pdes": [{"unknown": "u", "variables": ["x", "y"], "coefficients": ["1", "0"],
                     "rhs": "y"},
                    {"unknown": "u", "variables": ["x", "y"], "coefficients": ["0", "1"],
                     "rhs": "0"}],
           "solutions": [{"unknown": "u", "status": "incompatible", "variables": ["x", "y"],
                          "implicit": False, "invariants": [], "particular": None,
                          "verified": False}]}
    cases.append(("true incompatibility, obstruction -1*...", SELF_INCOMPAT_SPEC,
                  copy.deepcopy(inc), True))
    d = copy.deepcopy(inc)
    d["obstruction"] = "x - x"
    cases.append(("obstruction identically zero", SELF_INCOMPAT_SPEC, d, False))
    d = copy.deepcopy(inc)
    d["pdes"][0]["rhs"] = "x"
    d["obstruction"] = "1"
    cases.append(("claimed incompatible but compatible", SELF_INCOMPAT_SPEC, d, False))
    d = copy.deepcopy(inc)
    d["status"] = "solved"
    d["solutions"][0].update({"status": "solved", "invariants": [], "particular": "x*y",
                              "general": "x*y + C", "verified": True})
    cases.append(("'solved' an incompatible system", SELF_INCOMPAT_SPEC, d, False))
    allok = True
    with tempfile.TemporaryDirectory() as tmp:
        for label, spec_text, result, should_pass in cases:
            sp_path = os.path.join(tmp, "spec.yaml")
            with open(sp_path, "w") as fh:
                fh.write(spec_text)
            js_path = os.path.join(tmp, "r.json")
            with open(js_path, "w") as fh:
                json.dump(result, fh)
            proc = subprocess.run([sys.executable, os.path.abspath(__file__), "--json",
                                   js_path, sp_path], capture_output=True, text=True)
            passed = proc.returncode == 0
            good_ = passed == should_pass
            allok &= good_
            print(f"[{'ok' if good_ else 'BAD'}] {label}: checker "
                  f"{'accepted' if passed else 'rejected'} "
                  f"(expected {'accept' if should_pass else 'reject'})")
            for line in proc.stdout.strip().splitlines()[1:3]:
                print(f"        {line.strip()}")
        if binary:
            sp_path = os.path.join(tmp, "spec.yaml")
            with open(sp_path, "w") as fh:
                fh.write(SELF_SPEC)
            proc = subprocess.run([sys.executable, os.path.abspath(__file__), "--idapbc",
                                   binary, sp_path], capture_output=True, text=True)
            print(f"[info] the tool itself on the self-test spec: "
                  f"{proc.stdout.strip().splitlines()[0] if proc.stdout.strip() else proc.stderr}")
    print("self-test", "PASSED" if allok else "FAILED")
    return 0 if allok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--idapbc")
    ap.add_argument("--json")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--points", type=int, default=12)
    ap.add_argument("--seed", type=int, default=20240611)
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("-v", "--verbose", action="store_true")
    ap.add_argument("specs", nargs="*")
    args = ap.parse_args()
    if args.self_test:
        return self_test(args.idapbc)
    if args.points < MIN_POINTS:
        args.points = MIN_POINTS
    if not args.specs or (not args.idapbc and not args.json) or \
            (args.json and len(args.specs) != 1):
        ap.print_usage(sys.stderr)
        return 2
    allok = True
    wrong = []
    for path in args.specs:
        if args.json:
            with open(args.json) as fh:
                result = json.load(fh)
            rc, err = None, None
        else:
            result, rc, err = run_tool(args.idapbc, path, args.timeout)
        name = os.path.splitext(os.path.basename(path))[0]
        if err:
            rep = Report(name, args.verbose)
            rep.fail(err)
            print_report(path, rep, {"status": "-"})
            allok = False
            continue
        rep, summary = check_result(path, result, rc, args.points, args.seed, args.verbose)
        allok &= print_report(path, rep, summary)
        wrong += [(name, w) for w in rep.wrong_claims]
    if wrong:
        print(f"\n*** {len(wrong)} WRONG CLAIM(S): verified/solved but failing the "
              f"independent check ***", file=sys.stderr)
        for n, w in wrong:
            print(f"*** {n}: {w}", file=sys.stderr)
    return 0 if allok else 1


if __name__ == "__main__":
    sys.exit(main())
