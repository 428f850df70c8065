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
* `expect: {status, invariants}` in the spec, and the exit status of the tool;
* the controller, read against this checker's own reading of the spec (lets substituted;
  K_v = design.Kv, default the identity as in the spec reader; momenta p1..pn unless
  `mechanical.p`).  When `equilibrium.assignable` is true:
  - PCH: (J - R) grad H + g u == (J_d - R_d) grad H_d, and H_d - H solves the matching PDEs
    g_perp (J_d - R_d) grad H_a = g_perp ((J - R) - (J_d - R_d)) grad H (g_perp from an SVD
    of g at each point);
  - mechanical (eq. (2a)): M_d, J_2 from the JSON (M_d symmetric and equal to the spec's
    design where it has no unknowns, J_2 skew), q' = M^-1 p == M^-1 M_d grad_p H_d,
    H_d == p' M_d^-1 p / 2 + V_d, p' = -grad_q H + G u == -M_d M^-1 grad_q H_d +
    (J_2 - G K_v G') grad_p H_d, and V_d = H_d(p = 0) solves G_perp (grad V - M_d M^-1
    grad V_d) = 0;
  - H_d == H_d_general (and V_d) with Phi := equilibrium.Phi; equilibrium.x == the spec's x*;
  - grad H_d(x*) = 0 (symbolic if cheap, always numerically at the parameter values, 1e-9);
  - the Hessian of H_d at x* is positive definite (mpmath eigsy) and equals
    hessian_eigenvalues to 1e-6 relative;
  - equilibrium.region (a sampled estimate, not re-derived): x* and boundary_point inside
    box, H_d(boundary_point) - H_d(x*) == level (1e-3 relative), H_d increasing at 40 points
    of the segment from x* to boundary_point, level <= limit_level.
  The identities are checked at 20 random points (random parameter values, every fourth
  point at the spec's values), mpmath at 30 digits, relative tolerance 1e-15.
  When it is false: `reason` must be non-empty; with H_d0 = H_d_general (PCH) or V_d
  (mechanical) with Phi := 0 and the invariants = the arguments of Phi, either
  grad H_d0(x*) is not in the row space of the invariants' Jacobian (no Phi gives a
  critical point), or, with a the least-squares grad Phi(xi*) (compared with the JSON's a),
  the Hessian of H_d0 + a.xi at x* restricted to the kernel of that Jacobian has an
  eigenvalue <= 1e-9 (its inertia is compared with restricted_eigenvalues), or M_d(q*) is
  not positive definite.  Otherwise the claim is refuted with an explicit
  Phi = a.(xi - xi*) + kappa |xi - xi*|^2 / 2.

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
POINTS_DEFAULT = 12           # --points, also what the self-test's cases are checked with
SEED_DEFAULT = 20240611       # --seed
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
    try:
        sv = mpmath.svd_c(m, compute_uv=False)
    except RuntimeError:  # mpmath's SVD sometimes does not converge: retry with more digits
        try:
            with mpmath.workdps(2 * mpmath.mp.dps):
                sv = mpmath.svd_c(mpmath.matrix(normed), compute_uv=False)
        except RuntimeError:
            return gram_schmidt_rank(normed)
    return sum(1 for s in sv if abs(s) > RANK_TOL)


def gram_schmidt_rank(rows):
    """Rank of unit rows by modified Gram-Schmidt (fallback when the SVD fails)."""
    basis = []
    for r in rows:
        v = list(r)
        for b in basis:
            c = sum(x * mpmath.conj(y) for x, y in zip(v, b))
            v = [x - c * y for x, y in zip(v, b)]
        nv = mpmath.sqrt(sum(abs(x) ** 2 for x in v))
        if nv > RANK_TOL:
            basis.append([x / nv for x in v])
    return len(basis)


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
            extra = {"Phi": sp.Function("Phi")}
            if "C" not in parser.syms:  # an arbitrary constant, unless the spec names a C
                extra["C"] = parser.symbol("C__const")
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


# --------------------------------------------------------------------------- controller

CDPS = 30                        # working precision of the controller checks
CTOL = mpmath.mpf(10) ** -15     # relative tolerance of the identities at 30 digits
CPOINTS = 20                     # random points per identity (random parameters too)


class CtlSpec:
    """This checker's own reading of the spec's model and design (lets substituted)."""

    def __init__(self, spec):
        raw = spec.raw
        P = spec.parser
        self.P = P
        design = raw.get("design") if isinstance(raw.get("design"), dict) else {}
        self.design = design
        self.values = {}
        for k, v in (raw.get("parameters") or {}).items():
            if v is not None and not isinstance(v, bool):
                self.values[P.symbol(str(k))] = v
        self.params = [P.symbol(p) for p in spec.params]
        self.kind = "pch" if "states" in raw else ("mechanical" if "mechanical" in raw
                                                   else "pde")

        def mat(rows, where):
            if not isinstance(rows, list) or not all(isinstance(r, list) for r in rows):
                raise Fail(f"{where}: not a matrix")
            return sp.Matrix([[P.parse(v, f"{where}[{i}][{j}]") for j, v in enumerate(r)]
                              for i, r in enumerate(rows)])

        self.mat = mat
        if self.kind == "pch":
            self.x = [P.symbol(str(s)) for s in raw["states"]]
            self.H = P.parse(raw["H"], "H")
            self.J = mat(raw["J"], "J")
            self.R = mat(raw["R"], "R")
            self.g = mat(raw["g"], "g")
            self.Jd = mat(design["J_d"], "design.J_d") if "J_d" in design else self.J
            self.Rd = mat(design["R_d"], "design.R_d") if "R_d" in design else self.R
            self.coords = list(self.x)
        elif self.kind == "mechanical":
            mech = raw["mechanical"]
            self.q = [P.symbol(str(s)) for s in mech["q"]]
            n = len(self.q)
            pn = mech.get("p") or [f"p{i + 1}" for i in range(n)]
            self.p = [P.symbol(str(s)) for s in pn]
            self.M = mat(mech["M"], "mechanical.M")
            self.V = P.parse(mech["V"], "mechanical.V")
            self.G = mat(mech["G"], "mechanical.G")
            m = self.G.shape[1]
            kv = design.get("Kv")
            if kv is None:
                self.Kv = sp.eye(m)          # the spec reader's default (build_model.cpp)
            elif isinstance(kv, list):
                self.Kv = mat(kv, "design.Kv")
            else:
                self.Kv = sp.Matrix([[P.parse(kv, "design.Kv")]])
            self.coords = self.q + self.p
        eq = design.get("equilibrium")
        self.xstar = None
        if isinstance(eq, dict):
            base = self.x if self.kind == "pch" else getattr(self, "q", [])
            xs = {}
            for s in base:
                if s.name not in eq:
                    raise Fail(f"design.equilibrium: no value for {s.name}")
                xs[s] = P.parse(eq[s.name], f"design.equilibrium.{s.name}")
            if self.kind == "mechanical":
                for s in self.p:
                    xs[s] = sp.Integer(0)
            self.xstar = xs


def _mp(v):
    if isinstance(v, (mpmath.mpf, mpmath.mpc)):
        return v
    return mpmath.mpmathify(v)


class NumFn:
    """A list (or matrix) of SymPy expressions evaluated with mpmath at CDPS digits."""

    def __init__(self, exprs, syms):
        self.syms = list(syms)
        flat = list(exprs)
        for e in flat:
            if sp.sympify(e).atoms(AppliedUndef):
                raise Fail(f"unexpected unknown function in {sp.sstr(e)[:120]}")
        self.n = len(flat)
        self.f = sp.lambdify(self.syms, flat, modules=["mpmath"]) if flat else None

    def __call__(self, point):
        if self.f is None:
            return []
        args = [point[s] for s in self.syms]
        with mpmath.workdps(CDPS):
            vals = self.f(*args)
        out = []
        for v in vals:
            v = _mp(v)
            if isinstance(v, mpmath.mpc):
                if abs(v.imag) > mpmath.mpf(10) ** -20 * max(1, abs(v.real)):
                    raise ValueError("complex value")
                v = v.real
            if not mpmath.isfinite(v) or abs(v) > mpmath.mpf(10) ** 25:
                raise ValueError("non-finite")
            out.append(v)
        return out


def free_syms(exprs):
    out = set()
    for e in exprs:
        out |= sp.sympify(e).free_symbols
    return out


def mpmat(vals, rows, cols):
    m = mpmath.matrix(rows, cols)
    for i in range(rows):
        for j in range(cols):
            m[i, j] = vals[i * cols + j]
    return m


def left_null(A):
    """Rows of a full-rank left annihilator of the numeric n x m matrix A (SVD)."""
    n, m = A.rows, A.cols
    U, S, V = mpmath.svd_r(A, full_matrices=True)
    smax = max([abs(S[i]) for i in range(min(n, m))] + [mpmath.mpf(0)])
    r = sum(1 for i in range(min(n, m)) if abs(S[i]) > mpmath.mpf(10) ** -20 * max(smax, 1))
    return mpmath.matrix([[U[i, j] for i in range(n)] for j in range(r, n)]) if r < n \
        else None, r


def right_null(A, tol=mpmath.mpf(10) ** -20):
    """Orthonormal basis (columns) of the kernel of the numeric k x n matrix A."""
    k, n = A.rows, A.cols
    if k == 0:
        return mpmath.eye(n)
    U, S, V = mpmath.svd_r(A, full_matrices=True)
    smax = max([abs(S[i]) for i in range(min(k, n))] + [mpmath.mpf(0)])
    r = sum(1 for i in range(min(k, n)) if abs(S[i]) > tol * max(smax, 1))
    if r == n:
        return None
    return mpmath.matrix([[V[j, i] for j in range(r, n)] for i in range(n)])


def lstsq(A, b):
    """Minimum-norm least-squares solution of A x = b (numeric, SVD); (x, full column rank)."""
    n, m = A.rows, A.cols
    U, S, V = mpmath.svd_r(A, full_matrices=True)
    smax = max([abs(S[i]) for i in range(min(n, m))] + [mpmath.mpf(0)])
    x = mpmath.matrix(m, 1)
    r = 0
    for i in range(min(n, m)):
        if abs(S[i]) > mpmath.mpf(10) ** -20 * max(smax, 1):
            r += 1
            c = sum(U[j, i] * b[j] for j in range(n)) / S[i]
            for j in range(m):
                x[j] += c * V[i, j]
    return x, r == m


def rel_close(a, b, tol):
    return abs(a - b) <= tol * max(abs(a), abs(b), mpmath.mpf(10) ** -12)


class ControllerCheck:
    def __init__(self, rep, spec, result, rng):
        self.rep = rep
        self.spec = spec
        self.result = result
        self.rng = rng
        self.cs = CtlSpec(spec)
        self.P = spec.parser
        self.phi = sp.Function("Phi")
        self._grads = {}
        self.fixed = set()  # symbols always at their values, never drawn at random
        self.use_design_choice()

    def use_design_choice(self):
        """design.tune: the tool's chosen values replace the written ones (every later output
        uses them); each must be a tuned parameter inside its box."""
        # The kinetic stage's constants at the values it reports (the design choice, below, may
        # replace them).
        for c in (self.result.get("kinetic") or {}).get("constants", []):
            if "value" in c:
                sym = self.P.symbol(str(c["name"]))
                self.cs.values[sym] = sp.Rational(sp.nsimplify(self.P.parse(c["value"], "kinetic.constants"), rational=True))
                self.fixed.add(sym)
        choice = self.result.get("design_choice")
        if not choice:
            return
        tune = (self.cs.design.get("tune") or {}) if isinstance(self.cs.design, dict) else {}
        # The kinetic stage's constants (integration constants, free functions taken constant).
        kinetic_constants = {c["name"] for c in (self.result.get("kinetic") or {}).get("constants", [])}
        for name, text in choice.get("exact", {}).items():
            value = sp.Rational(sp.nsimplify(text, rational=True))
            sym = self.P.symbol(str(name))
            if name in tune:
                lo, hi = (sp.nsimplify(str(b), rational=True) for b in tune[name])
                if not (lo <= value <= hi):
                    raise Fail(f"design_choice: {name} = {text} is outside its box [{lo}, {hi}]")
            elif (sym not in self.cs.values and name != "C" and not name.startswith("C_")
                  and name not in kinetic_constants):
                raise Fail(f"design_choice: {name} is neither tuned nor M_d's family constant")
            if sym in self.cs.values or name in tune or name in kinetic_constants:
                self.cs.values[sym] = value
            if name in kinetic_constants:  # a square root's argument may need its sign
                self.fixed.add(sym)

    # -- helpers
    def parse(self, text, where, extra=None):
        return self.P.parse(text, where, extra)

    def jmat(self, rows, where):
        if not isinstance(rows, list) or not all(isinstance(r, list) for r in rows):
            raise Fail(f"{where}: missing or not a matrix")
        return sp.Matrix([[self.parse(v, f"{where}[{i}][{j}]") for j, v in enumerate(r)]
                          for i, r in enumerate(rows)])

    def draw(self, syms, random_params=True):
        pt = {}
        for s in syms:
            if (not random_params or s in self.fixed) and s in self.cs.values:
                pt[s] = mpmath.mpmathify(self.cs.values[s])
            elif self.cs.kind == "mechanical" and s in self.cs.p:
                pt[s] = mpmath.mpf(self.rng.uniform(-2.0, 2.0))
            else:
                pt[s] = mpmath.mpf(self.rng.uniform(0.3, 2.0))
        return pt

    def identity(self, what, syms, residual_fn, claim=True, npoints=CPOINTS):
        """residual_fn(point) -> (residual list, scale list) ; all must vanish relatively."""
        return self.identities(syms, None, [(what, residual_fn)], claim, npoints)

    def identities(self, syms, prep, checks, claim=True, npoints=CPOINTS):
        """checks: [(what, fn)], fn(data) -> (residuals, scales), data = prep(point) (or the
        point).  Every residual must vanish relative to its scale at npoints points, most
        of them with random parameter values, every fourth at the spec's values."""
        good = 0
        alive = list(checks)
        ok = True
        for attempt in range(npoints * 6):
            random_params = attempt % 4 != 3
            pt = self.draw(syms, random_params)
            try:
                with mpmath.workdps(CDPS):
                    data = prep(pt) if prep else pt
                    outs = [fn(data) for _, fn in alive]
            except (ValueError, ZeroDivisionError, TypeError, OverflowError,
                    ArithmeticError):
                continue
            keep = []
            for (what, fn), (res, scale) in zip(alive, outs):
                sc = max([abs(v) for v in scale] + [mpmath.mpf(10) ** -12])
                worst = max([abs(v) for v in res] + [mpmath.mpf(0)]) / sc
                if worst > CTOL:
                    ptxt = ", ".join(f"{k}={mpmath.nstr(v, 6)}" for k, v in pt.items())
                    self.rep.fail(f"{what}: relative residual {mpmath.nstr(worst, 4)} at "
                                  f"({ptxt})", claim=claim)
                    ok = False
                else:
                    keep.append((what, fn))
            alive = keep
            good += 1
            if good >= npoints or not alive:
                return ok
        for what, _ in alive:
            self.rep.fail(f"{what}: only {good} evaluable points (poles everywhere?)")
        return False

    def xstar_point(self):
        """x* (and p = 0) at the parameter values, mpmath numbers."""
        cs = self.cs
        vals = {s: mpmath.mpmathify(v) for s, v in cs.values.items()}
        pt = dict(vals)
        for s, e in cs.xstar.items():
            fs = e.free_symbols - set(vals)
            if fs:
                raise Fail(f"equilibrium {s} = {e} needs values for {sorted(map(str, fs))}")
            pt[s] = NumFn([e], sorted(e.free_symbols, key=str))(pt)[0]
        return pt

    def chosen_phi(self, eqj, k):
        text = eqj.get("Phi")
        if not isinstance(text, str) or text.startswith("free"):
            return None
        xis = [sym(f"xi{i + 1}") for i in range(k)]
        body = self.parse(text, "equilibrium.Phi", {f"xi{i + 1}": xis[i] for i in range(k)})
        return sp.Lambda(tuple(xis), body) if k else body

    def phi_apps(self, expr):
        return [f for f in expr.atoms(AppliedUndef) if f.func.__name__ == "Phi"]

    def grad(self, f, coords):
        key = (f, tuple(coords))
        if key not in self._grads:
            self._grads[key] = [sp.diff(f, c) for c in coords]
        return self._grads[key]

    def hessian_num(self, f, coords, pt):
        n = len(coords)
        gr = self.grad(f, coords)
        idx = [(i, j) for i in range(n) for j in range(i, n)]
        hs = [sp.diff(gr[i], coords[j]) for i, j in idx]
        syms = sorted(free_syms(hs) | set(coords), key=str)
        vals = NumFn(hs, syms)(pt)
        m = mpmath.matrix(n, n)
        for (i, j), v in zip(idx, vals):
            m[i, j] = m[j, i] = v
        return m

    # -- the checks
    def run(self):
        res = self.result
        eqj = res.get("equilibrium")
        if not isinstance(eqj, dict):
            self.rep.note("no `equilibrium` in the result: controller checks skipped")
            return "none (no `equilibrium` in the result)"
        if self.cs.kind == "pde":
            return "pde kind"
        if eqj.get("assignable") is True:
            return self.assignable(eqj)
        return self.not_assignable(eqj)

    def assignable(self, eqj):
        rep, cs = self.rep, self.cs
        ctl = self.result.get("controller") or {}
        if not ctl.get("u") or not isinstance(self.result.get("H_d"), str):
            rep.fail("equilibrium.assignable is true but there is no controller.u / H_d",
                     claim=True)
            return "assignable, incomplete"
        if cs.xstar is None:
            rep.fail("equilibrium.assignable is true but the spec gives no equilibrium",
                     claim=True)
            return "assignable without x*"
        for key in ("grad_zero", "hessian_positive"):
            if eqj.get(key) is not True:
                rep.fail(f"equilibrium.assignable is true but {key} = {eqj.get(key)!r}",
                         claim=True)
        Hd = self.parse(self.result["H_d"], "H_d")
        if self.phi_apps(Hd) or Hd.atoms(AppliedUndef):
            rep.fail("H_d still contains an unknown function / Phi", claim=True)
            return "assignable, H_d with Phi"
        u = [self.parse(s, f"controller.u[{i}]") for i, s in enumerate(ctl["u"])]
        ok = True
        if cs.kind == "pch":
            ok &= self.pch_closed_loop(Hd, u)
        else:
            ok &= self.mech_closed_loop(Hd, u)
        ok &= self.general_consistency(Hd, eqj)
        ok &= self.x_consistency(eqj)
        ok &= self.grad_zero(Hd)
        ok &= self.hessian(Hd, eqj)
        ok &= self.region(Hd, eqj)
        return "assignable: " + ("all controller checks passed" if ok else "FAILED")

    # PCH: (J - R) grad H + g u == (J_d - R_d) grad H_d and the matching PDEs
    def pch_closed_loop(self, Hd, u):
        cs = self.cs
        x = cs.x
        n, m = cs.g.shape
        if len(u) != m:
            self.rep.fail(f"controller.u has {len(u)} components for {m} inputs", claim=True)
            return False
        gH = [sp.diff(cs.H, xi) for xi in x]
        gHd = self.grad(Hd, cs.coords)
        JR = list(cs.J - cs.R)
        JRd = list(cs.Jd - cs.Rd)
        exprs = JR + JRd + list(cs.g) + gH + gHd + u
        syms = sorted(free_syms(exprs) | set(x) | set(cs.params), key=str)
        fn = NumFn(exprs, syms)
        cut = np_cut([n * n, n * n, n * m, n, n, m])

        def parts(pt):
            v = fn(pt)
            a, b, g, h, hd, uu = [v[s] for s in cut]
            A, B, Gm = mpmat(a, n, n), mpmat(b, n, n), mpmat(g, n, m)
            return A, B, Gm, mpmath.matrix(h), mpmath.matrix(hd), mpmath.matrix(uu)

        def closed(d):
            A, B, Gm, h, hd, uu = d
            lhs = A * h + Gm * uu
            rhs = B * hd
            return [lhs[i] - rhs[i] for i in range(n)], \
                [e for i in range(n) for e in (lhs[i], rhs[i], (A * h)[i])]

        def matching(d):
            A, B, Gm, h, hd, uu = d
            gp, r = left_null(Gm)
            if r < m:
                raise ValueError("g rank-deficient here")
            if gp is None:
                return [], []
            lhs = gp * (B * (hd - h))
            rhs = gp * ((A - B) * h)
            return [lhs[i] - rhs[i] for i in range(lhs.rows)], \
                [e for i in range(lhs.rows) for e in (lhs[i], rhs[i])] + list(hd)

        ok = self.identities(syms, parts, [
            ("closed loop (J - R) grad H + g u != (J_d - R_d) grad H_d (controller.u / H_d "
             "wrong)", closed),
            ("H_d - H does not solve the matching PDEs g_perp (J_d - R_d) grad H_a = "
             "g_perp ((J - R) - (J_d - R_d)) grad H", matching)])
        if ok:
            self.rep.note(f"closed loop == (J_d - R_d) grad H_d and the matching PDEs hold "
                          f"at {CPOINTS} random points (random parameters)")
        return ok

    def md_matrix(self):
        cs = self.cs
        n = len(cs.q)
        Md = self.jmat(self.result.get("M_d"), "M_d")
        J2 = self.jmat(self.result.get("J_2"), "J_2")
        if Md.shape != (n, n) or J2.shape != (n, n):
            raise Fail(f"M_d / J_2 are not {n} x {n}")
        if Md.atoms(AppliedUndef):
            raise Fail("M_d still contains an unknown function")
        return Md, J2

    # Mechanical: eq. (2a) of the paper
    def mech_closed_loop(self, Hd, u):
        cs, rep = self.cs, self.rep
        q, p = cs.q, cs.p
        n, m = cs.G.shape
        if len(u) != m:
            rep.fail(f"controller.u has {len(u)} components for {m} inputs", claim=True)
            return False
        try:
            Md, J2 = self.md_matrix()
        except Fail as exc:
            rep.fail(str(exc), claim=True)
            return False
        ok = self.md_design(Md)
        Vd = Hd.xreplace({s: 0 for s in p})
        dM = [e for qi in q for e in sp.diff(cs.M, qi)]
        gV = [sp.diff(cs.V, qi) for qi in q]
        gall = self.grad(Hd, cs.coords)
        gqHd, gpHd = gall[:n], gall[n:]
        gVd = [sp.diff(Vd, qi) for qi in q]
        exprs = list(cs.M) + dM + gV + list(cs.G) + list(cs.Kv) + list(Md) + list(J2) + \
            gqHd + gpHd + u + [Hd, Vd] + gVd
        syms = sorted(free_syms(exprs) | set(q) | set(p) | set(cs.params), key=str)
        fn = NumFn(exprs, syms)
        cut = np_cut([n * n, n * n * n, n, n * m, m * m, n * n, n * n, n, n, m, 1, 1, n])

        def parts(pt):
            v = fn(pt)
            s = [v[c] for c in cut]
            M = mpmat(s[0], n, n)
            dMs = [mpmat(s[1][k * n * n:(k + 1) * n * n], n, n) for k in range(n)]
            d = dict(M=M, dM=dMs, gV=mpmath.matrix(s[2]), G=mpmat(s[3], n, m),
                     Kv=mpmat(s[4], m, m), Md=mpmat(s[5], n, n), J2=mpmat(s[6], n, n),
                     gq=mpmath.matrix(s[7]), gp=mpmath.matrix(s[8]), u=mpmath.matrix(s[9]),
                     Hd=s[10][0], Vd=s[11][0], gVd=mpmath.matrix(s[12]))
            d["pv"] = mpmath.matrix([pt[s_] for s_ in p])
            d["Minv"] = M ** -1
            return d

        def qdot(d):
            lhs = d["Minv"] * d["pv"]
            rhs = d["Minv"] * d["Md"] * d["gp"]
            return [lhs[i] - rhs[i] for i in range(n)], list(lhs) + list(rhs)

        def pdot(d):
            Minv, pv = d["Minv"], d["pv"]
            w = Minv * pv
            # grad_q of p' M^-1 p / 2 = -1/2 p' M^-1 (dM/dq_i) M^-1 p
            gqH = mpmath.matrix([-(w.T * d["dM"][i] * w)[0] / 2 + d["gV"][i]
                                 for i in range(n)])
            Gu = d["G"] * d["u"]
            lhs = -gqH + Gu
            damp = d["J2"] - d["G"] * d["Kv"] * d["G"].T
            rhs = -(d["Md"] * Minv) * d["gq"] + damp * d["gp"]
            return [lhs[i] - rhs[i] for i in range(n)], \
                list(lhs) + list(rhs) + list(gqH) + list(Gu)

        def energy(d):
            ke = (d["pv"].T * (d["Md"] ** -1) * d["pv"])[0] / 2
            return [d["Hd"] - ke - d["Vd"]], [d["Hd"], ke, d["Vd"]]

        def skew(d):
            J2, Md = d["J2"], d["Md"]
            return [J2[i, j] + J2[j, i] for i in range(n) for j in range(n)] + \
                [Md[i, j] - Md[j, i] for i in range(n) for j in range(n)], \
                [J2[i, j] for i in range(n) for j in range(n)] + \
                [Md[i, j] for i in range(n) for j in range(n)]

        def pe_pde(d):
            gp_, r = left_null(d["G"])
            if r < m:
                raise ValueError("G rank-deficient here")
            if gp_ is None:
                return [], []
            vec = d["gV"] - d["Md"] * d["Minv"] * d["gVd"]
            lhs = gp_ * vec
            return [lhs[i] for i in range(lhs.rows)], list(d["gV"]) + \
                list(d["Md"] * d["Minv"] * d["gVd"])

        ok &= self.identities(syms, parts, [
            ("J_2 is not skew-symmetric or M_d not symmetric", skew),
            ("q' = M^-1 p differs from M^-1 M_d grad_p H_d (grad_p H_d != M_d^-1 p)", qdot),
            ("H_d != p' M_d^-1 p / 2 + V_d with V_d = H_d(p = 0)", energy),
            ("closed loop p' = -grad_q H + G u differs from -M_d M^-1 grad_q H_d + "
             "(J_2 - G K_v G') grad_p H_d (controller.u / H_d wrong)", pdot),
            ("V_d = H_d(p = 0) does not solve the potential-energy PDE G_perp (grad V - "
             "M_d M^-1 grad V_d) = 0", pe_pde)])
        if ok:
            rep.note(f"closed loop == eq. (2a) target with K_v = {sp.sstr(cs.Kv.tolist())}, "
                     f"H_d = p'M_d^-1 p/2 + V_d and the PE-PDE hold at {CPOINTS} random "
                     f"points (random parameters)")
        return ok

    def md_design(self, Md):
        """The JSON M_d agrees with the spec's design (entries without unknowns)."""
        cs = self.cs
        n = len(cs.q)
        d = cs.design
        if "M_d" in d:
            tmpl, what = cs.mat(d["M_d"], "design.M_d"), "M_d"
            ours = Md
        elif "Md_Minv" in d:
            tmpl, what = cs.mat(d["Md_Minv"], "design.Md_Minv"), "Md_Minv"
            ours = Md * cs.M.inv()
        else:
            tmpl, what, ours = cs.M, "M_d = M (no design.M_d)", Md
        pairs = [(ours[i, j], tmpl[i, j]) for i in range(n) for j in range(n)
                 if not tmpl[i, j].atoms(AppliedUndef)]
        if not pairs:
            return True
        exprs = [a for a, _ in pairs] + [b for _, b in pairs]
        syms = sorted(free_syms(exprs) | set(cs.q) | set(cs.params), key=str)
        fn = NumFn(exprs, syms)
        k = len(pairs)

        def diff(pt):
            v = fn(pt)
            return [v[i] - v[k + i] for i in range(k)], v
        return self.identity(f"JSON M_d does not match the spec's design ({what})", syms, diff,
                             npoints=10)

    def general_consistency(self, Hd, eqj):
        """H_d == H_d_general with Phi := the chosen Phi; for mechanical also V_d."""
        ctl = self.result.get("controller") or {}
        ok = True
        cands = [("controller.H_d_general", ctl.get("H_d_general"), Hd)]
        if self.cs.kind == "mechanical" and isinstance(self.result.get("V_d"), str):
            cands.append(("V_d", self.result.get("V_d"),
                          Hd.xreplace({s: 0 for s in self.cs.p})))
        for what, text, target in cands:
            if not isinstance(text, str):
                continue
            g = self.parse(text, what, {"Phi": self.phi})
            apps = self.phi_apps(g)
            k = len(apps[0].args) if apps else 0
            lam = self.chosen_phi(eqj, k)
            if apps and lam is None:
                self.rep.note(f"{what}: no chosen Phi given; consistency with H_d skipped")
                continue
            if apps:
                g = g.replace(self.phi, lam) if k else g.xreplace({a: lam for a in apps})
            exprs = [g, target]
            syms = sorted(free_syms(exprs) | set(self.cs.coords) | set(self.cs.params),
                          key=str)
            fn = NumFn(exprs, syms)

            def diff(pt, fn=fn):
                v = fn(pt)
                return [v[0] - v[1]], v
            ok &= self.identity(f"{what} with Phi := equilibrium.Phi differs from H_d"
                                f"{'(p = 0)' if what == 'V_d' else ''}", syms, diff,
                                npoints=10)
        return ok

    def x_consistency(self, eqj):
        xj = eqj.get("x")
        if not isinstance(xj, dict):
            return True
        ok = True
        for s, e in self.cs.xstar.items():
            if s.name not in xj:
                self.rep.fail(f"equilibrium.x lacks {s.name}")
                ok = False
                continue
            theirs = self.parse(xj[s.name], f"equilibrium.x.{s.name}")
            syms = sorted(free_syms([e, theirs]) | set(self.cs.params), key=str)
            fn = NumFn([e, theirs], syms)

            def diff(pt, fn=fn):
                v = fn(pt)
                return [v[0] - v[1]], v + [mpmath.mpf(1)]
            ok &= self.identity(f"equilibrium.x.{s.name} = {xj[s.name]} is not the spec's "
                                f"{sp.sstr(e)}", syms, diff, npoints=5)
        return ok

    def grad_zero(self, Hd):
        cs, rep = self.cs, self.rep
        grads = self.grad(Hd, cs.coords)
        sub = [gr.xreplace(cs.xstar) for gr in grads]
        how = None
        if sum(sp.count_ops(e) for e in sub) < 600:
            try:
                if all(sp.simplify(e) == 0 for e in sub):
                    how = "symbolic"
            except Exception:  # noqa: BLE001
                how = None
        try:
            pt = self.xstar_point()
        except Fail as exc:
            if how:
                rep.note(f"grad H_d(x*) = 0 ({how}); numeric check skipped: {exc}")
                return True
            rep.fail(f"grad H_d(x*) = 0 not confirmed symbolically and {exc}")
            return False
        syms = sorted(free_syms(grads) | set(cs.coords), key=str)
        with mpmath.workdps(CDPS):
            vals = NumFn(grads, syms)(pt)
            # scale: the size of the terms of each component (sum of |terms|)
            terms = [t for gr in grads for t in sp.Add.make_args(gr)]
            tv = NumFn(terms, sorted(free_syms(terms) | set(cs.coords), key=str))(pt)
            scale = max([abs(v) for v in tv] + [mpmath.mpf(1)])
        worst = max(abs(v) for v in vals) if vals else 0
        if worst > mpmath.mpf(10) ** -9 * scale:
            rep.fail(f"grad H_d(x*) != 0 at the parameter values: "
                     f"{[mpmath.nstr(v, 6) for v in vals]}", claim=True)
            return False
        rep.note(f"grad H_d(x*) = 0 ({how or 'numeric'}; at the parameter values "
                 f"|grad| = {mpmath.nstr(worst, 3)})")
        return True

    def hessian(self, Hd, eqj):
        cs, rep = self.cs, self.rep
        try:
            pt = self.xstar_point()
        except Fail as exc:
            rep.note(f"Hessian check skipped: {exc}")
            return True
        with mpmath.workdps(CDPS):
            Hm = self.hessian_num(Hd, cs.coords, pt)
            Hm = (Hm + Hm.T) / 2
            ev = sorted(mpmath.eigsy(Hm, eigvals_only=True))
        if ev[0] <= 0:
            rep.fail(f"Hessian of H_d at x* is not positive definite: eigenvalues "
                     f"{[mpmath.nstr(v, 6) for v in ev]}", claim=True)
            return False
        theirs = eqj.get("hessian_eigenvalues")
        if not isinstance(theirs, list) or len(theirs) != len(ev):
            rep.fail(f"hessian_eigenvalues {theirs!r}: expected {len(ev)} numbers")
            return False
        try:
            th = sorted(mpmath.mpf(float(t)) for t in theirs)
        except (TypeError, ValueError):
            rep.fail(f"hessian_eigenvalues {theirs!r} are not numbers")
            return False
        for a, b in zip(ev, th):
            if not rel_close(a, b, mpmath.mpf(10) ** -6):
                rep.fail(f"hessian_eigenvalues {theirs} differ from the independent ones "
                         f"{[mpmath.nstr(v, 10) for v in ev]}", claim=True)
                return False
        rep.note(f"Hessian of H_d at x* positive definite, eigenvalues "
                 f"{[mpmath.nstr(v, 6) for v in ev]} agree with the JSON")
        return True

    # equilibrium.region, a sampled estimate (issue 13): not re-derived, but held against H_d:
    # x* and the boundary point in the box, H_d(boundary point) = H_d(x*) + level, and H_d
    # increasing along the segment from x* to the boundary point (the rule along that ray).
    def region(self, Hd, eqj):
        cs, rep = self.cs, self.rep
        r = eqj.get("region")
        if r is None:
            return True
        if not isinstance(r, dict) or not isinstance(r.get("estimated"), bool):
            rep.fail(f"equilibrium.region is not an object with `estimated`: {r!r}")
            return False
        if not r["estimated"]:
            if not r.get("reason"):
                rep.fail("equilibrium.region is not estimated, without a `reason`")
                return False
            rep.note(f"equilibrium.region not estimated: {r['reason']}")
            return True
        names = [str(c) for c in cs.coords]
        bp, box = r.get("boundary_point"), r.get("box")
        if not isinstance(bp, dict) or not isinstance(box, dict) or set(bp) != set(names) \
                or set(box) != set(names):
            rep.fail(f"equilibrium.region: box and boundary_point must name {names}")
            return False
        level, limit = r.get("level"), r.get("limit_level")
        if not isinstance(level, (int, float)) or not isinstance(limit, (int, float)) \
                or not 0 <= level <= limit:
            rep.fail(f"equilibrium.region: level {level!r} not in [0, limit_level {limit!r}]")
            return False
        try:
            pt = self.xstar_point()
        except Fail as exc:
            rep.note(f"equilibrium.region check skipped: {exc}")
            return True
        ok = True
        for c, name in zip(cs.coords, names):
            lo, hi = box[name]
            slack = 1e-9 * max(1.0, abs(lo), abs(hi))
            if not (lo - slack <= float(pt[c]) <= hi + slack
                    and lo - slack <= bp[name] <= hi + slack):
                rep.fail(f"equilibrium.region: x* or the boundary point outside the box in {name}",
                         claim=True)
                ok = False
        syms = sorted(free_syms([Hd]) | set(cs.coords), key=str)
        f = NumFn([Hd], syms)
        with mpmath.workdps(CDPS):
            H0 = f(pt)[0]
            prev = H0
            for k in range(1, 41):
                t = mpmath.mpf(k) / 40
                at = dict(pt)
                for c, name in zip(cs.coords, names):
                    at[c] = pt[c] + t * (mpmath.mpf(bp[name]) - pt[c])
                Hk = f(at)[0]
                if not Hk > prev:
                    rep.fail(f"equilibrium.region: H_d does not increase from x* to the boundary "
                             f"point (at {k}/40 of the way)", claim=True)
                    return False
                prev = Hk
            rise = prev - H0
        if abs(rise - level) > 1e-3 * max(abs(level), 1e-9):
            rep.fail(f"equilibrium.region: H_d(boundary_point) - H_d(x*) = {mpmath.nstr(rise, 8)}, "
                     f"not the level {level}", claim=True)
            return False
        if ok:
            rep.note(f"equilibrium.region: H_d(boundary_point) - H_d(x*) = level {level:.6g}, "
                     f"H_d increasing on the way, x* and the point in the box")
        return ok

    # -- not assignable with the spec's own Phi: confirm that this Phi fails
    def user_phi_fails(self, g, apps, eqj):
        rep, cs = self.rep, self.cs
        if len(apps) != 1 or not isinstance(eqj.get("Phi"), str):
            rep.note("the spec's Phi: claim not re-checked (no single Phi application)")
            return "not assignable (spec's Phi, skipped)"
        invs = list(apps[0].args)
        names = [d.get("name") for d in eqj.get("invariants_at_x") or []]
        if len(names) != len(invs):
            rep.fail("invariants_at_x does not name every argument of Phi")
            return "not assignable (spec's Phi, malformed)"
        # the spec's Phi, in the JSON's names for the invariants, with the invariants put in
        phi = self.parse(eqj["Phi"], "equilibrium.Phi", dict(zip(names, invs)))
        Vd = g.xreplace({apps[0]: phi})
        if cs.kind == "pch":
            Hd, coords = Vd, cs.coords
        else:
            Md, _ = self.md_matrix()
            p = sp.Matrix(cs.p)
            Hd, coords = (p.T * Md.inv() * p)[0, 0] / 2 + Vd, cs.coords
        try:
            pt = self.xstar_point()
        except Fail as exc:
            rep.note(f"the spec's Phi: not re-checked ({exc})")
            return "not assignable (spec's Phi, skipped)"
        with mpmath.workdps(CDPS):
            gr = [sp.diff(Hd, c) for c in coords]
            syms = sorted(free_syms(gr) | set(coords), key=str)
            gv = NumFn(gr, syms)(pt)
            if max(abs(v) for v in gv) > mpmath.mpf(10) ** -20:
                rep.note("not assignable CONFIRMED: grad H_d(x*) != 0 with the spec's Phi")
                return "not assignable: confirmed (spec's Phi, gradient)"
            Hm = self.hessian_num(Hd, coords, pt)
            ev = sorted(mpmath.eigsy((Hm + Hm.T) / 2, eigvals_only=True))
        if ev[0] > mpmath.mpf(10) ** -20 * max(abs(v) for v in ev):
            rep.fail(f"equilibrium.assignable is false, but the spec's Phi gives a positive "
                     f"definite Hessian at x* (eigenvalues {[mpmath.nstr(v, 6) for v in ev]})")
            return "not assignable: WRONG (spec's Phi works)"
        rep.note(f"not assignable CONFIRMED: with the spec's Phi the Hessian of H_d at x* has "
                 f"eigenvalues {[mpmath.nstr(v, 6) for v in ev]}")
        return "not assignable: confirmed (spec's Phi)"

    # -- not assignable: confirm that no Phi can make x* a strict minimum
    def not_assignable(self, eqj):
        rep, cs = self.rep, self.cs
        reason = eqj.get("reason")
        if not isinstance(reason, str) or not reason.strip():
            rep.fail("equilibrium.assignable is false without a `reason`")
        if cs.xstar is None:
            rep.note("not assignable: no equilibrium in the spec (nothing to confirm)")
            return "not assignable (no x*)"
        ctl = self.result.get("controller") or {}
        if cs.kind == "pch":
            text, what = ctl.get("H_d_general"), "controller.H_d_general"
        else:
            text, what = self.result.get("V_d"), "V_d"
        if not isinstance(text, str):
            rep.note(f"not assignable: the JSON has no {what}; claim not re-checked")
            return "not assignable (no data, skipped)"
        g = self.parse(text, what, {"Phi": self.phi})
        apps = self.phi_apps(g)
        if eqj.get("Phi_source") == "spec":
            return self.user_phi_fails(g, apps, eqj)
        if len(apps) > 1:
            rep.note(f"{what}: several Phi applications; claim not re-checked")
            return "not assignable (skipped)"
        if apps:
            invs = list(apps[0].args)
        else:
            invs = []
            for s in self.result.get("solutions") or []:
                if s.get("status") == "solved" and s.get("invariants"):
                    rep.note(f"{what} has no Phi but the solution lists invariants")
        H0 = g.xreplace({a: 0 for a in apps})
        if H0.atoms(AppliedUndef):
            rep.note(f"{what} contains unknown functions; claim not re-checked")
            return "not assignable (skipped)"
        coords = cs.x if cs.kind == "pch" else cs.q
        try:
            pt = self.xstar_point()
        except Fail as exc:
            rep.note(f"not assignable claim not re-checked: {exc}")
            return "not assignable (skipped)"
        n, k = len(coords), len(invs)
        with mpmath.workdps(CDPS):
            gr = [sp.diff(H0, c) for c in coords]
            jac = [sp.diff(xi, c) for xi in invs for c in coords]
            syms = sorted(free_syms(gr + jac) | set(coords), key=str)
            vals = NumFn(gr + jac, syms)(pt)
            g0 = mpmath.matrix(vals[:n])
            Jx = mpmat(vals[n:], k, n) if k else None
            full_rank = True
            if k:
                # least squares Jx' a = -g0 (SVD pseudo-inverse; Jx may be rank-deficient)
                a, full_rank = lstsq(Jx.T, -g0)
                r = g0 + Jx.T * a
            else:
                a = []
                r = g0
            gscale = max([abs(v) for v in g0] + [mpmath.mpf(1)])
            rn = max([abs(v) for v in r] + [mpmath.mpf(0)])
            if rn > mpmath.mpf(10) ** -9 * gscale:
                rep.note(f"not assignable CONFIRMED: grad H_d(x*) = grad H_d0 + Jxi' grad Phi "
                         f"cannot vanish (least-squares residual {mpmath.nstr(rn, 4)})")
                return "not assignable: confirmed (gradient)"
            # compare a with the JSON's a
            aj = eqj.get("a")
            if isinstance(aj, list) and len(aj) == k and full_rank:
                try:
                    ae = [self.parse(t, f"equilibrium.a[{i}]") for i, t in enumerate(aj)]
                    av = NumFn(ae, sorted(free_syms(ae) | set(coords), key=str))(pt)
                    if not all(rel_close(x_, y_, mpmath.mpf(10) ** -9)
                               or abs(x_ - y_) < mpmath.mpf(10) ** -12 for x_, y_ in zip(av, a)):
                        rep.fail(f"equilibrium.a = {aj} but grad Phi(xi*) must be "
                                 f"{[mpmath.nstr(v, 8) for v in a]}")
                except (Fail, ValueError, ZeroDivisionError) as exc:
                    rep.note(f"equilibrium.a not compared: {exc}")
            E = H0 + sum(a[i] * invs[i] for i in range(k))
            Hm = self.hessian_num(E, coords, pt)
            Hm = (Hm + Hm.T) / 2
            Z = right_null(Jx) if k else mpmath.eye(n)
            if Z is None:
                rep.note("not assignable claimed, but the invariants' Jacobian has full rank "
                         "at x*: every direction can be shaped")
                restricted = []
            else:
                Hr = Z.T * Hm * Z
                Hr = (Hr + Hr.T) / 2
                restricted = sorted(mpmath.eigsy(Hr, eigvals_only=True))
            md_pd = True
            if cs.kind == "mechanical":
                try:
                    Md, _ = self.md_matrix()
                    syms_m = sorted(free_syms(list(Md)) | set(coords), key=str)
                    Mv = mpmat(NumFn(list(Md), syms_m)(pt), n, n)
                    md_ev = mpmath.eigsy((Mv + Mv.T) / 2, eigvals_only=True)
                    md_pd = min(md_ev) > 0
                except (Fail, ValueError, ZeroDivisionError) as exc:
                    rep.note(f"M_d(q*) not evaluated: {exc}")
            mine = [mpmath.nstr(v, 8) for v in restricted]
            if restricted and restricted[0] <= mpmath.mpf(10) ** -9:
                rep.note(f"not assignable CONFIRMED: restricted Hessian eigenvalues {mine} "
                         f"(smallest <= 1e-9)")
                self.compare_restricted(eqj, restricted)
                return "not assignable: confirmed (restricted Hessian)"
            if not md_pd:
                rep.note("not assignable CONFIRMED: M_d(q*) is not positive definite")
                return "not assignable: confirmed (M_d)"
            # a counterexample: Phi = a.(xi - xi*) + kappa |xi - xi*|^2 / 2
            xis = [sp.Float(mpmath.nstr(v, CDPS), CDPS) for v in
                   NumFn(invs, sorted(free_syms(invs) | set(coords), key=str))(pt)] if k else []
            for kappa in [1, 10, 100, 10 ** 3, 10 ** 4, 10 ** 6, 10 ** 8]:
                Hk = E + sum(sp.Rational(kappa, 2) * (invs[i] - xis[i]) ** 2 for i in range(k))
                Hh = self.hessian_num(Hk, coords, pt)
                if min(mpmath.eigsy((Hh + Hh.T) / 2, eigvals_only=True)) > 0:
                    rep.fail(f"equilibrium.assignable is false, but Phi = a.(xi - xi*) + "
                             f"{kappa}/2 |xi - xi*|^2 with a = {[mpmath.nstr(v, 8) for v in a]}"
                             f" makes x* a strict minimum (restricted Hessian eigenvalues "
                             f"{mine} > 0)", claim=True)
                    return "not assignable: REFUTED"
            rep.fail(f"equilibrium.assignable is false but the restricted Hessian eigenvalues "
                     f"{mine} are positive (no counterexample Phi found up to kappa 1e8)",
                     claim=True)
            return "not assignable: REFUTED (restricted Hessian positive)"

    def compare_restricted(self, eqj, restricted):
        theirs = eqj.get("restricted_eigenvalues")
        if not isinstance(theirs, list):
            return
        try:
            th = sorted(mpmath.mpf(float(t)) for t in theirs)
        except (TypeError, ValueError):
            self.rep.fail(f"restricted_eigenvalues {theirs!r} are not numbers")
            return
        if len(th) != len(restricted):
            self.rep.fail(f"restricted_eigenvalues has {len(th)} values, the kernel of the "
                          f"invariants' Jacobian at x* has dimension {len(restricted)}")
            return
        # the restricted Hessian depends on the kernel basis; its inertia does not
        tiny = mpmath.mpf(10) ** -9

        def sign(v):
            return 0 if abs(v) <= tiny else (1 if v > 0 else -1)
        if [sign(v) for v in th] != [sign(v) for v in restricted]:
            self.rep.fail(f"restricted_eigenvalues {theirs} have a different inertia from "
                          f"the independent {[mpmath.nstr(v, 8) for v in restricted]}",
                          claim=True)
        elif not all(rel_close(a, b, mpmath.mpf(10) ** -6) or (sign(a) == 0 == sign(b))
                     for a, b in zip(th, restricted)):
            self.rep.note(f"restricted_eigenvalues {theirs} vs independent (orthonormal "
                          f"kernel basis) {[mpmath.nstr(v, 8) for v in restricted]}: same "
                          f"inertia, different basis")


def np_cut(sizes):
    out, start = [], 0
    for s in sizes:
        out.append(slice(start, start + s))
        start += s
    return out


def check_controller(rep, spec, result, seed):
    rng = random.Random(seed + 7)
    try:
        return ControllerCheck(rep, spec, result, rng).run()
    except Fail as exc:
        claim = (result.get("equilibrium") or {}).get("assignable") is True
        rep.fail(f"controller: {exc}", claim=claim)
    except (KeyError, TypeError) as exc:
        rep.fail(f"controller check: malformed spec/result ({type(exc).__name__}: {exc})")
    return "controller check failed"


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
        # 0 only when solved and, where the spec gives an equilibrium, assigned (SPEC.md).
        want = {"solved": 0, "partial": 1, "incompatible": 1, "unsolved": 1}.get(status)
        eqj = result.get("equilibrium")
        if want == 0 and isinstance(eqj, dict) and "x" in eqj and eqj.get("assignable") is not True:
            want = 1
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
    if result.get("kind") in ("pch", "mechanical") or "equilibrium" in result:
        summary["controller"] = check_controller(rep, spec, result, seed)
    return rep, summary


def run_tool(binary, path, timeout):
    import time
    for attempt in range(20):
        try:
            proc = subprocess.run([binary, "solve", path, "--format", "json"],
                                  capture_output=True, text=True, timeout=timeout)
            break
        except subprocess.TimeoutExpired:
            return None, None, f"timed out after {timeout}s"
        except OSError as exc:      # the binary is being rebuilt: wait a moment
            if attempt == 19:
                return None, None, f"cannot run {binary}: {exc}"
            time.sleep(3)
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
    if s.get("controller"):
        print(f"    controller: {s.get('controller')}")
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


SELF_PCH_SPEC = """name: selftest_pch
parameters: {r: 0.5, c: 1.0}
states: [x1, x2]
H: "x1^2/2 + x2^2/2"
J: [[0, 1], [-1, 0]]
R: [[0, 0], [0, r]]
g: [[0], [1]]
design:
  J_d: [[0, 1], [-1, 0]]
  R_d: [[0, 0], [0, r]]
  equilibrium: {x1: c, x2: 0}
"""

# H_d = H + Phi(x1) with Phi(xi) = -c xi + (xi - c)^2/2: minimum at (c, 0), Hessian diag(2, 1);
# (J - R) grad H + g u = (J_d - R_d) grad H_d gives u = 2 c - x1.
SELF_PCH_GOOD = {
    "kind": "pch", "name": "selftest_pch", "status": "solved", "timing_ms": 1.0,
    "pdes": [{"unknown": "H_a", "variables": ["x1", "x2"], "coefficients": ["0", "1"],
              "rhs": "0"}],
    "pfaffian": [],
    "solutions": [{"unknown": "H_a", "status": "solved", "variables": ["x1", "x2"],
                   "implicit": False, "closure_rank": 1, "expected_invariants": 1,
                   "invariants": ["x1"], "particular": "0", "general": "Phi(x1)",
                   "verified": True, "verified_by": "symbolic"}],
    "H_d": "x1^2/2 + x2^2/2 - c*x1 + (x1 - c)^2/2",
    "controller": {"u": ["2*c - x1"], "closed_loop_verified": True,
                   "Phi": "-c*xi1 + (xi1 - c)^2/2",
                   "H_d_general": "x1^2/2 + x2^2/2 + Phi(x1)"},
    "equilibrium": {"assignable": True, "x": {"x1": "c", "x2": "0"},
                    "Phi": "-c*xi1 + (xi1 - c)^2/2", "a": ["-c"], "grad_zero": True,
                    "hessian_positive": True, "hessian_eigenvalues": [1.0, 2.0],
                    # H_d - H_d(x*) = (x1 - 1)^2 + x2^2/2 at c = 1: the level 4 at x1 = 3
                    "region": {"estimated": True, "level": 4.0, "limit_level": 4.5,
                               "limited_by": "sampling box",
                               "box": {"x1": [-1.0, 3.0], "x2": [-2.9, 2.9]},
                               "boundary_point": {"x1": 3.0, "x2": 0.0}, "rays": 256,
                               "samples": 1000, "radius": 10.0, "method": "rays"}}}

# The same model with H = x1^2/2 - x2^2/2: Phi(x1) cannot shape x2, restricted Hessian -1.
SELF_PCH_SADDLE_SPEC = SELF_PCH_SPEC.replace("selftest_pch", "selftest_pch_saddle") \
    .replace('H: "x1^2/2 + x2^2/2"', 'H: "x1^2/2 - x2^2/2"')
SELF_PCH_SADDLE = {
    **{k: v for k, v in SELF_PCH_GOOD.items() if k not in ("H_d", "controller",
                                                           "equilibrium")},
    "name": "selftest_pch_saddle",
    "controller": {"closed_loop_verified": True, "Phi": "free: any smooth function",
                   "H_d_general": "x1^2/2 - x2^2/2 + Phi(x1)"},
    "equilibrium": {"assignable": False, "x": {"x1": "c", "x2": "0"}, "a": ["-c"],
                    "reason": "restricted Hessian has the negative eigenvalue -1",
                    "restricted_eigenvalues": [-1.0], "restricted_hessian": [[-1.0]]}}

SELF_MECH_SPEC = """name: selftest_mech
parameters: {c: 0.5}
mechanical:
  q: [q1, q2]
  M: [[2, 0], [0, 1]]
  V: "q1^2/2"
  G: [[0], [1]]
design:
  Kv: 2
  equilibrium: {q1: 0, q2: c}
"""

# M_d = M, V_d = q1^2/2 + Phi(q2), Phi(xi) = (xi - c)^2/2; with K_v = 2, J_2 = 0:
# p' = -grad_q H + G u = -grad_q H_d - G K_v G' M^-1 p gives u = c - q2 - 2 p2.
SELF_MECH_GOOD = {
    "kind": "mechanical", "name": "selftest_mech", "status": "solved", "timing_ms": 1.0,
    "pdes": [{"unknown": "V_d", "variables": ["q1", "q2"], "coefficients": ["1", "0"],
              "rhs": "q1"}],
    "pfaffian": [],
    "solutions": [{"unknown": "V_d", "status": "solved", "variables": ["q1", "q2"],
                   "implicit": False, "closure_rank": 1, "expected_invariants": 1,
                   "invariants": ["q2"], "particular": "q1^2/2",
                   "general": "Phi(q2) + q1^2/2", "verified": True,
                   "verified_by": "symbolic"}],
    "M_d": [["2", "0"], ["0", "1"]], "J_2": [["0", "0"], ["0", "0"]],
    "V_d": "Phi(q2) + q1^2/2",
    "H_d": "p1^2/4 + p2^2/2 + q1^2/2 + (q2 - c)^2/2",
    "controller": {"u": ["c - q2 - 2*p2"], "closed_loop_verified": True,
                   "Phi": "(xi1 - c)^2/2",
                   "H_d_general": "p1^2/4 + p2^2/2 + q1^2/2 + Phi(q2)"},
    "equilibrium": {"assignable": True,
                    "x": {"q1": "0", "q2": "c", "p1": "0", "p2": "0"},
                    "Phi": "(xi1 - c)^2/2", "a": ["0"], "grad_zero": True,
                    "hessian_positive": True, "hessian_eigenvalues": [0.5, 1.0, 1.0, 1.0]}}


# Every case: (label, spec text, doctored or correct result, None if it must be accepted,
# else a text of the failure that must reject it: the check the mutant was planted for).
# One mutant per check of the checker; a blunter mutant caught by the same check as a sharper
# one is not repeated (a wrong particular x^2 is the 1e-20 one's check, the PCH Hessian
# eigenvalues the mechanical one's, a mechanical u with its sign flipped the K_v one's).

def controller_cases():
    import copy
    cases = [("controller: correct PCH controller", SELF_PCH_SPEC,
              copy.deepcopy(SELF_PCH_GOOD), None)]

    def doctored(base, spec_text, label, expect, edit):
        """A copy of base with edit {"a__b": value} applied (d["a"]["b"] = value): rejected."""
        d = copy.deepcopy(base)
        for path, val in edit.items():
            obj = d
            keys = path.split("__")
            for k in keys[:-1]:
                obj = obj[k]
            obj[keys[-1]] = val
        cases.append((f"controller: {label}", spec_text, d, expect))

    def pch(label, expect, **edit):
        doctored(SELF_PCH_GOOD, SELF_PCH_SPEC, label, expect, edit)
    pch("PCH u with its sign flipped", "closed loop (J - R) grad H + g u != (J_d - R_d)",
        controller__u=["x1 - 2*c"])
    pch("PCH H_d scaled by 2", "H_d - H does not solve the matching PDEs",
        H_d="2*(x1^2/2 + x2^2/2 - c*x1 + (x1 - c)^2/2)")
    # consistent closed loop and H_d_general, but x* is not a critical point of H_d
    pch("PCH Phi without the linear term (grad H_d(x*) != 0)", "grad H_d(x*) != 0",
        H_d="x1^2/2 + x2^2/2 + (x1 - c)^2/2", controller__u=["c - x1"],
        controller__Phi="(xi1 - c)^2/2", equilibrium__Phi="(xi1 - c)^2/2")
    pch("PCH H_d_general inconsistent with H_d", "controller.H_d_general with Phi",
        controller__H_d_general="x1^2/2 + x2^2/2 + Phi(x1) + x2^2")
    d = copy.deepcopy(SELF_PCH_GOOD)
    d["equilibrium"] = {"assignable": False, "x": {"x1": "c", "x2": "0"}, "a": ["-c"],
                        "reason": "restricted Hessian negative",
                        "restricted_eigenvalues": [-1.0]}
    cases.append(("controller: 'not assignable' claimed where Phi can assign x*",
                  SELF_PCH_SPEC, d, "equilibrium.assignable is false, but Phi"))
    cases.append(("controller: correct 'not assignable' (saddle in x2)", SELF_PCH_SADDLE_SPEC,
                  copy.deepcopy(SELF_PCH_SADDLE), None))
    d = copy.deepcopy(SELF_PCH_SADDLE)
    d["equilibrium"]["reason"] = ""
    cases.append(("controller: 'not assignable' without a reason", SELF_PCH_SADDLE_SPEC, d,
                  "without a `reason`"))
    d = copy.deepcopy(SELF_PCH_SADDLE)
    d["equilibrium"]["restricted_eigenvalues"] = [1.0]
    cases.append(("controller: restricted_eigenvalues of the wrong sign", SELF_PCH_SADDLE_SPEC,
                  d, "restricted_eigenvalues [1.0] have a different inertia"))

    # The spec's own Phi: a saddle-making one is rightly refused; refusing a good one is not.
    def user_phi(phi):
        spec = SELF_PCH_SPEC.replace("  equilibrium: {x1: c, x2: 0}\n",
                                     f"  equilibrium: {{x1: c, x2: 0}}\n  Phi: \"{phi}\"\n")
        d = copy.deepcopy(SELF_PCH_GOOD)
        del d["H_d"]
        d["controller"] = {"closed_loop_verified": True, "Phi": "free: any smooth function",
                           "H_d_general": "x1^2/2 + x2^2/2 + Phi(x1)"}
        d["equilibrium"] = {"assignable": False, "x": {"x1": "c", "x2": "0"}, "Phi": phi,
                            "Phi_source": "spec",
                            "invariants_at_x": [{"name": "xi1", "value": "c"}],
                            "reason": "the Hessian of H_d at x* is not positive definite"}
        return spec, d
    spec, d = user_phi("-c*xi1 - (xi1 - c)^2")
    cases.append(("controller: correct 'not assignable' (the spec's Phi makes a saddle)", spec,
                  d, None))
    spec, d = user_phi("-c*xi1 + (xi1 - c)^2/2")
    cases.append(("controller: 'not assignable' claimed for a spec's Phi that assigns x*", spec,
                  d, "the spec's Phi gives a positive definite Hessian"))

    cases.append(("controller: correct mechanical controller (K_v = 2)", SELF_MECH_SPEC,
                  copy.deepcopy(SELF_MECH_GOOD), None))

    def mech(label, expect, **edit):
        doctored(SELF_MECH_GOOD, SELF_MECH_SPEC, label, expect, edit)
    closed_p = "closed loop p' = -grad_q H + G u differs"
    mech("mechanical u built with K_v = 1 instead of the spec's 2", closed_p,
         controller__u=["c - q2 - p2"])
    mech("mechanical J_2 not the one used by u", closed_p, J_2=[["0", "p1"], ["-p1", "0"]])
    mech("mechanical kinetic energy not p' M_d^-1 p / 2",
         "H_d != p' M_d^-1 p / 2 + V_d",
         H_d="p1^2/2 + p2^2/2 + q1^2/2 + (q2 - c)^2/2",
         controller__H_d_general="p1^2/2 + p2^2/2 + q1^2/2 + Phi(q2)")
    mech("mechanical M_d different from the design (M_d = M)",
         "JSON M_d does not match the spec's design", M_d=[["3", "0"], ["0", "1"]])
    pch("PCH region boundary point not on the level", "H_d(boundary_point) - H_d(x*) = 1",
        equilibrium__region__boundary_point={"x1": 2.0, "x2": 0.0})
    pch("PCH region boundary point outside its box", "outside the box in x2",
        equilibrium__region__boundary_point={"x1": 1.0, "x2": 2.8284271247461903},
        equilibrium__region__box={"x1": [-1.0, 3.0], "x2": [-2.0, 2.0]})
    pch("PCH region not monotone on the way", "H_d does not increase from x*",
        H_d="x1^2/2 + x2^2/2 - c*x1 + (x1 - c)^2/2 - (x1 - c)^4/4",
        controller__u=["2*c - x1 + (x1 - c)^3"],
        controller__Phi="-c*xi1 + (xi1 - c)^2/2 - (xi1 - c)^4/4",
        equilibrium__Phi="-c*xi1 + (xi1 - c)^2/2 - (xi1 - c)^4/4")
    mech("mechanical hessian_eigenvalues off", "hessian_eigenvalues [0.25, 1.0, 1.0, 1.0] differ",
         equilibrium__hessian_eigenvalues=[0.25, 1.0, 1.0, 1.0])
    return cases


def self_test_cases():
    import copy
    cases = []
    good = copy.deepcopy(SELF_GOOD)
    cases.append(("correct result", SELF_SPEC, good, None))
    d = copy.deepcopy(SELF_GOOD)
    d["solutions"][0]["invariants"] = ["y*x^a"]
    d["solutions"][0]["general"] = "Phi(y*x^a) + x^2/2"
    cases.append(("wrong invariant y*x^a", SELF_SPEC, d,
                  "invariant 'y*x^a' is not annihilated by X_0 (json pdes)"))
    d = copy.deepcopy(SELF_GOOD)
    d["solutions"][0]["particular"] = "x^2/2 + 1e-20*x*y"
    cases.append(("particular off by 1e-20*x*y", SELF_SPEC, d,
                  "particular 'x^2/2 + 1e-20*x*y' fails X_0 u_p = rhs_0 (json pdes)"))
    d = copy.deepcopy(SELF_GOOD)
    d["solutions"][0]["invariants"] = ["y*x^(-a)", "y^2*x^(-2*a) + 1"]
    d["solutions"][0]["general"] = "Phi(y*x^(-a), y^2*x^(-2*a) + 1) + x^2/2"
    cases.append(("dependent second invariant", SELF_SPEC, d,
                  "invariants are not functionally independent"))
    d = copy.deepcopy(SELF_GOOD)
    d["pdes"][0]["rhs"] = "x^3"
    d["solutions"][0]["particular"] = "x^3/3"
    d["solutions"][0]["general"] = "Phi(y*x^(-a)) + x^3/3"
    cases.append(("consistent with a WRONG pde (rhs x^3)", SELF_SPEC, d,
                  "JSON pdes differ from the independent derivation"))
    d = copy.deepcopy(SELF_GOOD)
    d["solutions"][0]["general"] = "Phi(y*x^(-a)) + x^2"
    cases.append(("wrong general solution", SELF_SPEC, d,
                  "general solution 'Phi(y*x^(-a)) + x^2' (Phi := concrete) fails pde 0"))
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
                  copy.deepcopy(inc), None))
    d = copy.deepcopy(inc)
    d["obstruction"] = "x - x"
    cases.append(("obstruction identically zero", SELF_INCOMPAT_SPEC, d,
                  "obstruction 'x - x' vanishes at all"))
    d = copy.deepcopy(inc)
    d["pdes"][0]["rhs"] = "x"
    d["obstruction"] = "1"
    cases.append(("claimed incompatible but compatible", SELF_INCOMPAT_SPEC, d,
                  "claimed incompatible, but the independent closure test finds the system "
                  "compatible"))
    d = copy.deepcopy(inc)
    d["status"] = "solved"
    d["solutions"][0].update({"status": "solved", "invariants": [], "particular": "x*y",
                              "general": "x*y + C", "verified": True})
    cases.append(("'solved' an incompatible system", SELF_INCOMPAT_SPEC, d,
                  "status solved but the system is INCOMPATIBLE"))
    return cases + controller_cases()


def self_test(binary):
    """Each case checked in this process (one SymPy import, not one per case; the same
    check_result as `--json`); the command line itself is run once accepting and once
    rejecting, and with the tool on the self-test spec, in parallel with the cases."""
    import time
    t0 = time.monotonic()
    cases = self_test_cases()
    allok = True
    with tempfile.TemporaryDirectory() as tmp:
        def write(name, text):
            path = os.path.join(tmp, name)
            with open(path, "w") as fh:
                fh.write(text)
            return path
        me = [sys.executable, os.path.abspath(__file__)]
        # the command line: exit 0 for the correct result, 1 for a doctored one
        cli = []
        for k, (label, spec_text, result, expect) in enumerate([cases[0], cases[1]]):
            sp_path = write(f"cli{k}.yaml", spec_text)
            js_path = write(f"cli{k}.json", json.dumps(result))
            cli.append((label, expect, subprocess.Popen(
                me + ["--json", js_path, sp_path], stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT, text=True)))
        tool = None
        if binary:
            tool = subprocess.Popen(me + ["--idapbc", binary, write("tool.yaml", SELF_SPEC)],
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for label, spec_text, result, expect in cases:
            sp_path = write("spec.yaml", spec_text)
            rep, _ = check_result(sp_path, result, None, POINTS_DEFAULT, SEED_DEFAULT, False)
            passed = not rep.fails
            should_pass = expect is None
            why = expect is None or any(expect in f for f in rep.fails)
            good_ = passed == should_pass and why
            allok &= good_
            print(f"[{'ok' if good_ else 'BAD'}] {label}: checker "
                  f"{'accepted' if passed else 'rejected'} "
                  f"(expected {'accept' if should_pass else 'reject'})"
                  + ("" if why else f" but not by the check {expect!r}"))
            for line in rep.fails[:2] if (not good_ or not passed) else []:
                print(f"        {line[:200]}")
        for label, expect, proc in cli:
            out, _ = proc.communicate()
            want = 0 if expect is None else 1
            good_ = proc.returncode == want
            allok &= good_
            print(f"[{'ok' if good_ else 'BAD'}] command line on '{label}': exit "
                  f"{proc.returncode} (expected {want})")
            if not good_:
                print(out[-2000:])
        if tool:
            out, err = tool.communicate()
            print(f"[info] the tool itself on the self-test spec: "
                  f"{out.strip().splitlines()[0] if out.strip() else err}")
    print(f"self-test {'PASSED' if allok else 'FAILED'} ({len(cases)} cases, "
          f"{time.monotonic() - t0:.1f} s)")
    return 0 if allok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--idapbc")
    ap.add_argument("--json")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--points", type=int, default=POINTS_DEFAULT)
    ap.add_argument("--seed", type=int, default=SEED_DEFAULT)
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
