#!/usr/bin/env python3
"""Time SymPy's own `pdsolve` on every first-order PDE ported from its test suite
(the cases of sympy_pde_cases.py, i.e. specs/pde/sympy_*.yaml).

    sympy_pdsolve_times.py [--repeat 3] [--format table|csv|json] [NAME_SUBSTRING ...]

Each case is the ORIGINAL SymPy equation with the test's call (the same hint), parameters
a, b, c left symbolic as in the test.  Only the pdsolve call is timed (time.perf_counter),
median of --repeat runs (default 3).  Output: one row per case, name and milliseconds
(`error` if pdsolve raised).  Used by the benchmark script to compare with idapbc.
"""

import argparse
import json
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import sympy as sp  # noqa: E402
from sympy.solvers.pde import pdsolve  # noqa: E402

import sympy_pde_cases  # noqa: E402

HINTS = {"test_pdsolve_variable_coeff": "1st_linear_variable_coeff",
         "test_pdsolve_all": "all"}


def time_case(test, eq, repeat):
    kwargs = {}
    if test in HINTS:
        kwargs["hint"] = HINTS[test]
    times = []
    for _ in range(repeat):
        sp.core.cache.clear_cache()     # no warm cache from the previous run
        t0 = time.perf_counter()
        pdsolve(eq, sympy_pde_cases.u, **kwargs)
        times.append((time.perf_counter() - t0) * 1000.0)
    return statistics.median(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--format", choices=["table", "csv", "json"], default="table")
    ap.add_argument("filter", nargs="*")
    args = ap.parse_args()
    rows = []
    for name, test, k, eq, expected, note in sympy_pde_cases.cases():
        if args.filter and not any(f in name for f in args.filter):
            continue
        try:
            ms = time_case(test, eq, args.repeat)
        except Exception as exc:  # noqa: BLE001
            rows.append((name, None, f"{type(exc).__name__}: {exc}"))
            continue
        rows.append((name, ms, None))
    if args.format == "json":
        print(json.dumps([{"name": n, "ms": ms, "error": e} for n, ms, e in rows], indent=2))
    elif args.format == "csv":
        print("name,ms")
        for n, ms, e in rows:
            print(f"{n},{'error' if ms is None else f'{ms:.3f}'}")
    else:
        print(f"{'name':58s} {'ms':>10s}")
        for n, ms, e in rows:
            print(f"{n:58s} {'error' if ms is None else f'{ms:10.2f}'}"
                  + (f"   ({e})" if e else ""))
    return 0   # a pdsolve failure is reported in its row ("error"), not as a script failure


if __name__ == "__main__":
    sys.exit(main())
