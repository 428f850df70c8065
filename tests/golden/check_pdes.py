#!/usr/bin/env python3
"""Independent SymPy cross-check of the matching PDEs derived by `idapbc pdes`.

Usage:
    check_pdes.py --idapbc PATH_TO_BINARY SPEC.yaml [SPEC.yaml ...]
    check_pdes.py --json RESULT.json SPEC.yaml        (check a saved result instead)
    check_pdes.py --print SPEC.yaml                   (only print our own derivation)
    check_pdes.py --emit-json SPEC.yaml               (our derivation in the binary's format)

Options:
    --subst NAME=EXPR   replace the unknown function NAME (e.g. Md23) by EXPR in our
                        derivation and in the binary's output (repeatable)
    --points N          number of random evaluation points (default 5)
    --seed S            random seed (default 12345)

The matching PDEs are derived here from the spec alone (it does not share code with the C++
tool):
  pch:        g_perp (J_d - R_d) grad H_a = g_perp ((J - R) - (J_d - R_d)) grad H
  mechanical: G_perp (M_d M^-1) grad V_d = G_perp grad V       (potential-energy PDE only)
  pde:        the equations as given
g_perp / G_perp is not unique and any PDE may be scaled by a nonzero function, so what is
compared is the ROW SPACE of the augmented rows [coefficients | rhs]: at several random
points (random parameter values; unknown functions replaced by random constants) the ranks
of ours, theirs and both stacked must agree.  The variables and the unknown of every PDE,
and the denominators of every Pfaffian system (dv_i/P_i, ..., du/R, up to a common factor),
are checked too.

Exit status: 0 match, 1 mismatch (or the binary failed / printed something unreadable),
2 usage error or a spec this checker cannot read.
"""

import argparse
import json
import random
import re
import subprocess
import sys

import mpmath
import sympy as sp
import yaml
from sympy.core.function import AppliedUndef
from sympy.parsing.sympy_parser import (convert_xor, parse_expr,
                                        standard_transformations)

DPS = 50
mpmath.mp.dps = DPS
TRANSFORMS = standard_transformations + (convert_xor,)
BUILTIN_FUNCS = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "exp": sp.exp,
                 "log": sp.log, "sqrt": sp.sqrt}
BUILTIN_CONSTS = {"Pi": sp.pi}
# the only names the code produced by parse_expr's transformations needs
PARSER_GLOBALS = {"Integer": sp.Integer, "Float": sp.Float, "Rational": sp.Rational,
                  "Symbol": sp.Symbol, "Function": sp.Function}
IDENT = re.compile(r"(?<![0-9.A-Za-z_])[A-Za-z_][A-Za-z_0-9]*")
PCH_UNKNOWN = "H_a"
MECH_UNKNOWN = "V_d"


class SpecError(Exception):
    """The spec cannot be read (exit 2)."""


class Mismatch(Exception):
    """The binary's output disagrees with our derivation (exit 1)."""


# --------------------------------------------------------------------------- parsing

class Names:
    """Every declared name of a spec, mapped to its SymPy object."""

    def __init__(self):
        self.table = {}

    def declare(self, name, obj, where):
        if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z_][A-Za-z_0-9]*", name):
            raise SpecError(f"{where}: bad name {name!r}")
        if name in self.table or name in BUILTIN_FUNCS or name in BUILTIN_CONSTS:
            raise SpecError(f"{where}: name {name!r} declared twice or reserved")
        self.table[name] = obj

    def parse(self, value, where, extra=None, err=SpecError):
        """Parse a number or a GiNaC-syntax string.  Every identifier must be declared."""
        if isinstance(value, bool) or value is None:
            raise err(f"{where}: expected an expression, got {value!r}")
        if isinstance(value, (int, float)):
            return sp.nsimplify(value, rational=True) if isinstance(value, float) \
                else sp.Integer(value)
        if not isinstance(value, str):
            raise err(f"{where}: expected an expression, got {value!r}")
        local = dict(BUILTIN_FUNCS)
        local.update(BUILTIN_CONSTS)
        local.update(self.table)
        if extra:
            local.update(extra)
        for ident in IDENT.findall(value):
            if ident not in local:
                raise err(f"{where}: undeclared identifier {ident!r} in {value!r}")
        try:
            expr = parse_expr(value, local_dict=local, global_dict=dict(PARSER_GLOBALS),
                              transformations=TRANSFORMS, evaluate=True)
        except Exception as exc:  # noqa: BLE001 - report any parse failure
            raise err(f"{where}: cannot parse {value!r}: {exc}") from None
        if not isinstance(expr, sp.Expr):
            raise err(f"{where}: {value!r} is not an expression (a bare function name?)")
        return expr


def _matrix(names, rows, where, shape=None):
    if not isinstance(rows, list) or not rows or not all(isinstance(r, list) for r in rows):
        raise SpecError(f"{where}: expected a matrix (list of rows)")
    width = len(rows[0])
    if any(len(r) != width for r in rows):
        raise SpecError(f"{where}: rows of different lengths")
    m = sp.Matrix([[names.parse(v, f"{where}[{i}][{j}]") for j, v in enumerate(r)]
                   for i, r in enumerate(rows)])
    if shape is not None and m.shape != shape:
        raise SpecError(f"{where}: expected shape {shape}, got {m.shape}")
    return m


class Spec:
    """A spec read independently of the C++ reader, and its matching PDEs."""

    def __init__(self, path, subst=None):
        with open(path) as fh:
            self.raw = yaml.safe_load(fh)
        if not isinstance(self.raw, dict):
            raise SpecError(f"{path}: not a mapping")
        raw = self.raw
        self.path = path
        self.name = raw.get("name")
        self.names = Names()
        kinds = [k for k in ("states", "mechanical", "pde") if k in raw]
        if len(kinds) != 1:
            raise SpecError(f"{path}: need exactly one of states/mechanical/pde, got {kinds}")
        self.kind = {"states": "pch", "mechanical": "mechanical", "pde": "pde"}[kinds[0]]

        if self.kind == "pch":
            self.variables = list(raw["states"])
        elif self.kind == "mechanical":
            self.variables = list(raw["mechanical"]["q"])
        else:
            self.variables = list(raw["pde"]["variables"])
        self.var_syms = [sp.Symbol(v) for v in self.variables]
        for v, s in zip(self.variables, self.var_syms):
            self.names.declare(v, s, "variables")

        self.params = []
        for p in (raw.get("parameters") or {}):
            self.params.append(sp.Symbol(p))
            self.names.declare(p, self.params[-1], "parameters")

        self.unknown_funcs = {}
        for u, args in (raw.get("unknowns") or {}).items():
            f = sp.Function(u)
            self.unknown_funcs[u] = (f, [sp.Symbol(a) for a in args])
            self.names.declare(u, f, "unknowns")
            for a in args:
                if a not in self.variables:
                    raise SpecError(f"unknowns.{u}: argument {a!r} is not a variable")

        if self.kind == "pde":
            self.unknown = raw["pde"].get("unknown", "u")
            self.names.declare(self.unknown, sp.Symbol(self.unknown), "pde.unknown")
        else:
            self.unknown = PCH_UNKNOWN if self.kind == "pch" else MECH_UNKNOWN

        # --subst NAME=EXPR: replace an unknown function by an expression
        self.subst = {}
        for name, text in (subst or {}).items():
            if name not in self.unknown_funcs:
                raise SpecError(f"--subst: {name!r} is not an unknown function of the spec")
            f, args = self.unknown_funcs[name]
            self.subst[f(*args)] = self.names.parse(text, f"--subst {name}")

        self.lets = {}
        for name, text in (raw.get("let") or {}).items():
            expr = self.apply_subst(self.names.parse(text, f"let.{name}"))
            self.lets[name] = expr
            self.names.declare(name, expr, "let")

        self.check_unknown_calls()
        self.rows = self.derive()

    # -- helpers
    def apply_subst(self, expr):
        if not self.subst:
            return expr
        return expr.xreplace(self.subst)

    def p(self, value, where):
        return self.apply_subst(self.names.parse(value, where))

    def m(self, rows, where, shape=None):
        return _matrix(self.names, rows, where, shape).applyfunc(self.apply_subst)

    def check_unknown_calls(self):
        """Unknown functions must be called with exactly their declared arguments."""
        for name, expr in self.lets.items():
            for app in expr.atoms(AppliedUndef):
                f, args = self.unknown_funcs.get(app.func.__name__, (None, None))
                if f is None or list(app.args) != args:
                    raise SpecError(f"let.{name}: {app} does not match the declared "
                                    f"unknown {app.func.__name__}{tuple(args or [])}")

    # -- derivation
    def derive(self):
        """Return the list of augmented rows (coefficients..., rhs) as SymPy expressions."""
        raw = self.raw
        n = len(self.variables)
        design = raw.get("design") or {}
        if self.kind == "pch":
            x = sp.Matrix(self.var_syms)
            H = self.p(raw["H"], "H")
            J = self.m(raw["J"], "J", (n, n))
            R = self.m(raw["R"], "R", (n, n))
            g = self.m(raw["g"], "g")
            if g.shape[0] != n:
                raise SpecError("g: wrong number of rows")
            Jd = self.m(design["J_d"], "design.J_d", (n, n))
            Rd = self.m(design["R_d"], "design.R_d", (n, n)) if "R_d" in design else R
            gradH = sp.Matrix([sp.diff(H, xi) for xi in x])
            gp = left_annihilator(g)
            lhs = gp * (Jd - Rd)
            rhs = gp * ((J - R) - (Jd - Rd)) * gradH
        elif self.kind == "mechanical":
            mech = raw["mechanical"]
            q = sp.Matrix(self.var_syms)
            M = self.m(mech["M"], "mechanical.M", (n, n))
            V = self.p(mech["V"], "mechanical.V")
            G = self.m(mech["G"], "mechanical.G")
            if G.shape[0] != n:
                raise SpecError("mechanical.G: wrong number of rows")
            if "Md_Minv" in design and "M_d" in design:
                raise SpecError("design: give M_d or Md_Minv, not both")
            if "Md_Minv" in design:
                A = self.m(design["Md_Minv"], "design.Md_Minv", (n, n))
                Md = A * M
                asym = (Md - Md.T).applyfunc(lambda e: sp.simplify(sp.expand_trig(e)))
                if asym != sp.zeros(n, n):
                    raise SpecError(f"design.Md_Minv: M_d = Md_Minv*M is not symmetric: "
                                    f"M_d - M_d^T = {asym.tolist()}")
            elif "M_d" in design:
                Md = self.m(design["M_d"], "design.M_d", (n, n))
                A = Md * M.inv()
            else:
                A = sp.eye(n)
            gradV = sp.Matrix([sp.diff(V, qi) for qi in q])
            Gp = left_annihilator(G)
            lhs = Gp * A
            rhs = Gp * gradV
        else:
            rows = []
            for k, eq in enumerate(raw["pde"]["equations"]):
                co = [self.p(c, f"pde.equations[{k}].coefficients[{i}]")
                      for i, c in enumerate(eq["coefficients"])]
                if len(co) != n:
                    raise SpecError(f"pde.equations[{k}]: {len(co)} coefficients for "
                                    f"{n} variables")
                rows.append(co + [self.p(eq["rhs"], f"pde.equations[{k}].rhs")])
            return rows
        rows = []
        for i in range(lhs.shape[0]):
            row = [sp.simplify(e) for e in list(lhs.row(i)) + [rhs[i]]]
            rows.append(clear_denominators(row))
        return rows

    # -- output in the binary's format
    def as_json(self):
        return {"name": self.name, "kind": self.kind, "status": "derived",
                "pdes": [{"unknown": self.unknown, "variables": self.variables,
                          "coefficients": [ginac(e) for e in r[:-1]], "rhs": ginac(r[-1])}
                         for r in self.rows],
                "pfaffian": [{"ratios": [f"d{v}/({ginac(e)})"
                                         for v, e in zip(self.variables + [self.unknown], r)]}
                             for r in self.rows]}


def left_annihilator(g):
    """Rows spanning the left null space of g (full rank), denominators cleared."""
    ns = g.T.nullspace(simplify=True)
    if not ns:
        raise SpecError("g has no left annihilator (fully actuated?)")
    return sp.Matrix([clear_denominators([sp.simplify(e) for e in v]) for v in ns])


def clear_denominators(row):
    dens = [sp.fraction(sp.together(e))[1] for e in row]
    common = sp.lcm_list(dens) if dens else 1
    if common != 1:
        row = [sp.simplify(sp.cancel(e * common)) for e in row]
    return row


def ginac(expr):
    """SymPy expression -> GiNaC-syntax string."""
    s = sp.sstr(expr, order="lex")
    s = s.replace("**", "^")
    s = re.sub(r"\bpi\b", "Pi", s)
    return s


def readable(spec, row):
    u = spec.unknown
    terms = []
    for v, c in zip(spec.variables, row[:-1]):
        c = sp.factor(c)
        if c != 0:
            terms.append(f"({c})*d{u}/d{v}")
    return (" + ".join(terms) or "0") + f"  =  {sp.factor(row[-1])}"


# --------------------------------------------------------------------------- numerics

class Evaluator:
    """Random points at which all expressions are evaluated with mpmath at 50 digits."""

    def __init__(self, spec, rng):
        self.spec = spec
        self.rng = rng

    def draw(self):
        vals = {}
        for s in self.spec.var_syms:
            vals[s] = self.rng.uniform(0.25, 1.75)
        for s in self.spec.params:
            vals[s] = self.rng.uniform(0.5, 2.0)
        if self.spec.kind == "pde":
            vals[sp.Symbol(self.spec.unknown)] = self.rng.uniform(0.5, 2.0)
        self.subs = {k: sp.Float(repr(v), DPS + 10) for k, v in vals.items()}
        self.func_vals = {}
        return {str(k): v for k, v in vals.items()}

    def value(self, expr):
        """Evaluate; None if singular or complex."""
        expr = sp.sympify(expr)
        repl = {}
        for atom in expr.atoms(AppliedUndef, sp.Derivative):
            key = sp.srepr(atom)
            if key not in self.func_vals:
                self.func_vals[key] = sp.Float(repr(self.rng.uniform(0.5, 2.0)), DPS + 10)
            repl[atom] = self.func_vals[key]
        # Derivatives first (they contain the applied functions)
        e = expr.xreplace({a: v for a, v in repl.items() if isinstance(a, sp.Derivative)})
        e = e.xreplace({a: v for a, v in repl.items() if not isinstance(a, sp.Derivative)})
        e = e.xreplace(self.subs)
        try:
            val = sp.N(e, DPS)
        except (ZeroDivisionError, ValueError, TypeError):
            return None
        if val.has(sp.zoo, sp.oo, -sp.oo, sp.nan) or val.free_symbols:
            return None
        re_, im_ = val.as_real_imag()
        re_, im_ = mpmath.mpf(sp.Float(re_, DPS)), mpmath.mpf(sp.Float(im_, DPS))
        if abs(im_) > mpmath.mpf(10) ** (-DPS + 10) * max(1, abs(re_)):
            return None
        if abs(re_) > mpmath.mpf(10) ** 30:
            return None
        return re_

    def rows(self, rows):
        out = []
        for r in rows:
            vals = [self.value(e) for e in r]
            if any(v is None for v in vals):
                return None
            out.append(vals)
        return out


def rank(rows, tol=mpmath.mpf(10) ** -30):
    """Numerical rank (SVD) after normalising each row; zero rows count 0."""
    normed = []
    for r in rows:
        nr = mpmath.sqrt(sum(v * v for v in r))
        if nr > mpmath.mpf(10) ** -40:
            normed.append([v / nr for v in r])
    if not normed:
        return 0
    sv = mpmath.svd_r(mpmath.matrix(normed), compute_uv=False)
    return sum(1 for s in sv if s > tol)


# --------------------------------------------------------------------------- comparison

def parse_theirs(spec, text, where):
    # GiNaC may print abs() in its output; the unknown may appear in a quasi-linear PDE
    extra = {"abs": sp.Abs, spec.unknown: sp.Symbol(spec.unknown)}
    return spec.apply_subst(spec.names.parse(text, where, extra=extra, err=Mismatch))


def compare(spec, result, npoints=5, seed=12345):
    """Raise Mismatch on any disagreement; return a list of notes."""
    notes = []
    if not isinstance(result, dict):
        raise Mismatch("the output is not a JSON object")
    if result.get("status") == "error":
        raise Mismatch(f"the binary reported an error: {result.get('error')}")
    if result.get("name") != spec.name:
        raise Mismatch(f"name: expected {spec.name!r}, got {result.get('name')!r}")
    if result.get("kind") != spec.kind:
        raise Mismatch(f"kind: expected {spec.kind!r}, got {result.get('kind')!r}")
    pdes = result.get("pdes")
    if not isinstance(pdes, list) or not pdes:
        raise Mismatch("no 'pdes' list in the output")

    checked = []            # (index, augmented row of their expressions)
    for k, pde in enumerate(pdes):
        where = f"pdes[{k}]"
        unk = pde.get("unknown")
        if unk != spec.unknown:
            if spec.kind == "mechanical" and unk in spec.unknown_funcs:
                notes.append(f"{where}: kinetic-energy PDE for {unk} not checked")
                continue
            raise Mismatch(f"{where}.unknown: expected {spec.unknown!r}, got {unk!r}")
        var = pde.get("variables")
        if var != spec.variables:
            raise Mismatch(f"{where}.variables: expected {spec.variables}, got {var}")
        co = pde.get("coefficients")
        if not isinstance(co, list) or len(co) != len(spec.variables):
            raise Mismatch(f"{where}.coefficients: expected {len(spec.variables)} entries, "
                           f"got {co!r}")
        row = [parse_theirs(spec, c, f"{where}.coefficients[{i}]") for i, c in enumerate(co)]
        row.append(parse_theirs(spec, pde.get("rhs"), f"{where}.rhs"))
        checked.append((k, row))
    if not checked:
        raise Mismatch(f"no PDE for the unknown {spec.unknown!r} in the output")

    pf = result.get("pfaffian")
    pf_rows = {}
    if pf is None:
        notes.append("no 'pfaffian' in the output: Pfaffian systems not checked")
    else:
        if not isinstance(pf, list) or len(pf) != len(pdes):
            raise Mismatch(f"pfaffian: expected {len(pdes)} entries (one per PDE), got "
                           f"{len(pf) if isinstance(pf, list) else pf!r}")
        names = spec.variables + [spec.unknown]
        by_pde = {}
        for j, entry in enumerate(pf):
            idx = entry.get("pde", j) if isinstance(entry, dict) else j
            if idx in by_pde:
                raise Mismatch(f"pfaffian[{j}]: a second entry for pdes[{idx}]")
            by_pde[idx] = j
        for k, _ in checked:
            if k not in by_pde:
                raise Mismatch(f"pfaffian: no entry for pdes[{k}]")
            j = by_pde[k]
            where = f"pfaffian[{j}].ratios"
            ratios = pf[j].get("ratios") if isinstance(pf[j], dict) else None
            if not isinstance(ratios, list) or len(ratios) != len(names):
                raise Mismatch(f"{where}: expected {len(names)} ratios, got {ratios!r}")
            dens = []
            for i, (text, name) in enumerate(zip(ratios, names)):
                mt = re.fullmatch(r"\s*d([A-Za-z_][A-Za-z_0-9]*)\s*/\s*(.+?)\s*", str(text))
                if not mt or mt.group(1) != name:
                    raise Mismatch(f"{where}[{i}]: expected 'd{name}/(...)', got {text!r}")
                dens.append(parse_theirs(spec, mt.group(2), f"{where}[{i}]"))
            pf_rows[k] = dens

    ours = spec.rows
    theirs = [r for _, r in checked]
    rng = random.Random(seed)
    ev = Evaluator(spec, rng)
    good, tries = 0, 0
    while good < npoints:
        tries += 1
        if tries > 40 * npoints:
            raise Mismatch(f"could not find {npoints} regular evaluation points "
                           f"(found {good}); expressions singular or complex everywhere?")
        point = ev.draw()
        o = ev.rows(ours)
        t = ev.rows(theirs)
        pfn = {k: ev.rows([d]) for k, d in pf_rows.items()}
        if o is None or t is None or any(v is None for v in pfn.values()):
            continue
        ro, rt, rb = rank(o), rank(t), rank(o + t)
        if not (ro == rt == rb):
            detail = []
            for (k, _), tr in zip(checked, t):
                if rank(o + [tr]) > ro:
                    detail.append(f"  their pdes[{k}] is not a combination of the derived ones")
            for j, orow in enumerate(ours):
                if rank(t + [o[j]]) > rt:
                    detail.append(f"  derived PDE #{j} ({readable(spec, orow)}) is not implied "
                                  f"by theirs")
            raise Mismatch(
                f"row spaces of [coefficients | rhs] differ at the point "
                f"{ {k: round(v, 6) for k, v in point.items()} }: rank(derived)={ro}, "
                f"rank(theirs)={rt}, rank(both)={rb}\n" + "\n".join(detail))
        for (k, _), tr in zip(checked, t):
            if k in pfn:
                if rank([tr, pfn[k][0]]) != rank([tr]) or rank(pfn[k]) != rank([tr]):
                    raise Mismatch(f"pfaffian[{k}]: denominators are not proportional to "
                                   f"[coefficients | rhs] of pdes[{k}] at the point "
                                   f"{ {n: round(v, 6) for n, v in point.items()} }")
        good += 1
    if len(theirs) != len(ours):
        notes.append(f"{len(theirs)} PDEs in the output vs {len(ours)} derived "
                     f"(same row space)")
    notes.append(f"row spaces agree at {npoints} random points (rank {ro})")
    return notes


# --------------------------------------------------------------------------- main

def run_binary(binary, spec_path):
    try:
        proc = subprocess.run([binary, "pdes", spec_path, "--format", "json"],
                              capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise Mismatch(f"cannot run {binary}: {exc}") from None
    try:
        result = json.loads(proc.stdout)
    except json.JSONDecodeError as exc:
        raise Mismatch(f"{binary} exited {proc.returncode} without valid JSON ({exc}); "
                       f"stderr: {proc.stderr.strip()[:2000]}") from None
    if isinstance(result, list):          # one object per spec
        if len(result) != 1:
            raise Mismatch(f"expected one result object, got {len(result)}")
        result = result[0]
    if proc.returncode not in (0, 1):
        raise Mismatch(f"{binary} exited {proc.returncode}; stderr: "
                       f"{proc.stderr.strip()[:2000]}")
    return result


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("specs", nargs="+")
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--idapbc", help="path to the idapbc binary")
    src.add_argument("--json", help="a saved `idapbc pdes --format json` result")
    src.add_argument("--print", action="store_true", help="only print our derivation")
    src.add_argument("--emit-json", action="store_true",
                     help="print our derivation in the binary's JSON format")
    ap.add_argument("--subst", action="append", default=[], metavar="NAME=EXPR")
    ap.add_argument("--points", type=int, default=5)
    ap.add_argument("--seed", type=int, default=12345)
    args = ap.parse_args(argv)
    if args.json and len(args.specs) != 1:
        ap.error("--json takes exactly one spec")
    subst = {}
    for s in args.subst:
        if "=" not in s:
            ap.error(f"--subst {s!r}: expected NAME=EXPR")
        k, v = s.split("=", 1)
        subst[k.strip()] = v.strip()

    status = 0
    for path in args.specs:
        try:
            spec = Spec(path, subst)
        except (SpecError, KeyError, OSError, yaml.YAMLError) as exc:
            print(f"ERROR {path}: cannot read the spec: {exc!r}" if isinstance(exc, KeyError)
                  else f"ERROR {path}: {exc}", file=sys.stderr)
            return 2
        if args.print:
            print(f"{spec.name} ({spec.kind}):")
            for r in spec.rows:
                print("   ", readable(spec, r))
            continue
        if args.emit_json:
            print(json.dumps(spec.as_json(), indent=2))
            continue
        try:
            if args.json:
                with open(args.json) as fh:
                    result = json.load(fh)
            else:
                result = run_binary(args.idapbc, path)
            notes = compare(spec, result, args.points, args.seed)
        except Mismatch as exc:
            print(f"MISMATCH {path}: {exc}", file=sys.stderr)
            status = 1
            continue
        except (OSError, json.JSONDecodeError) as exc:
            print(f"MISMATCH {path}: cannot read the result: {exc}", file=sys.stderr)
            status = 1
            continue
        print(f"OK {path}: " + "; ".join(notes))
    return status


if __name__ == "__main__":
    sys.exit(main())
