#!/usr/bin/env python3
"""A stand-in for `idapbc pdes SPEC --format json`, for testing check_pdes.py.

It prints HAND-DERIVED matching PDEs (the paper's / ERRATA's forms, deliberately scaled and
combined differently from what check_pdes.py derives) for the shipped specs, looked up by the
spec's file stem.  FAKE_IDAPBC_PERTURB=<mode> makes it print a wrong result:
  coef      one coefficient multiplied by 11/10
  rhs       1 added to one right-hand side
  drop      the last PDE dropped (and its Pfaffian)
  extra     an extra independent PDE appended
  swapvars  two variable names swapped in 'variables'
  unknown   the unknown renamed
  pfaffian  one Pfaffian denominator changed
  kind      wrong 'kind'
  garbage   not JSON at all
"""

import json
import os
import sys

P2 = ("(-2*x*y*cos(theta) + b*y*cos(theta) + a*b*sin(theta)*cos(theta)"
      " + 2*x^2*sin(theta) - 2*b*x*sin(theta))")
J3ALT = "(-(x1^2 + 2*x1*x2 - 2*x2*x3 + 2*x2 - 2)/2)"

# name -> (kind, unknown, variables, [(coefficients, rhs), ...])
HAND = {
    # (9): K3 = 0 and, divided by alpha, the reduced PDE (14)
    "maglev": ("pch", "H_a", ["x1", "x2", "x3"], [
        (["0", "0", "1"], "0"),
        (["1", "c1*x1 + c2*x2 + c3", "0"], "-(1 - x2)*x1/k")]),
    # K2 = 0 and the reduced system (20) (row 2 times x1, plus b*x1 times row 1)
    "mems_switch": ("pch", "H_a", ["x1", "x2", "x3"], [
        (["0", "2", "0"], "0"),
        (["-x1", "0", "beta*(x1 + c0)"], "-beta*x3/c1")]),
    # first row and the corrected second row with J1 = 0, f = -1, g = 0
    "food_chain": ("pch", "H_a", ["x1", "x2", "x3"], [
        (["-1", "0", "-1"], "-x1 + x1*x2 + 2"),
        (["0", "-1", "0"], "-x1*x2 - x2 + x2*x3 + 1")]),
    "food_chain_alt": ("pch", "H_a", ["x1", "x2", "x3"], [
        (["1", "0", "1"], "x1 - x1*x2 - 2"),
        (["0", "-1", J3ALT], f"-x1*x2 - x2 + x2*x3 + 1 - {J3ALT}")]),
    # (18) with lambda4 = -lambda3
    "pendubot": ("mechanical", "V_d", ["q1", "q2"], [
        (["lambda3(q2)", "-lambda3(q2)"], "c5*g*sin(q1 + q2)")]),
    # G_perp = [0, -b z, b y], times m/b
    "cable_spatial": ("mechanical", "V_d", ["x", "y", "z"], [
        (["0", "-z*(y^2/2 + k1) + y*Md23(y, z)", "-z*Md23(y, z) + y*(z^2/2 + k2)"],
         "-m^2*g*z")]),
    # (42)
    "cable_planar": ("mechanical", "V_d", ["x", "y", "theta"], [
        (["a*(2*cos(theta)*y^2 - 2*sin(theta)*x*y + b*y*sin(theta) - a*b*sin(theta)^2)",
          f"a*{P2}",
          "2*a*x*sin(theta) - 2*a*y*cos(theta) + b*y - a*b*sin(theta)"],
         f"m*g*a*{P2}")]),
}


def main(argv):
    if len(argv) != 4 or argv[0] != "pdes" or argv[2:] != ["--format", "json"]:
        print("usage: fake_idapbc.py pdes SPEC --format json", file=sys.stderr)
        return 2
    name = os.path.splitext(os.path.basename(argv[1]))[0]
    if name not in HAND:
        print(f"fake_idapbc: no hand-derived PDEs for {name}", file=sys.stderr)
        return 2
    kind, unknown, variables, rows = HAND[name]
    mode = os.environ.get("FAKE_IDAPBC_PERTURB", "")
    rows = [(list(c), r) for c, r in rows]
    variables = list(variables)
    if mode == "garbage":
        print("this is not JSON {")
        return 0
    last = len(rows) - 1
    if mode == "coef":
        c, r = rows[last]
        i = next(i for i, e in enumerate(c) if e != "0")
        c[i] = f"(11/10)*({c[i]})"
    elif mode == "rhs":
        c, r = rows[last]
        rows[last] = (c, f"({r}) + 1")
    elif mode == "drop":
        if len(rows) > 1:
            rows.pop()
        else:  # a single PDE: drop it by replacing it with a multiple of nothing
            rows = [(["0"] * len(variables), "0")]
    elif mode == "extra":
        rows.append((["1"] + ["0"] * (len(variables) - 1), variables[-1]))
    elif mode == "swapvars":
        variables[-2], variables[-1] = variables[-1], variables[-2]
    elif mode == "unknown":
        unknown = unknown + "x"
    elif mode == "kind":
        kind = "pde"
    pdes = [{"unknown": unknown, "variables": variables, "coefficients": c, "rhs": r}
            for c, r in rows]
    pf = [{"ratios": [f"d{v}/({e})" for v, e in zip(variables + [unknown], c + [r])],
           "combinations": []} for c, r in rows]
    if mode == "pfaffian":
        pf[-1]["ratios"][0] = pf[-1]["ratios"][0][:-1] + " + 1)"
    print(json.dumps({"name": name, "kind": kind, "status": "derived",
                      "pdes": pdes, "pfaffian": pf}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
