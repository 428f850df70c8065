#!/usr/bin/env python3
"""Solves one spec several times: every run must end with exit 0 or 1 (a status), never a
crash. For failures that depend on the run (GiNaC's term order is not the same every time)."""
import argparse
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--idapbc", required=True)
    ap.add_argument("--runs", type=int, default=12)
    ap.add_argument("spec")
    a = ap.parse_args()
    for k in range(a.runs):
        r = subprocess.run([a.idapbc, "solve", a.spec, "--format", "json", "--timeout", "20"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=60)
        if r.returncode not in (0, 1):
            print(f"FAIL run {k + 1}: exit {r.returncode}\n{r.stderr[-2000:]}")
            return 1
    print(f"OK {a.runs} runs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
