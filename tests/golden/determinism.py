#!/usr/bin/env python3
"""Determinism (issue 12): the same spec and options give the same output on every run.

Every spec under specs/ and tests/ (recursively; *.yaml, *.yml, *.json files that are specs,
i.e. mappings with 'states', 'mechanical' or 'pde'; tests/errors/ and tests/fuzz/ are skipped:
bad inputs on purpose) is solved RUNS times (default 3), each run in its own process:
`idapbc solve --format json SPEC --timeout T`.  The outputs must be the same after every key
whose name contains "timing" is removed (recursively), key order included, and so must the
exit codes.  Every spec that differs is reported with the first differing JSON path.

A run that hits the timeout is compared like any other (exit 3 every time is deterministic).
When only some runs of a spec time out, the difference is one of load, not of the program: it
is reported as a warning and does not fail the test (--strict-timeouts makes it fail).

Usage:
    determinism.py --idapbc BIN [--jobs N] [--timeout S] [--runs K] [PATH ...]
    determinism.py --self-test       (a fake binary whose output changes between runs must be
                                      reported; one whose only change is timing must not)
PATHs (files or directories) replace the default specs/ and tests/.  The environment variable
IDAPBC_DETERMINISM_PATHS (colon-separated, relative to the repository root) does the same;
scripts/sanitize sets it to `specs` (the shipped specs and specs/pde: all three kinds): under
ASan + UBSan (Debug) the 159 specs x 3 runs take about 5 min instead of 15-30 s.
A run that exits 86 (scripts/sanitize's sanitizer exit code) fails the spec.

Exit status: 0 all deterministic, 1 some spec differs (or the self-test failed), 2 usage.
"""

import argparse
import concurrent.futures
import json
import os
import shlex
import subprocess
import sys
import tempfile
import time

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SKIP = [os.path.join(ROOT, "tests", "errors"), os.path.join(ROOT, "tests", "fuzz")]
EXTS = (".yaml", ".yml", ".json")
KINDS = ("states", "mechanical", "pde")
KILLED = "killed"      # exit "code" of a run that outlived the hard timeout
# a run still alive this long after its --timeout is killed (the self-test shortens it)
KILL_GRACE = float(os.environ.get("IDAPBC_DETERMINISM_KILL_GRACE", "30"))
# scripts/sanitize's ASan/UBSan exit code: a report fails the test that triggered it (and the
# process died without flushing its output, so there is nothing to compare)
SANITIZER_EXIT = 86


# --------------------------------------------------------------------------- specs

def is_spec(path):
    try:
        with open(path) as fh:
            data = yaml.safe_load(fh)     # JSON is YAML
    except (OSError, yaml.YAMLError, UnicodeDecodeError):
        return False
    return isinstance(data, dict) and any(k in data for k in KINDS)


def find_specs(paths):
    out = []
    for p in paths:
        p = os.path.abspath(p)
        if os.path.isfile(p):
            out.append(p)
            continue
        for d, dirs, files in os.walk(p):
            if any(d == s or d.startswith(s + os.sep) for s in SKIP):
                dirs[:] = []
                continue
            dirs.sort()
            out += [os.path.join(d, f) for f in sorted(files) if f.endswith(EXTS)]
    seen, specs = set(), []
    for f in out:
        if f not in seen and is_spec(f):
            seen.add(f)
            specs.append(f)
    return specs


# --------------------------------------------------------------------------- comparison

def strip_timing(obj):
    if isinstance(obj, dict):
        return {k: strip_timing(v) for k, v in obj.items() if "timing" not in k}
    if isinstance(obj, list):
        return [strip_timing(v) for v in obj]
    return obj


def normalise(stdout):
    """(parsed JSON without timing keys, None) or (None, raw text) if it is not JSON."""
    try:
        return strip_timing(json.loads(stdout)), None
    except ValueError:
        return None, stdout


def short(v, n=120):
    s = json.dumps(v) if not isinstance(v, str) else repr(v)
    return s if len(s) <= n else s[:n] + "..."


def first_diff(a, b, path=""):
    """The JSON pointer of the first place where a and b differ (key order counts), with
    what is there in each; None if they are the same."""
    if isinstance(a, dict) and isinstance(b, dict):
        ka, kb = list(a), list(b)
        for i, (x, y) in enumerate(zip(ka, kb)):
            if x != y:
                if set(ka) == set(kb):
                    return f"{path or '/'}", f"key order differs: {ka[i:i + 3]} vs {kb[i:i + 3]}"
                missing = x if x not in b else y
                return f"{path}/{missing}", (f"key {missing!r} only in run "
                                             f"{'1' if missing in a else '2'}")
            d = first_diff(a[x], b[y], f"{path}/{x}")
            if d:
                return d
        if len(ka) != len(kb):
            extra = (ka if len(ka) > len(kb) else kb)[min(len(ka), len(kb))]
            return f"{path}/{extra}", "key present in only one run"
        return None
    if isinstance(a, list) and isinstance(b, list):
        for i, (x, y) in enumerate(zip(a, b)):
            d = first_diff(x, y, f"{path}/{i}")
            if d:
                return d
        if len(a) != len(b):
            return f"{path}/{min(len(a), len(b))}", f"lengths {len(a)} vs {len(b)}"
        return None
    if type(a) is not type(b) or a != b:
        return path or "/", f"{short(a)} vs {short(b)}"
    return None


def run_once(binary, spec, timeout):
    cmd = list(binary) + ["solve", "--format", "json", spec, "--timeout", f"{timeout:g}"]
    t0 = time.monotonic()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL,
                              timeout=timeout + KILL_GRACE)
        rc, out, err = proc.returncode, proc.stdout, proc.stderr
    except subprocess.TimeoutExpired:
        rc, out, err = KILLED, "", ""
    return {"rc": rc, "stdout": out, "stderr": err, "seconds": time.monotonic() - t0}


def check_spec(binary, spec, runs, timeout):
    """Returns (spec, verdict, message, seconds): verdict 'ok', 'differs', 'timeouts' or
    'sanitizer'."""
    res = [run_once(binary, spec, timeout) for _ in range(runs)]
    secs = sum(r["seconds"] for r in res)
    rcs = [r["rc"] for r in res]
    if SANITIZER_EXIT in rcs:
        return spec, "sanitizer", (f"exit codes {rcs}: a sanitizer report (exit "
                                 f"{SANITIZER_EXIT}); outputs not compared"), secs
    timed_out = [rc in (3, KILLED) for rc in rcs]
    if any(timed_out) and not all(timed_out):
        return spec, "timeouts", (f"exit codes {rcs}: only some runs reached the {timeout:g} s "
                                  f"timeout (load, not determinism)"), secs
    if len(set(map(str, rcs))) > 1:
        k = next(i for i, rc in enumerate(rcs) if rc != rcs[0])
        return spec, "differs", f"exit codes differ: {rcs} (run 1 vs run {k + 1})", secs
    base_json, base_text = normalise(res[0]["stdout"])
    for k in range(1, runs):
        js, text = normalise(res[k]["stdout"])
        if base_json is None or js is None:
            if (base_json, base_text) != (js, text):
                what = "not JSON in " + ("both runs" if base_json is None and js is None
                                         else f"run {1 if base_json is None else k + 1}")
                return spec, "differs", f"run 1 vs run {k + 1}: outputs differ ({what})", secs
            continue
        d = first_diff(base_json, js)
        if d:
            return spec, "differs", f"run 1 vs run {k + 1}: first difference at {d[0]}: " \
                                    f"{d[1]}", secs
    return spec, "ok", f"exit {rcs[0]}", secs


def check_all(binary, specs, runs, jobs, timeout, strict_timeouts, quiet=False):
    """Print a line per spec that is not 'ok' and a summary; returns the exit status."""
    t0 = time.monotonic()
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futs = [pool.submit(check_spec, binary, s, runs, timeout) for s in specs]
        for f in concurrent.futures.as_completed(futs):
            results.append(f.result())
    results.sort(key=lambda r: r[0])
    differs = [r for r in results if r[1] == "differs"]
    partial = [r for r in results if r[1] == "timeouts"]
    sanitizer = [r for r in results if r[1] == "sanitizer"]
    for spec, verdict, msg, secs in results:
        rel = os.path.relpath(spec, ROOT) if spec.startswith(ROOT + os.sep) else spec
        if verdict == "differs":
            print(f"DIFFERS {rel}: {msg}")
        elif verdict == "sanitizer":
            print(f"SANITIZER {rel}: {msg}")
        elif verdict == "timeouts":
            print(f"{'DIFFERS' if strict_timeouts else 'WARNING'} {rel}: {msg}")
        elif not quiet:
            print(f"ok      {rel} ({msg}, {secs:.1f} s for {runs} runs)")
    slow = sorted(results, key=lambda r: -r[3])[:5]
    print(f"determinism: {len(specs)} specs x {runs} runs in {time.monotonic() - t0:.0f} s "
          f"(--jobs {jobs}); {len(differs)} differ, {len(partial)} with some runs timed out, "
          f"{len(sanitizer)} with sanitizer reports; "
          f"slowest: " + ", ".join(f"{os.path.basename(r[0])} {r[3]:.1f} s" for r in slow))
    bad = differs + sanitizer + (partial if strict_timeouts else [])
    return 1 if bad or not specs else 0


# --------------------------------------------------------------------------- self-test

FAKE = r'''#!/usr/bin/env python3
# A stand-in for `idapbc solve --format json SPEC`: the spec's stem picks how its output
# changes between runs (run index = how many times this spec was solved before).
import json, os, sys, time
spec = sys.argv[sys.argv.index("--format") + 2]
stem = os.path.splitext(os.path.basename(spec))[0]
state = os.environ["FAKE_STATE_DIR"]
k = 0
while True:
    try:
        os.close(os.open(os.path.join(state, f"{stem}.{k}"), os.O_CREAT | os.O_EXCL))
        break
    except FileExistsError:
        k += 1
out = {"name": stem, "status": "solved", "timing_ms": 1.5 * k,
       "solutions": [{"invariants": ["x*y", "x"], "timing": {"total_ms": k}}]}
rc = 0
if stem == "value_third_run" and k == 2:
    out["solutions"][0]["invariants"][1] = "y"
elif stem == "exit_code":
    rc = k % 2
elif stem == "key_order" and k == 1:
    out = {"status": out["status"], **{a: b for a, b in out.items() if a != "status"}}
elif stem == "extra_key" and k == 1:
    out["warnings"] = ["something"]
elif stem == "not_json":
    print(f"no json {k}")
    sys.exit(0)
elif stem == "sanitizer":
    rc = 86
elif stem == "hangs":
    time.sleep(30)
elif stem == "hangs_once" and k == 0:
    time.sleep(30)
print(json.dumps(out, indent=2))
sys.exit(rc)
'''

# stem -> (must be reported as differing, text the report must contain)
SELF_CASES = {
    "same_but_timing": (False, "ok "),
    "value_third_run": (True, "run 1 vs run 3: first difference at /solutions/0/invariants/1"),
    "exit_code": (True, "exit codes differ: [0, 1, 0]"),
    "key_order": (True, "key order differs"),
    "extra_key": (True, "/warnings"),
    "not_json": (True, "not JSON"),
    "sanitizer": (True, "a sanitizer report (exit 86)"),
    "hangs": (False, "ok "),              # killed every time: the same result
    "hangs_once": (False, "WARNING"),     # only one run timed out: a warning by default
}


def self_test():
    allok = True
    with tempfile.TemporaryDirectory() as tmp:
        fake = os.path.join(tmp, "fake_idapbc.py")
        with open(fake, "w") as fh:
            fh.write(FAKE)
        specdir = os.path.join(tmp, "specs")
        os.mkdir(specdir)
        for stem in SELF_CASES:
            with open(os.path.join(specdir, stem + ".yaml"), "w") as fh:
                fh.write(f"name: {stem}\npde: {{variables: [x, y], equations: []}}\n")
        with open(os.path.join(specdir, "not_a_spec.json"), "w") as fh:
            fh.write('{"title": "a schema"}\n')
        for stems, strict in ((list(SELF_CASES), False), (["hangs_once"], True)):
            state = os.path.join(tmp, f"state{int(strict)}")
            os.mkdir(state)
            cmd = [sys.executable, os.path.abspath(__file__), "--idapbc",
                   shlex.join([sys.executable, fake]), "--timeout", "0.5", "--jobs", "4"]
            cmd += ["--strict-timeouts"] if strict else []
            cmd += [os.path.join(specdir, s + ".yaml") for s in stems] if strict else [specdir]
            env = dict(os.environ, FAKE_STATE_DIR=state, IDAPBC_DETERMINISM_KILL_GRACE="1")
            proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
            lines = proc.stdout.splitlines()
            for stem in stems:
                bad, text = SELF_CASES[stem]
                if strict:
                    bad, text = True, "DIFFERS"
                line = next((ln for ln in lines if f"{stem}.yaml" in ln), "")
                ok = bool(line) and text in line and line.startswith(("DIFFERS", "SANITIZER")) == bad
                allok &= ok
                print(f"[{'ok' if ok else 'BAD'}] {stem}{' (strict)' if strict else ''}: "
                      f"expected {'a report' if bad else 'no failure'} with {text!r}; "
                      f"got {line!r}")
            want_rc = 1
            allok &= proc.returncode == want_rc
            if proc.returncode != want_rc:
                print(f"[BAD] exit status {proc.returncode}, expected {want_rc}\n"
                      f"{proc.stdout}{proc.stderr}")
            if not strict:
                found = "not_a_spec" not in proc.stdout and f"{len(SELF_CASES)} specs" in proc.stdout
                allok &= found
                print(f"[{'ok' if found else 'BAD'}] spec discovery: {len(SELF_CASES)} specs, "
                      f"the non-spec JSON skipped")
        # the repository's own specs: errors/ and fuzz/ skipped, non-specs (the schema) too
        real = find_specs([os.path.join(ROOT, "specs"), os.path.join(ROOT, "tests")])
        rels = [os.path.relpath(f, ROOT) for f in real]
        ok = (len(real) > 100 and "specs/maglev.yaml" in rels
              and "specs/result.schema.json" not in rels
              and any(r.startswith("tests/golden/") for r in rels)
              and any(r.startswith("tests/property/regressions/") for r in rels)
              and not any(r.startswith(("tests/errors/", "tests/fuzz/")) for r in rels))
        allok &= ok
        print(f"[{'ok' if ok else 'BAD'}] the repository's specs: {len(real)} found, none under "
              f"tests/errors/ or tests/fuzz/, specs/result.schema.json skipped")
        # only deterministic specs: exit 0
        state = os.path.join(tmp, "state_good")
        os.mkdir(state)
        proc = subprocess.run([sys.executable, os.path.abspath(__file__), "--idapbc",
                               shlex.join([sys.executable, fake]), "--timeout", "0.5",
                               os.path.join(specdir, "same_but_timing.yaml")],
                              capture_output=True, text=True, timeout=120,
                              env=dict(os.environ, FAKE_STATE_DIR=state))
        ok = proc.returncode == 0
        allok &= ok
        print(f"[{'ok' if ok else 'BAD'}] a deterministic run exits 0 (got {proc.returncode})")
    print("self-test", "PASSED" if allok else "FAILED")
    return 0 if allok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--idapbc", help="the binary (a command line, split like a shell does)")
    ap.add_argument("--jobs", type=int, default=2, help="specs solved in parallel (default 2)")
    ap.add_argument("--timeout", type=float, default=60, help="per run, seconds (default 60)")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--strict-timeouts", action="store_true",
                    help="fail when only some runs of a spec time out")
    ap.add_argument("--quiet", action="store_true", help="no line per deterministic spec")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("paths", nargs="*")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    if not a.idapbc or a.runs < 2:
        ap.print_usage(sys.stderr)
        return 2
    paths = a.paths
    if not paths and os.environ.get("IDAPBC_DETERMINISM_PATHS"):
        paths = [os.path.join(ROOT, p)
                 for p in os.environ["IDAPBC_DETERMINISM_PATHS"].split(":") if p]
        print(f"determinism: IDAPBC_DETERMINISM_PATHS={os.environ['IDAPBC_DETERMINISM_PATHS']}")
    if not paths:
        paths = [os.path.join(ROOT, "specs"), os.path.join(ROOT, "tests")]
    specs = find_specs(paths)
    if not specs:
        print(f"determinism: no specs under {paths}", file=sys.stderr)
        return 1
    return check_all(shlex.split(a.idapbc), specs, a.runs, a.jobs, a.timeout, a.strict_timeouts,
                     a.quiet)


if __name__ == "__main__":
    sys.exit(main())
