#!/usr/bin/env python3
"""Replays the fuzzers' regression inputs through `idapbc pdes`.

Usage: python3 replay.py --idapbc BIN [--dir DIR] [-k SUBSTRING] [-v]

DIR (default: this script's directory) holds the inputs that once made a
fuzz target (fuzz/, scripts/fuzz) fail, plus a few hand-picked hard ones:

  spec/<case>   a whole spec file, run as `BIN pdes <case>` with cwd=DIR/spec
  expr/<case>   one expression, put into the small spec below as H (the
                symbols of fuzz/expr_parser.cpp) and run the same way

Every run must end with exit status 0, 1 or 2 within 5 s (no crash, no
internal error, no hang); with status 2, stderr must be exactly one
diagnostic line "FILE:LINE:COL: error[ID]: message".

Exit status: 0 if every case passed, 1 otherwise.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

TIME_LIMIT = 5.0  # seconds per run
if "ASAN_OPTIONS" in os.environ:  # a Debug build under AddressSanitizer is ~4x slower
    TIME_LIMIT *= 4
HARD_TIMEOUT = 30.0  # kill a hanging run after this long
DIAGNOSTIC = re.compile(rb"\A[^\n]+:\d+:\d+: error\[[a-z_]+\]: [^\n]*\n\Z")

# The symbols of the expression fuzzer: states x1..x3, parameters a and b,
# the let c, the unknown function f of two states.
EXPR_SPEC = """name: fuzz_expr
states: [x1, x2, x3]
parameters: {a: 1.0, b: null}
let: {c: "a*x1"}
unknowns: {f: [x1, x2]}
H: %s
J: [[0, 1, 0], [-1, 0, 0], [0, 0, 0]]
g: [[0], [1], [0]]
"""


def expr_spec(data):
    # JSON string syntax is YAML double-quoted syntax; bytes that are not
    # ASCII arrive as the characters of the same code points.
    return EXPR_SPEC % json.dumps(data.decode("latin-1"))


def run(binary, cwd, name):
    start = time.monotonic()
    try:
        p = subprocess.run([binary, "pdes", name], cwd=cwd, stdin=subprocess.DEVNULL,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=HARD_TIMEOUT)
    except subprocess.TimeoutExpired as e:
        return None, e.stderr or b"", time.monotonic() - start
    return p.returncode, p.stderr, time.monotonic() - start


def check(binary, cwd, name):
    rc, err, secs = run(binary, cwd, name)
    problems = []
    if rc is None:
        problems.append("did not finish within %.0f s (hang?)" % HARD_TIMEOUT)
    elif rc not in (0, 1, 2):
        problems.append("exit status %d, expected 0, 1 or 2" % rc)
    elif rc == 2 and not DIAGNOSTIC.match(err):
        problems.append("stderr is not one diagnostic line")
    if secs >= TIME_LIMIT:
        problems.append("took %.2f s, limit %.1f s" % (secs, TIME_LIMIT))
    return problems, rc, err, secs


def cases(d, sub):
    path = os.path.join(d, sub)
    if not os.path.isdir(path):
        return []
    return sorted(f for f in os.listdir(path)
                  if os.path.isfile(os.path.join(path, f)) and not f.startswith("."))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--idapbc", required=True, help="the idapbc binary")
    ap.add_argument("--dir", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("-k", default="", help="run only cases whose name contains this")
    ap.add_argument("-v", "--verbose", action="store_true", help="list passing cases too")
    args = ap.parse_args()

    binary = os.path.abspath(args.idapbc)
    if not os.access(binary, os.X_OK):
        print("replay.py: %s is not an executable" % binary, file=sys.stderr)
        return 2
    d = os.path.abspath(args.dir)
    failures, total = [], 0
    with tempfile.TemporaryDirectory(prefix="idapbc-fuzz-") as tmp:
        runs = [("spec/" + f, os.path.join(d, "spec"), f) for f in cases(d, "spec")]
        for f in cases(d, "expr"):
            with open(os.path.join(d, "expr", f), "rb") as fh:
                text = expr_spec(fh.read())
            name = f + ".yaml"
            with open(os.path.join(tmp, name), "w", encoding="utf-8") as fh:
                fh.write(text)
            runs.append(("expr/" + f, tmp, name))
        for label, cwd, name in runs:
            if args.k not in label:
                continue
            total += 1
            problems, rc, err, secs = check(binary, cwd, name)
            if not problems:
                if args.verbose:
                    print("ok    %s (exit %d, %.2f s)" % (label, rc, secs))
                continue
            failures.append(label)
            print("FAIL  %s" % label)
            for p in problems:
                print("      - %s" % p)
            print("      exit status: %s, %.2f s" % ("timeout" if rc is None else rc, secs))
            print("      stderr: %r" % err[:600])
    print("\n%d cases: %d passed, %d failed" % (total, total - len(failures), len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
