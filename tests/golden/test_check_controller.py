#!/usr/bin/env python3
"""The controller checks of check_solution.py reject doctored REAL results of the tool.

Usage: test_check_controller.py --idapbc BIN [--specs DIR]

For every shipped spec whose result has `equilibrium.assignable == true`, the untouched
result must be accepted and each of these doctored copies rejected:
  * controller.u[0] with its sign flipped;
  * H_d scaled by 1.001;
  * one of hessian_eigenvalues off by 1e-3 (relative);
  * `assignable` turned into false with a made-up negative restricted eigenvalue (the
    checker must refute it with a Phi of its own).
For every result with `assignable == false` and restricted_eigenvalues, a copy whose
restricted eigenvalues are all made positive must be rejected (the inertia is recomputed).
Exit 0 if every verdict is as expected.
"""

import argparse
import copy
import glob
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CHECK = os.path.join(HERE, "check_solution.py")


def run_tool(binary, spec):
    proc = subprocess.run([binary, "solve", spec, "--format", "json"], capture_output=True,
                          text=True, timeout=300)
    return json.loads(proc.stdout)


def verdict(result, spec, tmp):
    path = os.path.join(tmp, "r.json")
    with open(path, "w") as fh:
        json.dump(result, fh)
    proc = subprocess.run([sys.executable, CHECK, "--json", path, spec], capture_output=True,
                          text=True)
    return proc.returncode == 0, proc.stdout.strip().splitlines()


def doctored(result):
    eq = result.get("equilibrium") or {}
    out = []
    if eq.get("assignable") is True:
        d = copy.deepcopy(result)
        d["controller"]["u"][0] = f"-({d['controller']['u'][0]})"
        out.append(("u[0] sign flipped", d))
        d = copy.deepcopy(result)
        d["H_d"] = f"1001/1000*({d['H_d']})"
        out.append(("H_d scaled by 1.001", d))
        d = copy.deepcopy(result)
        ev = list(d["equilibrium"]["hessian_eigenvalues"])
        ev[-1] = ev[-1] * 1.001
        d["equilibrium"]["hessian_eigenvalues"] = ev
        out.append(("a Hessian eigenvalue off by 1e-3", d))
        d = copy.deepcopy(result)
        d["equilibrium"].update({"assignable": False, "reason": "doctored",
                                 "restricted_eigenvalues": [-1.0]})
        out.append(("assignable claimed false", d))
    elif eq.get("restricted_eigenvalues"):
        d = copy.deepcopy(result)
        d["equilibrium"]["restricted_eigenvalues"] = [
            abs(float(v)) + 1.0 for v in eq["restricted_eigenvalues"]]
        out.append(("restricted eigenvalues made positive", d))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--idapbc", required=True)
    ap.add_argument("--specs", default=os.path.join(HERE, "..", "..", "specs"))
    args = ap.parse_args()
    specs = sorted(glob.glob(os.path.join(args.specs, "*.yaml")) +
                   glob.glob(os.path.join(HERE, "unseen", "*.yaml")))
    allok = True
    with tempfile.TemporaryDirectory() as tmp:
        for spec in specs:
            result = run_tool(args.idapbc, spec)
            cases = doctored(result)
            if not cases:
                continue
            name = os.path.splitext(os.path.basename(spec))[0]
            ok, lines = verdict(result, spec, tmp)
            print(f"[{'ok' if ok else 'BAD'}] {name}: untouched result "
                  f"{'accepted' if ok else 'REJECTED'}")
            if not ok:
                print("\n".join("        " + ln for ln in lines[:6]))
            allok &= ok
            for label, d in cases:
                passed, lines = verdict(d, spec, tmp)
                good = not passed
                allok &= good
                print(f"[{'ok' if good else 'BAD'}] {name}: {label}: "
                      f"{'rejected' if good else 'ACCEPTED'}")
                for ln in [ln for ln in lines if "WRONG" in ln or "failure" in ln][:1]:
                    print(f"        {ln.strip()[:200]}")
    print("controller checker test", "PASSED" if allok else "FAILED")
    return 0 if allok else 1


if __name__ == "__main__":
    sys.exit(main())
