#!/usr/bin/env python3
"""Tests of check_pdes.py: it accepts hand-derived PDEs and REJECTS wrong ones.

Run: python3 tests/golden/test_check_pdes.py   (or python3 -m pytest tests/golden)
The hand-derived PDEs come from fake_idapbc.py (a stand-in for `idapbc pdes`); the
perturbation modes make it print wrong results, each of which must be caught.
"""

import glob
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CHECK = os.path.join(HERE, "check_pdes.py")
FAKE = os.path.join(HERE, "fake_idapbc.py")
BINARY = os.path.join(ROOT, "build", "apps", "idapbc", "idapbc")
PAPER = {"maglev", "mems_switch", "food_chain", "food_chain_alt", "pendubot", "cable_spatial",
         "cable_planar"}
# The paper's seven specs (the fake binary knows their PDEs by hand).
SPECS = sorted(p for p in glob.glob(os.path.join(ROOT, "specs", "*.yaml"))
               if os.path.splitext(os.path.basename(p))[0] in PAPER)


def run(args, perturb=None):
    env = dict(os.environ)
    env.pop("FAKE_IDAPBC_PERTURB", None)
    if perturb:
        env["FAKE_IDAPBC_PERTURB"] = perturb
    proc = subprocess.run([sys.executable, CHECK] + args, capture_output=True, text=True,
                          env=env, timeout=600)
    return proc.returncode, proc.stdout + proc.stderr


class CheckPdes(unittest.TestCase):
    def test_specs_exist(self):
        names = {os.path.splitext(os.path.basename(p))[0] for p in SPECS}
        self.assertEqual(names, {"maglev", "mems_switch", "food_chain", "food_chain_alt",
                                 "pendubot", "cable_spatial", "cable_planar"})

    def test_hand_derived_pdes_match(self):
        rc, out = run(["--idapbc", FAKE] + SPECS)
        self.assertEqual(rc, 0, out)
        self.assertEqual(out.count("OK "), len(SPECS), out)

    def test_wrong_results_are_rejected(self):
        for mode in ["coef", "rhs", "drop", "extra", "swapvars", "unknown", "pfaffian",
                     "kind", "garbage"]:
            for spec in SPECS:
                with self.subTest(mode=mode, spec=os.path.basename(spec)):
                    rc, out = run(["--idapbc", FAKE, spec], perturb=mode)
                    self.assertEqual(rc, 1, f"perturbation {mode} not caught:\n{out}")
                    self.assertIn("MISMATCH", out)

    @unittest.skipUnless(os.access(os.environ.get("IDAPBC", BINARY), os.X_OK),
                         "idapbc binary not built (set IDAPBC=path)")
    def test_real_binary(self):
        rc, out = run(["--idapbc", os.environ.get("IDAPBC", BINARY)] + SPECS)
        self.assertEqual(rc, 0, out)

    def test_own_json_roundtrip_and_subst(self):
        spec = os.path.join(ROOT, "specs", "cable_spatial.yaml")
        rc, out = run(["--emit-json", "--subst", "Md23=y*z/2", spec])
        self.assertEqual(rc, 0, out)
        data = json.loads(out)
        # after M_d23 = y z/2 the PE-PDE is -m^2 g z = -k1 z V_y + k2 y V_z (up to scaling)
        paper = {"name": "cable_spatial", "kind": "mechanical", "status": "derived",
                 "pdes": [{"unknown": "V_d", "variables": ["x", "y", "z"],
                           "coefficients": ["0", "-k1*z", "k2*y"], "rhs": "-m^2*g*z"}]}
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
            json.dump(paper, fh)
        try:
            rc, out = run(["--json", fh.name, "--subst", "Md23=y*z/2", spec])
            self.assertEqual(rc, 0, out)
            rc, out = run(["--json", fh.name, spec])        # without the substitution
            self.assertEqual(rc, 1, out)
            paper["pdes"][0]["rhs"] = "-m*g*z"               # a wrong power of m
            with open(fh.name, "w") as f2:
                json.dump(paper, f2)
            rc, out = run(["--json", fh.name, "--subst", "Md23=y*z/2", spec])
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
            rc, out = run(["--json", res, p])
            self.assertEqual(rc, 0, out)
            base["pde"]["equations"][0]["rhs"] = "beta*delta"
            with open(p, "w") as fh:
                json.dump(base, fh)
            rc, out = run(["--json", res, p])
            self.assertEqual(rc, 2, out)
            self.assertIn("undeclared identifier 'delta'", out)


if __name__ == "__main__":
    unittest.main()
