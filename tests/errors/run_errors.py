#!/usr/bin/env python3
"""Error-case tests for `idapbc pdes`.

Usage: python3 run_errors.py --idapbc BIN [--dir DIR] [-k SUBSTRING] [-v]

Static cases live in DIR (default: this script's directory):

  <case>.yaml | <case>.json   the bad spec
  <case>.expected             the exact one-line diagnostic on stderr

Each is run as `BIN pdes <case>.yaml` with cwd=DIR and must exit 2, print
nothing on stdout, print exactly the expected line (newline-terminated) on
stderr, and take less than 2 s.

Generated cases (inputs too big to keep in the repository) are written by
this script into a temporary directory and run the same way, with cwd set to
that directory so the file part of the message is the bare file name.

"Must succeed" cases live in DIR/valid/: `<case>.yaml | .json` must exit 0 in
less than 2 s.  If `<case>.expected` exists, every non-empty line of it must
occur in stderr (e.g. `warning[psd_undecided]`); otherwise stderr must be
empty.

Exit status: 0 if every case passed, 1 otherwise.
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

TIME_LIMIT = 2.0  # seconds per run
HARD_TIMEOUT = 20.0  # kill a hanging run after this long

# A small valid port-Hamiltonian spec the generated cases are built from.
# Line 4 is H, line 7 is g (the last line).
PCH = (
    "name: t\n"
    "states: [x1, x2]\n"
    "parameters: {a: 1.0}\n"
    'H: "x1^2/2 + x2^2/2"\n'
    "J: [[0, 1], [-1, 0]]\n"
    "R: [[0, 0], [0, a]]\n"
    "g: [[0], [1]]\n"
)
H_LINE = 'H: "x1^2/2 + x2^2/2"'


def with_H(expr):
    return PCH.replace(H_LINE, 'H: "' + expr + '"')


def huge_file(size):
    head = PCH + "# "
    return head + "x" * (size - len(head) - 1) + "\n"


def generated_cases():
    """(file name, content as bytes or None, expected stderr line) per case.

    content None: the file is not created (nonexistent file); the special
    value "DIR" creates a directory of that name.
    """
    ten_mb = 10 * 1024 * 1024
    cases = []

    # A 10 MB file is refused by size before any parsing.
    cases.append((
        "huge_10mb.yaml", huge_file(ten_mb),
        "huge_10mb.yaml:1:1: error[input_too_large]: the spec is %d bytes; "
        "the limit is 1048576 bytes" % ten_mb))

    # An expression nested 5000 parentheses deep: the limit is 200 levels,
    # so the error points at the 201st '(' (column 5 is the first one).
    cases.append((
        "deep_expression_5000.yaml", with_H("(" * 5000 + "x1" + ")" * 5000),
        "deep_expression_5000.yaml:4:205: error[expression_too_deep]: "
        "the expression nests deeper than 200 levels (at /H)"))

    # 5000 unary minus signs: same limit, the 201st '-'.
    cases.append((
        "deep_unary_5000.yaml", with_H("-" * 5000 + "x1"),
        "deep_unary_5000.yaml:4:205: error[expression_too_deep]: "
        "the expression nests deeper than 200 levels (at /H)"))

    # YAML flow nesting 5000 deep: refused at the 65th '[' (title: is line 8).
    cases.append((
        "deep_yaml_flow_5000.yaml",
        PCH + "title: " + "[" * 5000 + "]" * 5000 + "\n",
        "deep_yaml_flow_5000.yaml:8:72: error[nesting_too_deep]: "
        "the document nests deeper than 64 levels"))

    # The same, after a double-quoted scalar with an escaped quote: the
    # nesting check must not lose track of which text is quoted.
    cases.append((
        "deep_yaml_after_escape.yaml",
        PCH + 'title: "a\\" b"\nsource: ' + "[" * 5000 + "]" * 5000 + "\n",
        "deep_yaml_after_escape.yaml:9:73: error[nesting_too_deep]: "
        "the document nests deeper than 64 levels"))

    # ... and after a plain scalar containing a '"' (not a quote in YAML).
    cases.append((
        "deep_yaml_after_plain_quote.yaml",
        PCH + 'title: a"b\nsource: ' + "[" * 5000 + "]" * 5000 + "\n",
        "deep_yaml_after_plain_quote.yaml:9:73: error[nesting_too_deep]: "
        "the document nests deeper than 64 levels"))

    # YAML block nesting 5000 deep in 10 kB ("- - - ... x"): the 65th
    # sequence starts at column 3 + 2*64 = 131 of line 9.
    cases.append((
        "deep_yaml_block_5000.yaml",
        PCH + "title:\n  " + "- " * 5000 + "x\n",
        "deep_yaml_block_5000.yaml:9:131: error[nesting_too_deep]: "
        "the document nests deeper than 64 levels"))

    # Block maps nested 1300 deep (one more space per level, 850 kB): the
    # 65th map (the first is line 9, column 2) is at line 73, column 66.
    cases.append((
        "deep_yaml_block_map.yaml",
        PCH + "design:\n" + "".join(" " * (i + 1) + "k:\n" for i in range(1300)),
        "deep_yaml_block_map.yaml:73:66: error[nesting_too_deep]: "
        "the document nests deeper than 64 levels"))

    # One expression longer than the 65536-character limit.
    cases.append((
        "long_expression.yaml", with_H("+".join(["x1"] * 40000)),
        "long_expression.yaml:4:5: error[expression_too_large]: "
        "the expression is longer than 65536 characters (at /H)"))

    # A file that does not exist, and a directory.
    cases.append((
        "nonexistent.yaml", None,
        "nonexistent.yaml: error[io]: cannot read the spec: No such file or directory"))
    cases.append((
        "a_directory", "DIR",
        "a_directory: error[io]: cannot read the spec: it is a directory"))
    return cases


class Runner:
    def __init__(self, binary, verbose):
        self.binary = binary
        self.verbose = verbose
        self.passed = 0
        self.failures = []

    def run(self, cwd, name):
        start = time.monotonic()
        try:
            p = subprocess.run([self.binary, "pdes", name], cwd=cwd, stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               timeout=HARD_TIMEOUT)
        except subprocess.TimeoutExpired as e:
            return None, e.stdout or b"", e.stderr or b"", time.monotonic() - start
        return p.returncode, p.stdout, p.stderr, time.monotonic() - start

    def record(self, label, problems, rc, out, err, secs):
        if not problems:
            self.passed += 1
            if self.verbose:
                print("ok    %s (%.2f s)" % (label, secs))
            return
        self.failures.append(label)
        print("FAIL  %s" % label)
        for p in problems:
            print("      - %s" % p)
        print("      exit status: %s, %.2f s" % ("timeout" if rc is None else rc, secs))
        if out:
            print("      stdout: %r" % out[:300])
        print("      stderr: %r" % err[:600])

    def check_error(self, label, cwd, name, expected):
        rc, out, err, secs = self.run(cwd, name)
        problems = []
        if rc is None:
            problems.append("did not finish within %.0f s (hang?)" % HARD_TIMEOUT)
        elif rc != 2:
            problems.append("exit status %d, expected 2" % rc)
        if secs >= TIME_LIMIT:
            problems.append("took %.2f s, limit %.1f s" % (secs, TIME_LIMIT))
        if out:
            problems.append("stdout is not empty")
        want = (expected + "\n").encode()
        if err != want:
            problems.append("stderr differs; expected %r" % want)
        self.record(label, problems, rc, out, err, secs)

    def check_valid(self, label, cwd, name, needles):
        rc, out, err, secs = self.run(cwd, name)
        problems = []
        if rc is None:
            problems.append("did not finish within %.0f s (hang?)" % HARD_TIMEOUT)
        elif rc != 0:
            problems.append("exit status %d, expected 0" % rc)
        if secs >= TIME_LIMIT:
            problems.append("took %.2f s, limit %.1f s" % (secs, TIME_LIMIT))
        text = err.decode("utf-8", "replace")
        if needles:
            for n in needles:
                if n not in text:
                    problems.append("stderr does not contain %r" % n)
        elif err:
            problems.append("stderr is not empty")
        self.record(label, problems, rc, b"", err, secs)


def spec_files(d):
    if not os.path.isdir(d):
        return []
    return sorted(f for f in os.listdir(d)
                  if f.endswith((".yaml", ".yml", ".json")) and os.path.isfile(os.path.join(d, f)))


def read_expected(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    lines = text.rstrip("\n").split("\n")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--idapbc", required=True, help="the idapbc binary")
    ap.add_argument("--dir", default=os.path.dirname(os.path.abspath(__file__)),
                    help="the directory of the cases (default: this script's)")
    ap.add_argument("-k", default="", help="run only cases whose name contains this")
    ap.add_argument("-v", "--verbose", action="store_true", help="list passing cases too")
    args = ap.parse_args()

    binary = os.path.abspath(args.idapbc)
    if not os.access(binary, os.X_OK):
        print("run_errors.py: %s is not an executable" % binary, file=sys.stderr)
        return 2
    d = os.path.abspath(args.dir)
    r = Runner(binary, args.verbose)
    total = 0

    # Static error cases.
    for f in spec_files(d):
        if args.k not in f:
            continue
        total += 1
        case = os.path.splitext(f)[0]
        exp = os.path.join(d, case + ".expected")
        if not os.path.exists(exp):
            r.failures.append(f)
            print("FAIL  %s\n      - no %s.expected" % (f, case))
            continue
        lines = read_expected(exp)
        if len(lines) != 1 or not lines[0]:
            r.failures.append(f)
            print("FAIL  %s\n      - %s.expected must hold exactly one line" % (f, case))
            continue
        r.check_error(f, d, f, lines[0])

    # Generated error cases.
    with tempfile.TemporaryDirectory(prefix="idapbc-errors-") as tmp:
        for name, content, expected in generated_cases():
            if args.k not in name:
                continue
            total += 1
            path = os.path.join(tmp, name)
            if content == "DIR":
                os.mkdir(path)
            elif content is not None:
                with open(path, "wb") as fh:
                    fh.write(content.encode() if isinstance(content, str) else content)
            r.check_error("(generated) " + name, tmp, name, expected)

    # Must-succeed cases.
    vd = os.path.join(d, "valid")
    for f in spec_files(vd):
        if args.k not in f:
            continue
        total += 1
        case = os.path.splitext(f)[0]
        exp = os.path.join(vd, case + ".expected")
        needles = [l for l in read_expected(exp) if l.strip()] if os.path.exists(exp) else []
        r.check_valid("valid/" + f, vd, f, needles)

    print("\n%d cases: %d passed, %d failed" % (total, r.passed, len(r.failures)))
    return 1 if r.failures else 0


if __name__ == "__main__":
    sys.exit(main())
