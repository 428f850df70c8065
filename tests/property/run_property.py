#!/usr/bin/env python3
"""Property test of `idapbc solve` on random solvable first-order linear PDEs.

Usage:
    run_property.py --idapbc BIN [--count N] [--seed S] [--jobs J] [--timeout T]
                    [--table FILE.md] [--records FILE.jsonl] [--save DIR] [--quiet]
    run_property.py --print-spec INDEX [--seed S]      (the spec of one problem)
    run_property.py --self-test                         (doctored results are rejected)

Problems come from generator.py (built backwards from known invariants and a known particular
part, so every one is solvable).  Each is written as a `pde` spec, solved with
`BIN solve SPEC --format json --timeout T`, and checked here, independently of the tool
(SymPy derivatives, mpmath at 40 digits, 10 random points, random parameter values in
[0.3, 2] rather than the spec's values):

* every reported invariant phi: X_a phi = 0 for every equation a;
* the reported particular u_p: X_a u_p = R_a;
* the general solution, Phi replaced by a concrete function, solves every equation;
* the invariants are functionally independent (numerical Jacobian rank == their number);
* `solved` needs all n - rank invariants (the number is known by construction) and a
  particular part; the tool's `expected_invariants` must be that number;
* `incompatible` is wrong by construction (the system has the solution u_p);
* the exit status agrees with the status.

A failed check of anything reported is a WRONG CLAIM.  Findings that fail the run: wrong
claims, crashes (exit 4, a signal, unreadable output), hangs (no exit within T + 30 s),
refused input (exit 2), a generator whose own answer fails (a bug here).  Time-outs (exit 3)
are counted, not failed.  The table gives, per class and number of variables, the fraction
of each outcome.
"""

import argparse
import json
import multiprocessing
import os
import random
import signal
import statistics
import subprocess
import sys
import tempfile
import time

import mpmath
import sympy as sp
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "golden"))
import generator  # noqa: E402
from check_solution import Parser, concrete_phi  # noqa: E402

DPS = 40
TOL = mpmath.mpf(10) ** -25
NPOINTS = 10
GRACE = 30
CHECK_SECONDS = 120
OUTCOMES = ["solved", "partial", "unsolved", "incompatible", "timeout", "crash", "unchecked"]


# --------------------------------------------------------------------------- numerics

class Checker:
    """Residual checks of one problem's equations, at random points."""

    def __init__(self, spec, rng):
        mpmath.mp.dps = DPS
        self.rng = rng
        self.parser = Parser()
        pde = spec["pde"]
        self.xs = [self.parser.symbol(str(v)) for v in pde["variables"]]
        self.params = [self.parser.symbol(str(p)) for p in (spec.get("parameters") or {})]
        for p in generator.PARAMS:            # parameters the answer may use
            if self.parser.symbol(str(p)) not in self.params:
                self.params.append(self.parser.symbol(str(p)))
        self.syms = self.xs + self.params
        self.eqs = [([self.parser.parse(c) for c in eq["coefficients"]],
                     self.parser.parse(eq["rhs"])) for eq in pde["equations"]]

    def parse(self, text, **extra):
        e = self.parser.parse(text, extra=extra or None)
        foreign = e.free_symbols - set(self.syms)
        if foreign:
            raise ValueError(f"unknown symbols {sorted(map(str, foreign))} in {text!r}")
        return e

    def point(self):
        return [mpmath.mpf(self.rng.uniform(0.3, 2.0)) for _ in self.syms]

    def values(self, f):
        """Values of a lambdified list at a random point, or None (pole, non-finite)."""
        try:
            vals = [mpmath.mpc(v) for v in f(*self.point())]
        except (ZeroDivisionError, ValueError, OverflowError, TypeError):
            return None
        if not all(mpmath.isfinite(v) for v in vals):
            return None
        return vals

    def vanishes(self, terms):
        """sum(terms) == 0 at NPOINTS points: None if so, else a description."""
        f = sp.lambdify(self.syms, terms, modules="mpmath")
        good = 0
        for _ in range(NPOINTS * 5):
            vals = self.values(f)
            if vals is None:
                continue
            good += 1
            scale = max(abs(v) for v in vals)
            rel = abs(mpmath.fsum(vals)) / scale if scale else mpmath.mpf(0)
            if rel > TOL:
                return f"relative residual {mpmath.nstr(rel, 3)}"
            if good >= NPOINTS:
                return None
        return None if good >= 3 else "unchecked: no evaluable points"

    def solves(self, u, homogeneous):
        """Which equations u fails: X_a u = 0 (homogeneous) or X_a u = R_a."""
        bad = []
        for a, (P, R) in enumerate(self.eqs):
            terms = [c * sp.diff(u, x) for c, x in zip(P, self.xs) if c != 0]
            if not homogeneous:
                terms.append(-R)
            why = self.vanishes(terms or [sp.Integer(0)])
            if why:
                bad.append(f"equation {a + 1}: {why}")
        return bad

    def rank(self, exprs):
        jac = [[sp.diff(e, x) for x in self.xs] for e in exprs]
        return generator.rank_of(jac, self.syms, self.rng) if exprs else 0


# --------------------------------------------------------------------------- one problem

def run_tool(binary, path, timeout):
    try:
        proc = subprocess.run([binary, "solve", path, "--format", "json",
                               "--timeout", str(timeout)],
                              capture_output=True, text=True, timeout=timeout + GRACE)
    except subprocess.TimeoutExpired:
        return None, None, f"hang: no exit within {timeout + GRACE} s"
    try:
        return json.loads(proc.stdout), proc.returncode, proc.stderr.strip()[:300]
    except json.JSONDecodeError:
        return None, proc.returncode, (f"unreadable output: {proc.stdout[:200]!r} "
                                       f"{proc.stderr[:300]!r}")


def check_result(pr, spec, result, rc):
    """(outcome, wrong claims, notes, invariants found)."""
    chk = Checker(spec, random.Random(f"check:{pr.seed}:{pr.index}"))
    wrong, notes = [], []
    # the generator's own answer first (a failure is a bug of this test, not of the tool)
    for e in pr.invariants:
        if chk.solves(chk.parse(generator.to_text(e)), True):
            raise RuntimeError(f"generator: known invariant {e} fails")
    if chk.solves(chk.parse(generator.to_text(pr.particular)), False):
        raise RuntimeError(f"generator: known particular {pr.particular} fails")
    status = result.get("status")
    sols = result.get("solutions") or []
    want_rc = {"solved": 0, "partial": 1, "unsolved": 1, "incompatible": 1}.get(status)
    if rc == 3:
        outcome = "timeout"
    elif want_rc is None:
        return "crash", [], [f"status {status!r} (exit {rc})"], 0
    else:
        outcome = status
        if rc != want_rc:
            wrong.append(f"exit status {rc} with status {status}")
    if status == "incompatible":
        wrong.append(f"incompatible (obstruction {result.get('obstruction')!r}) but "
                     f"u = {generator.to_text(pr.particular)} solves the system")
    if len(sols) != 1:
        if outcome != "timeout":
            wrong.append(f"{len(sols)} solution entries for one unknown")
        return outcome, wrong, notes, 0
    s = sols[0]
    if s.get("implicit"):
        wrong.append("implicit solution of a linear equation")
        return outcome, wrong, notes, 0
    if outcome != "timeout" and s.get("expected_invariants") not in (None, pr.expected):
        wrong.append(f"expected_invariants {s.get('expected_invariants')}, "
                     f"but there are {pr.expected}")
    if outcome != "timeout" and s.get("closure_rank") not in (None, len(pr.fields)):
        wrong.append(f"closure_rank {s.get('closure_rank')}, but it is {len(pr.fields)}")
    invs = []
    for text in s.get("invariants") or []:
        try:
            phi = chk.parse(text)
        except Exception as exc:  # noqa: BLE001
            wrong.append(f"invariant {text!r}: {exc}")
            continue
        bad = chk.solves(phi, True)
        if any("unchecked" not in b for b in bad):
            wrong.append(f"invariant {text!r}: {'; '.join(bad)}")
        elif bad:
            notes.append(f"invariant {text!r}: {'; '.join(bad)}")
        invs.append(phi)
    if invs:
        r = chk.rank(invs)
        if r != len(invs):
            wrong.append(f"{len(invs)} invariants but Jacobian rank {r}")
    part = s.get("particular")
    if part is not None:
        try:
            bad = chk.solves(chk.parse(part), False)
            if any("unchecked" not in b for b in bad):
                wrong.append(f"particular {part!r}: {'; '.join(bad)}")
        except Exception as exc:  # noqa: BLE001
            wrong.append(f"particular {part!r}: {exc}")
    gen = s.get("general")
    if gen is not None and part is not None:
        lam, _ = concrete_phi(len(invs), random.Random(pr.index))
        try:
            # `C`: the arbitrary constant when there are no invariants
            extra = {"C": sp.Rational(3, 7)} | ({"Phi": lam} if lam is not None else {})
            g = chk.parse(gen, **extra)
            bad = chk.solves(g, False)
            if any("unchecked" not in b for b in bad):
                wrong.append(f"general {gen!r}: {'; '.join(bad)}")
        except Exception as exc:  # noqa: BLE001
            wrong.append(f"general {gen!r}: {exc}")
    if status == "solved":
        if len(invs) != pr.expected:
            wrong.append(f"solved with {len(invs)} of {pr.expected} invariants")
        if part is None:
            wrong.append("solved without a particular part")
        if s.get("verified") is not True:
            wrong.append("solved but not verified")
    if s.get("status") != status and status in ("solved", "partial"):
        wrong.append(f"status {status} but solution status {s.get('status')}")
    if status in ("partial", "unsolved") and s.get("reason"):
        notes.append(f"{status}: {s.get('reason')}")
    return outcome, wrong, notes, len(invs)


class SlowCheck(Exception):
    pass


def on_alarm(signum, frame):
    raise SlowCheck()


def run_one(job):
    """One problem, the generation and the checks limited to CHECK_SECONDS of wall time
    (SymPy on a huge answer): past that the problem is `unchecked`, not failed."""
    signal.signal(signal.SIGALRM, on_alarm)
    signal.alarm(CHECK_SECONDS + int(job[3]) + GRACE)
    try:
        return run_one_checked(job)
    except SlowCheck:
        binary, seed, index, timeout, save = job
        cls, n = generator.COMBOS[index % len(generator.COMBOS)]
        return {"index": index, "class": cls, "n": n, "expected": 0, "found": 0, "wrong": [],
                "notes": [f"generation or check over {CHECK_SECONDS} s"], "seconds": 0.0,
                "name": f"prop_{cls}_n{n}_{seed}_{index}", "outcome": "unchecked"}
    finally:
        signal.alarm(0)


def run_one_checked(job):
    binary, seed, index, timeout, save = job
    pr = generator.problem(seed, index)
    text = pr.spec_yaml()
    rec = {"index": index, "class": pr.cls, "n": pr.n, "expected": pr.expected,
           "found": 0, "wrong": [], "notes": [], "name": pr.name}
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, pr.name + ".yaml")
        with open(path, "w") as fh:
            fh.write(text)
        t0 = time.monotonic()
        result, rc, err = run_tool(binary, path, timeout)
        rec["seconds"] = round(time.monotonic() - t0, 3)
    rec["rc"] = rc
    if result is None:
        rec["outcome"] = "crash"
        rec["notes"].append(err)
    elif rc == 2:
        rec["outcome"] = "crash"
        rec["notes"].append(f"input refused: {err}")
    elif rc not in (0, 1, 3):
        rec["outcome"] = "crash"
        rec["notes"].append(f"exit {rc}: {err}")
    else:
        try:
            spec = yaml.safe_load(text)
            rec["outcome"], rec["wrong"], notes, rec["found"] = check_result(pr, spec, result,
                                                                             rc)
            rec["notes"] += notes
        except RuntimeError as exc:
            rec["outcome"] = "crash"
            rec["generator_bug"] = str(exc)
        rec["timing_ms"] = result.get("timing_ms")
    if save and (rec["wrong"] or rec["outcome"] == "crash"):
        os.makedirs(save, exist_ok=True)
        with open(os.path.join(save, pr.name + ".yaml"), "w") as fh:
            fh.write(text)
        if result is not None:
            with open(os.path.join(save, pr.name + ".json"), "w") as fh:
                json.dump(result, fh, indent=1)
    return rec


# --------------------------------------------------------------------------- self-test

def self_test(seed=7, count=10):
    """The checker accepts the generator's own answer and rejects doctored ones."""
    t = generator.to_text
    ok = True
    for index in range(count):
        pr = generator.problem(seed, index)
        if len(pr.invariants) != pr.expected:
            continue                      # class kernel: the answer is not complete
        spec = yaml.safe_load(pr.spec_yaml())
        x = next(v for v, c in zip(pr.xs, pr.fields[0]) if c != 0)   # X_1 x != 0
        inv = [t(e) for e in pr.invariants]
        good = {"status": "solved", "solutions": [{
            "status": "solved", "implicit": False, "expected_invariants": pr.expected,
            "closure_rank": len(pr.fields), "invariants": inv,
            "particular": t(pr.particular), "verified": True,
            "general": f"Phi({', '.join(inv)}) + ({t(pr.particular)})"}]}

        def doctored(**kw):
            r = json.loads(json.dumps(good))
            r.update(kw.pop("top", {}))
            r["solutions"][0].update(kw)
            return r
        cases = [("the known answer", good, 0, True),
                 ("invariant + 1e-20 x", doctored(invariants=[inv[0] + f" + 1/10^20*{x}"]
                                                  + inv[1:]), 0, False),
                 ("particular + x", doctored(particular=f"{t(pr.particular)} + {x}"), 0,
                  False),
                 ("a dependent invariant", doctored(invariants=inv + [f"({inv[0]})^2"]), 0,
                  False),
                 ("solved, one invariant short", doctored(invariants=inv[:-1]), 0, False),
                 ("incompatible", doctored(top={"status": "incompatible"},
                                           status="incompatible"), 1, False),
                 ("exit status 1 for solved", good, 1, False),
                 ("wrong expected_invariants", doctored(expected_invariants=pr.expected + 1),
                  0, False)]
        for label, result, rc, accept in cases:
            outcome, wrong, _, _ = check_result(pr, spec, result, rc)
            if (not wrong) != accept:
                ok = False
                print(f"[BAD] #{index} {pr.cls} n={pr.n}: {label}: "
                      f"{'rejected' if wrong else 'accepted'} {wrong}")
    print("self-test", "PASSED" if ok else "FAILED")
    return 0 if ok else 1


# --------------------------------------------------------------------------- table

def pct(k, n):
    return f"{k} ({100 * k / n:.0f}%)" if k else "0"


def table(recs):
    order = {c: i for i, c in enumerate(generator.SINGLE_CLASSES + ["system"])}
    groups = {}
    for r in recs:
        groups.setdefault((r["class"], r["n"]), []).append(r)
        groups.setdefault((r["class"], "all"), []).append(r)
        groups.setdefault(("all", "all"), []).append(r)
    keyf = lambda k: (order.get(k[0], 99), 99 if k[1] == "all" else k[1])
    head = ["class", "n", "problems"] + OUTCOMES + ["wrong", "invariants found",
                                                    "median s"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for key in sorted(groups, key=keyf):
        rs = groups[key]
        n = len(rs)
        row = [str(key[0]), str(key[1]), str(n)]
        row += [pct(sum(r["outcome"] == o for r in rs), n) for o in OUTCOMES]
        row.append(pct(sum(bool(r["wrong"]) for r in rs), n))
        exp = sum(r["expected"] for r in rs)
        row.append(f"{sum(r['found'] for r in rs)}/{exp}")
        row.append(f"{statistics.median(r['seconds'] for r in rs):.2f}")
        if key[1] == "all":
            row = [f"**{c}**" for c in row]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--idapbc")
    ap.add_argument("--count", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=10)
    ap.add_argument("--table", help="also write the table (markdown) to this file")
    ap.add_argument("--records", help="write one JSON line per problem to this file")
    ap.add_argument("--from-records", metavar="FILE",
                    help="print the table of saved records instead of running")
    ap.add_argument("--save", help="directory for the specs and results of findings")
    ap.add_argument("--print-spec", type=int, metavar="INDEX")
    ap.add_argument("--quiet", action="store_true")
    ap.add_argument("--self-test", action="store_true",
                    help="show that doctored results are rejected (no tool needed)")
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    if args.print_spec is not None:
        sys.stdout.write(generator.problem(args.seed, args.print_spec).spec_yaml())
        return 0
    if args.from_records:
        with open(args.from_records) as fh:
            print(table([json.loads(line) for line in fh if line.strip()]))
        return 0
    if not args.idapbc:
        ap.error("--idapbc is required")
    binary = os.path.abspath(args.idapbc)
    jobs = [(binary, args.seed, i, args.timeout, args.save) for i in range(args.count)]
    t0 = time.monotonic()
    recs = []
    ctx = multiprocessing.get_context("fork")
    out = open(args.records, "w") if args.records else None   # written as they come
    with ctx.Pool(max(1, args.jobs)) as pool:
        for rec in pool.imap_unordered(run_one, jobs):
            recs.append(rec)
            if out:
                out.write(json.dumps(rec) + "\n")
                out.flush()
            bad = rec["wrong"] or rec["outcome"] == "crash"
            if bad or not args.quiet:
                print(f"[{len(recs)}/{args.count}] #{rec['index']} {rec['class']} n={rec['n']}: "
                      f"{rec['outcome']} {rec['found']}/{rec['expected']} invariants, "
                      f"{rec['seconds']:.2f} s", flush=True)
            for w in rec["wrong"]:
                print(f"    WRONG CLAIM: {w}", flush=True)
            if rec["outcome"] == "crash":
                for w in rec["notes"] + [rec.get("generator_bug", "")]:
                    if w:
                        print(f"    crash: {w}", flush=True)
    recs.sort(key=lambda r: r["index"])
    elapsed = time.monotonic() - t0
    tab = table(recs)
    print()
    print(f"{args.count} problems, seed {args.seed}, timeout {args.timeout:g} s, "
          f"{args.jobs} jobs, {elapsed:.0f} s")
    print(tab)
    if args.table:
        with open(args.table, "w") as fh:
            fh.write(tab + "\n")
    if out:
        out.close()
    wrong = [r for r in recs if r["wrong"]]
    crash = [r for r in recs if r["outcome"] == "crash"]
    if wrong or crash:
        print(f"\n*** {len(wrong)} problem(s) with WRONG CLAIMS, {len(crash)} crash(es) "
              f"(reproduce: run_property.py --print-spec INDEX --seed {args.seed}) ***",
              file=sys.stderr)
        for r in wrong + crash:
            print(f"***   #{r['index']} {r['name']}: {r['outcome']} "
                  f"{r['wrong'] or r['notes'] or r.get('generator_bug')}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
