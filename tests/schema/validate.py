#!/usr/bin/env python3
"""Validates idapbc's JSON output against specs/result.schema.json.

Usage: validate.py --idapbc BIN --schema FILE SPEC...

For every spec: `pdes --format json`, `solve --format json` and, when the
solve assigned the equilibrium, `simulate --format json` (in a temporary
directory). Also checks that the schema rejects a few broken results, so
that this test can fail. Exit 0 if all is valid.
"""
import argparse
import copy
import json
import os
import subprocess
import sys
import tempfile

import jsonschema


def run(binary, *args, cwd=None):
    p = subprocess.run([binary, *args], capture_output=True, text=True, timeout=300, cwd=cwd)
    if p.returncode not in (0, 1):
        raise SystemExit(f"{' '.join(args)}: exit {p.returncode}: {p.stderr}")
    return json.loads(p.stdout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--idapbc", required=True)
    ap.add_argument("--schema", required=True)
    ap.add_argument("specs", nargs="+")
    a = ap.parse_args()
    a.idapbc = os.path.abspath(a.idapbc)
    a.specs = [os.path.abspath(f) for f in a.specs]
    schema = json.load(open(a.schema))
    jsonschema.Draft202012Validator.check_schema(schema)
    v = jsonschema.Draft202012Validator(schema)
    failures = 0
    solved_sample = None
    for spec in a.specs:
        outputs = [("pdes", run(a.idapbc, "pdes", spec, "--format", "json"))]
        solved = run(a.idapbc, "solve", spec, "--format", "json")
        outputs.append(("solve", solved))
        if solved.get("equilibrium", {}).get("assignable"):
            solved_sample = solved
            with tempfile.TemporaryDirectory() as d:
                outputs.append(("simulate", run(a.idapbc, "simulate", spec, "--format", "json",
                                                "--t-end", "5", cwd=d)))
        for what, out in outputs:
            errors = sorted(v.iter_errors(out), key=lambda e: list(e.path))
            for e in errors[:5]:
                print(f"{spec}: {what}: {'/'.join(map(str, e.path))}: {e.message[:300]}")
            failures += bool(errors)
    # The schema must reject broken results (else this test could not fail).
    if solved_sample is not None:
        broken = []
        b = copy.deepcopy(solved_sample); del b["status"]; broken.append(("no status", b))
        b = copy.deepcopy(solved_sample); b["solutions"][0]["verified"] = False; broken.append(("solved, unverified", b))
        b = copy.deepcopy(solved_sample); b["equilibrium"]["hessian_positive"] = False; broken.append(("assignable, indefinite", b))
        b = copy.deepcopy(solved_sample); b["unexpected"] = 1; broken.append(("unknown key", b))
        b = copy.deepcopy(solved_sample); b["controller"]["u"] = []; broken.append(("no u", b))
        for what, b in broken:
            if v.is_valid(b):
                print(f"schema accepts a broken result: {what}")
                failures += 1
    else:
        print("no spec with an assigned equilibrium: the negative checks did not run")
        failures += 1
    print(f"{len(a.specs)} specs, {failures} invalid")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
