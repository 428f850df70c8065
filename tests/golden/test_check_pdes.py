#!/usr/bin/env python3
"""Tests of check_pdes.py: it accepts hand-derived PDEs and REJECTS wrong ones.

Run: python3 tests/golden/test_check_pdes.py   (or python3 -m pytest tests/golden)
The hand-derived PDEs come from fake_idapbc.py (a stand-in for `idapbc pdes`); the
perturbation modes make it print wrong results (mutants), each of which must be caught, and
for the reason it was planted for (the message of the check that must fire).

Cost: deriving a spec's PDEs in SymPy is what takes time (cable_planar most), so each shipped
spec is derived ONCE, in-process (check_pdes.Spec), and the correct result and that spec's
mutants are compared against it (check_pdes.compare), the specs spread over two worker
processes.  Every mutant kind appears once, on the spec where it is sharpest (one mutant per
check of the checker; `drop` twice: a second PDE dropped, and a single PDE zeroed); the full
command line (exit 1 and MISMATCH, exit 0 and OK) is run as a subprocess once each way.
The real binary on the shipped specs is the golden.<spec> CTest entries' job; here it runs
only when IDAPBC=path is set.
"""

import concurrent.futures
import contextlib
import glob
import io
import json
import multiprocessing
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import check_pdes  # noqa: E402

CHECK = os.path.join(HERE, "check_pdes.py")
FAKE = os.path.join(HERE, "fake_idapbc.py")
PAPER = {"maglev", "mems_switch", "food_chain", "food_chain_alt", "pendubot", "cable_spatial",
         "cable_planar"}
# The paper's seven specs (the fake binary knows their PDEs by hand).
SPECS = sorted(p for p in glob.glob(os.path.join(ROOT, "specs", "*.yaml"))
               if os.path.splitext(os.path.basename(p))[0] in PAPER)

# mutant kind -> (spec, text the MISMATCH must contain: the check that catches it)
MUTANTS = {
    # the output is not JSON at all: run_binary
    "garbage": ("food_chain_alt", "without valid JSON"),
    # the result's 'kind'
    "kind": ("food_chain_alt", "kind: expected 'pch'"),
    # the unknown renamed, on a mechanical spec (whose check lets the unknowns of the kinetic
    # PDEs through: V_dx must not slip through that door)
    "unknown": ("pendubot", "pdes[0].unknown: expected 'V_d'"),
    # two variable names swapped
    "swapvars": ("food_chain", ".variables: expected"),
    # a coefficient scaled (one containing the unknown function Md23): row spaces differ
    "coef": ("cable_spatial", "row spaces of [coefficients | rhs] differ"),
    # a right-hand side shifted
    "rhs": ("maglev", "row spaces of [coefficients | rhs] differ"),
    # the second of two PDEs dropped: a derived PDE not implied by theirs
    "drop": ("mems_switch", "is not implied by theirs"),
    # an extra independent PDE: theirs not a combination of the derived ones
    "extra": ("food_chain", "is not a combination of the derived ones"),
    # a Pfaffian denominator changed (trigonometric coefficients)
    "pfaffian": ("cable_planar", "denominators are not proportional"),
}
# the single PDE of a mechanical spec replaced by a zero row (fake_idapbc's `drop` there)
MUTANTS_EXTRA = {("drop", "pendubot"): "rank(theirs)=0"}


def path_of(stem):
    return os.path.join(ROOT, "specs", stem + ".yaml")


def check_one(path, modes):
    """Derive path's PDEs once; compare the fake's correct output and its mutants against
    them.  Returns [(mode or None, "OK"/"MISMATCH", message)]."""
    spec = check_pdes.Spec(path)
    out = []
    for mode in [None] + modes:
        if mode:
            os.environ["FAKE_IDAPBC_PERTURB"] = mode
        else:
            os.environ.pop("FAKE_IDAPBC_PERTURB", None)
        try:
            result = check_pdes.run_binary(FAKE, path)
            notes = check_pdes.compare(spec, result)
            out.append((mode, "OK", "; ".join(notes)))
        except check_pdes.Mismatch as exc:
            out.append((mode, "MISMATCH", str(exc)))
    os.environ.pop("FAKE_IDAPBC_PERTURB", None)
    return out


def run_cli(args, perturb=None):
    env = dict(os.environ)
    env.pop("FAKE_IDAPBC_PERTURB", None)
    if perturb:
        env["FAKE_IDAPBC_PERTURB"] = perturb
    proc = subprocess.run([sys.executable, CHECK] + args, capture_output=True, text=True,
                          env=env, timeout=600)
    return proc.returncode, proc.stdout + proc.stderr


def run_main(args):
    """check_pdes.main(args) in this process: (exit status, stdout + stderr)."""
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(buf):
        rc = check_pdes.main(args)
    return rc, buf.getvalue()


RESULTS = {}      # stem -> check_one's list


def setUpModule():
    modes = {os.path.splitext(os.path.basename(p))[0]: [] for p in SPECS}
    for mode, (stem, _) in MUTANTS.items():
        modes[stem].append(mode)
    for mode, stem in MUTANTS_EXTRA:
        modes[stem].append(mode)
    # cable_planar (the slowest derivation) first, so the other worker takes the rest
    order = sorted(modes, key=lambda s: s != "cable_planar")
    ctx = multiprocessing.get_context("fork")
    with concurrent.futures.ProcessPoolExecutor(max_workers=2, mp_context=ctx) as pool:
        futs = {s: pool.submit(check_one, path_of(s), modes[s]) for s in order}
        for s, f in futs.items():
            RESULTS[s] = f.result()


class CheckPdes(unittest.TestCase):
    def test_specs_exist(self):
        names = {os.path.splitext(os.path.basename(p))[0] for p in SPECS}
        self.assertEqual(names, PAPER)

    def test_hand_derived_pdes_match(self):
        for stem in sorted(PAPER):
            with self.subTest(spec=stem):
                mode, verdict, msg = RESULTS[stem][0]
                self.assertIsNone(mode)
                self.assertEqual(verdict, "OK", msg)

    def test_wrong_results_are_rejected(self):
        cases = [(m, s, t) for m, (s, t) in MUTANTS.items()] + \
                [(m, s, t) for (m, s), t in MUTANTS_EXTRA.items()]
        # every mode fake_idapbc.py knows is planted at least once
        modes = set(check_pdes_modes())
        self.assertEqual({m for m, _, _ in cases}, modes)
        for mode, stem, text in cases:
            with self.subTest(mode=mode, spec=stem):
                got = {m: (v, msg) for m, v, msg in RESULTS[stem]}
                verdict, msg = got[mode]
                self.assertEqual(verdict, "MISMATCH", f"perturbation {mode} not caught: {msg}")
                self.assertIn(text, msg, f"perturbation {mode} caught for another reason")

    def test_command_line_exit_status(self):
        spec = path_of("food_chain_alt")
        rc, out = run_cli(["--idapbc", FAKE, spec])
        self.assertEqual(rc, 0, out)
        self.assertIn("OK ", out)
        rc, out = run_cli(["--idapbc", FAKE, spec], perturb="rhs")
        self.assertEqual(rc, 1, out)
        self.assertIn("MISMATCH", out)

    @unittest.skipUnless(os.access(os.environ.get("IDAPBC", ""), os.X_OK),
                         "set IDAPBC=path to also check the real binary (the golden.* tests do)")
    def test_real_binary(self):
        rc, out = run_main(["--idapbc", os.environ["IDAPBC"]] + SPECS)
        self.assertEqual(rc, 0, out)

    def test_own_json_roundtrip_and_subst(self):
        spec = os.path.join(ROOT, "specs", "cable_spatial.yaml")
        rc, out = run_main(["--emit-json", "--subst", "Md23=y*z/2", spec])
        self.assertEqual(rc, 0, out)
        data = json.loads(out)
        # after M_d23 = y z/2 the PE-PDE is -m^2 g z = -k1 z V_y + k2 y V_z (up to scaling)
        paper = {"name": "cable_spatial", "kind": "mechanical", "status": "derived",
                 "pdes": [{"unknown": "V_d", "variables": ["x", "y", "z"],
                           "coefficients": ["0", "-k1*z", "k2*y"], "rhs": "-m^2*g*z"}]}
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
            json.dump(paper, fh)
        try:
            rc, out = run_main(["--json", fh.name, "--subst", "Md23=y*z/2", spec])
            self.assertEqual(rc, 0, out)
            rc, out = run_main(["--json", fh.name, spec])        # without the substitution
            self.assertEqual(rc, 1, out)
            paper["pdes"][0]["rhs"] = "-m*g*z"               # a wrong power of m
            with open(fh.name, "w") as f2:
                json.dump(paper, f2)
            rc, out = run_main(["--json", fh.name, "--subst", "Md23=y*z/2", spec])
            self.assertEqual(rc, 1, out)
        finally:
            os.unlink(fh.name)
        self.assertEqual(len(data["pdes"]), 1)

    def test_strict_names(self):
        """Undeclared names are errors; I, E, S, N, beta, gamma are plain symbols."""
        base = {"name": "t", "parameters": {"I": 1.0, "E": 2.0, "S": 1.0, "N": 1.0,
                                            "beta": 1.0, "gamma": 1.0},
                "pde": {"variables": ["x", "y"],
                        "equations": [{"coefficients": ["I*E", "S + N"],
                                       "rhs": "beta*gamma"}]}}
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "t.yaml")
            with open(p, "w") as fh:
                json.dump(base, fh)
            res = os.path.join(d, "r.json")
            with open(res, "w") as fh:
                json.dump({"name": "t", "kind": "pde", "status": "derived",
                           "pdes": [{"unknown": "u", "variables": ["x", "y"],
                                     "coefficients": ["2*I*E", "2*(S + N)"],
                                     "rhs": "2*beta*gamma"}]}, fh)
            rc, out = run_main(["--json", res, p])
            self.assertEqual(rc, 0, out)
            base["pde"]["equations"][0]["rhs"] = "beta*delta"
            with open(p, "w") as fh:
                json.dump(base, fh)
            rc, out = run_main(["--json", res, p])
            self.assertEqual(rc, 2, out)
            self.assertIn("undeclared identifier 'delta'", out)


def check_pdes_modes():
    """The perturbation modes listed in fake_idapbc.py's docstring."""
    with open(FAKE) as fh:
        text = fh.read()
    doc = text.split('"""')[1]
    return [ln.split()[0] for ln in doc.split("FAKE_IDAPBC_PERTURB=<mode>")[1].splitlines()[1:]
            if ln.startswith("  ") and ln.split()]


if __name__ == "__main__":
    unittest.main()
