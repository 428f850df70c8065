#!/usr/bin/env python3
"""CLI tests on the built binary: options, exit codes, stdin, output files,
JSON validity, and LaTeX that pdflatex compiles.

Usage: test_cli.py --idapbc BIN --specs DIR
"""
import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

BIN = None
SPECS = None
TRUST = None


def run(*args, stdin=None, cwd=None):
    t0 = time.monotonic()
    p = subprocess.run([BIN, *args], input=stdin, capture_output=True, text=True, cwd=cwd,
                       timeout=60)
    p.elapsed = time.monotonic() - t0
    return p


def shipped():
    return sorted(os.path.join(SPECS, f) for f in os.listdir(SPECS) if f.endswith(".yaml"))


def trust_specs(assignable):
    """tests/golden/trust specs whose `expect: {assignable: ...}` is the given value."""
    import yaml
    out = []
    for f in sorted(os.listdir(TRUST)):
        if f.endswith(".yaml"):
            with open(os.path.join(TRUST, f)) as fh:
                if (yaml.safe_load(fh).get("expect") or {}).get("assignable") is assignable:
                    out.append(os.path.join(TRUST, f))
    return out


class Cli(unittest.TestCase):
    def test_help_and_version(self):
        p = run("--help")
        self.assertEqual(p.returncode, 0)
        self.assertIn("pdes", p.stdout)
        p = run("--version")
        self.assertEqual(p.returncode, 0)
        self.assertRegex(p.stdout.strip(), r"^idapbc \d+\.\d+\.\d+$")
        p = run("pdes", "--help")
        self.assertEqual(p.returncode, 0)
        self.assertIn("--format", p.stdout)

    def test_usage_errors_exit_2_with_one_line(self):
        for args in [(), ("pdes",), ("pdes", "x.yaml", "--format", "xml"), ("frobnicate",),
                     ("pdes", "a.yaml", "--bogus")]:
            p = run(*args)
            self.assertEqual(p.returncode, 2, args)
            self.assertEqual(p.stdout, "", args)
            self.assertEqual(len(p.stderr.strip().splitlines()), 1, (args, p.stderr))
            self.assertIn("error[usage]", p.stderr, args)

    def test_missing_file(self):
        p = run("pdes", "no/such/spec.yaml")
        self.assertEqual(p.returncode, 2)
        self.assertEqual(p.stdout, "")
        self.assertEqual(p.stderr.strip(),
                         "no/such/spec.yaml: error[io]: cannot read the spec: No such file or directory")

    def test_directory_is_not_a_spec(self):
        p = run("pdes", SPECS)
        self.assertEqual(p.returncode, 2)
        self.assertIn("error[io]", p.stderr)

    def test_stdin_gives_same_result_as_file(self):
        spec = shipped()[0]
        with open(spec) as f:
            text = f.read()
        a = run("pdes", spec, "--format", "json")
        b = run("pdes", "-", "--format", "json", stdin=text)
        self.assertEqual(a.returncode, 0, a.stderr)
        self.assertEqual(b.returncode, 0, b.stderr)
        self.assertEqual(json.loads(a.stdout), json.loads(b.stdout))

    def test_stdin_errors_name_stdin(self):
        p = run("pdes", "-", stdin="name: a\nstates: [x]\nH: \"y\"\nJ: [[0]]\ng: [[1]]\n")
        self.assertEqual(p.returncode, 2)
        self.assertEqual(p.stderr.strip(),
                         "<stdin>:3:5: error[unknown_symbol]: 'y' is not declared (at /H)")

    def test_output_file(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "r.json")
            p = run("pdes", shipped()[0], "--format", "json", "-o", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(p.stdout, "")
            with open(out) as f:
                self.assertIn("pdes", json.load(f))
            p = run("pdes", shipped()[0], "-o", os.path.join(d, "no", "dir", "x"))
            self.assertEqual(p.returncode, 2)
            self.assertEqual(p.stderr.strip(), os.path.join(d, "no", "dir", "x") +
                             ": error[io]: cannot write the output file")

    def test_json_contract_on_every_shipped_spec(self):
        for spec in shipped():
            p = run("pdes", spec, "--format", "json")
            self.assertEqual(p.returncode, 0, (spec, p.stderr))
            j = json.loads(p.stdout)
            self.assertEqual(j["name"], os.path.basename(spec)[:-5])
            self.assertEqual(j["status"], "derived")
            self.assertIn(j["kind"], ["pch", "mechanical", "pde"])
            self.assertGreater(len(j["pdes"]), 0)
            self.assertEqual(len(j["pdes"]), len(j["pfaffian"]))
            for pde, pf in zip(j["pdes"], j["pfaffian"]):
                self.assertEqual(len(pde["coefficients"]), len(pde["variables"]))
                self.assertEqual(len(pf["ratios"]), len(pde["variables"]) + 1)

    def test_output_is_the_same_in_every_run(self):
        # GiNaC's own term order changes with address-space layout; ours must not.
        for spec in shipped():
            for fmt in ("json", "latex", "text"):
                outs = {run("pdes", spec, "--format", fmt).stdout for _ in range(4)}
                self.assertEqual(len(outs), 1, (spec, fmt))

    def test_text_is_default(self):
        p = run("pdes", shipped()[0])
        self.assertEqual(p.returncode, 0)
        self.assertIn("matching PDE", p.stdout)
        self.assertIn("Pfaffian:", p.stdout)

    @unittest.skipUnless(shutil.which("pdflatex"), "pdflatex not installed")
    def test_latex_standalone_compiles(self):
        for spec in shipped():
            with tempfile.TemporaryDirectory() as d:
                tex = os.path.join(d, "out.tex")
                p = run("pdes", spec, "--format", "latex", "--standalone", "-o", tex)
                self.assertEqual(p.returncode, 0, p.stderr)
                c = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error",
                                    "out.tex"], cwd=d, capture_output=True, text=True, timeout=120)
                self.assertEqual(c.returncode, 0, (spec, c.stdout[-2000:]))
                self.assertTrue(os.path.exists(os.path.join(d, "out.pdf")))

    def test_latex_fragment_is_displays(self):
        p = run("pdes", os.path.join(SPECS, "cable_planar.yaml"), "--format", "latex")
        self.assertEqual(p.returncode, 0)
        self.assertTrue(p.stdout.startswith("\\begin{equation}"))
        self.assertIn("\\theta", p.stdout)
        self.assertNotIn("\\documentclass", p.stdout)
        self.assertEqual(p.stdout.count("\\begin{"), p.stdout.count("\\end{"))

    @unittest.skipUnless(shutil.which("pdflatex"), "pdflatex not installed")
    def test_latex_fits_the_page(self):
        # Issue 15: every shipped spec's document has no line more than 20 pt too wide, no
        # GiNaC notation for derivatives, and the latex: map is used.
        for spec in shipped():
            with tempfile.TemporaryDirectory() as d:
                tex = os.path.join(d, "out.tex")
                p = run("solve", spec, "--format", "latex", "--standalone", "-o", tex)
                self.assertIn(p.returncode, (0, 1), p.stderr)
                text = open(tex).read()
                if json.loads(run("solve", spec, "--format", "json").stdout).get("H_d"):
                    self.assertIn("H_{d}", text, spec)
                self.assertNotIn("\\partial_{0}", text, spec)
                self.assertNotIn("D[", text, spec)
                c = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "out.tex"],
                                   cwd=d, capture_output=True, text=True, timeout=120)
                self.assertEqual(c.returncode, 0, (spec, c.stdout[-2000:]))
                log = open(os.path.join(d, "out.log"), errors="replace").read()
                worst = max([float(x) for x in re.findall(r"Overfull \\hbox \(([0-9.]+)pt too wide", log)] or [0])
                self.assertLessEqual(worst, 20, (spec, worst))

    def test_printed_results_stay_short(self):
        # Issue 15: with the spec's let names and the repeated subexpressions named, u and H_d
        # print short (cable_planar's u was 2 KB, pendubot's 4.4 KB); the JSON keeps them whole
        # (and equal: check_solution.py re-derives them).
        worst = {}
        for spec in shipped():
            text = run("solve", spec).stdout
            lines = [l for l in text.splitlines() if l.startswith(("u[", "H_d =", "  where "))]
            worst[os.path.basename(spec)] = max([len(l) for l in lines] or [0])
        self.assertLess(worst["cable_planar.yaml"], 1000, worst)
        for spec, n in worst.items():
            self.assertLess(n, 2000, (spec, worst))
        self.assertIn("where w1 = ", run("solve", os.path.join(SPECS, "pendubot.yaml")).stdout)

    def test_generated_code_says_what_xi_and_x_star_are(self):
        code = run("solve", os.path.join(SPECS, "mems_switch.yaml"), "--format", "python").stdout
        self.assertIn("where the invariants are", code)
        self.assertRegex(code, r"\n  xi1 = beta\*c0\*log\(x1\) \+ beta\*x1 \+ x3\n")
        self.assertIn("x* (the assigned equilibrium, a strict minimum of H_d): x1 = x1s;", code)

    def test_latex_map_spells_names(self):
        spec = ("name: t\nstates: [x1, x2]\nparameters: {kk: 2}\nH: \"kk*x1^2/2 + x2^2/2\"\n"
                "J: [[0, 1], [-1, 0]]\ng: [[0], [1]]\n"
                "latex: {x1: \"\\\\lambda\", kk: \"k_{\\\\mathrm{s}}\"}\n")
        p = run("solve", "-", "--format", "latex", stdin=spec)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("\\lambda", p.stdout)
        self.assertIn("k_{\\mathrm{s}}", p.stdout)
        self.assertNotIn("x_{1}", p.stdout)
        p = run("pdes", "-", "--format", "latex", stdin=spec.replace("latex: {x1:", "latex: {x9:"))
        self.assertEqual(p.returncode, 2)
        self.assertIn("error[unknown_symbol]", p.stderr)

    def test_batch_checks_expectations_and_writes_junit(self):
        import xml.etree.ElementTree as ET
        with tempfile.TemporaryDirectory() as d:
            good = open(os.path.join(SPECS, "maglev.yaml")).read()
            with open(os.path.join(d, "a_good.yaml"), "w") as f:
                f.write(good)
            bad = good.replace("expect: {status: solved, invariants: 1}",
                               "expect: {status: solved, invariants: 2}")
            self.assertNotEqual(bad, good)
            with open(os.path.join(d, "b_bad.yaml"), "w") as f:
                f.write(bad.replace("name: maglev", "name: maglev_bad"))
            junit = os.path.join(d, "out.xml")
            p = run("batch", d, "--jobs", "2", "--junit", junit)
            self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
            self.assertIn("expected 2 invariants, got 1", p.stderr)
            self.assertRegex(p.stdout, r"2 specs, 1 passed, 1 failed")
            root = ET.parse(junit).getroot()
            self.assertEqual(root.get("tests"), "2")
            self.assertEqual(root.get("failures"), "1")
            cases = {c.get("name"): c for c in root.iter("testcase")}
            self.assertIsNone(cases["maglev"].find("failure"))
            self.assertIsNotNone(cases["maglev_bad"].find("failure"))
            os.remove(os.path.join(d, "b_bad.yaml"))
            p = run("batch", d)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)

    def test_batch_without_specs_is_a_usage_error(self):
        with tempfile.TemporaryDirectory() as d:
            p = run("batch", d)
            self.assertEqual(p.returncode, 2)
            self.assertEqual(p.stderr.strip(), "idapbc: error[usage]: batch: no spec files "
                                               "(*.yaml, *.yml, *.json) found")

    # Issue 14: every shipped total-energy-shaping design (M_d with several unknown entries) is
    # assigned and its closed loop converges from the default perturbation of x*.
    def test_total_energy_shaping_designs_converge(self):
        import yaml
        shipped = []
        for path in sorted(glob.glob(os.path.join(SPECS, "*.yaml"))):
            with open(path) as fh:
                spec = yaml.safe_load(fh)
            if "mechanical" in spec and len(spec.get("unknowns", {})) >= 2:
                shipped.append(path)
        self.assertGreaterEqual(len(shipped), 4, shipped)  # ball-beam, cart-pole, PVTOL, Furuta
        for path in shipped:
            with tempfile.TemporaryDirectory() as d:
                p = run("simulate", path, "--format", "json", cwd=d)
                self.assertEqual(p.returncode, 0, (path, p.stderr))
                j = json.loads(p.stdout)
                self.assertTrue(j["equilibrium"]["assignable"], path)
                self.assertEqual(len(j["kinetic"]["functions"]), len(yaml.safe_load(open(path))["unknowns"]))
                sim = j["simulation"]
                self.assertTrue(sim["converged"], path)
                self.assertTrue(sim["H_d_decreasing"], path)
                self.assertLess(sim["final_distance"], 1e-3 * sim["initial_distance"], path)

    def test_simulate_converges_and_writes_csv_and_svg(self):
        import xml.etree.ElementTree as ET
        with tempfile.TemporaryDirectory() as d:
            p = run("simulate", os.path.join(SPECS, "cable_planar.yaml"), "--format", "json",
                    "--t-end", "60", cwd=d)
            self.assertEqual(p.returncode, 0, p.stderr)
            sim = json.loads(p.stdout)["simulation"]
            self.assertTrue(sim["converged"])
            self.assertTrue(sim["H_d_decreasing"])
            self.assertLess(sim["final_distance"], 1e-2 * sim["initial_distance"])
            rows = open(os.path.join(d, "cable_planar_sim.csv")).read().splitlines()
            self.assertEqual(rows[0], "t,x,y,theta,p1,p2,p3,H_d,u1,u2")
            self.assertGreater(len(rows), 100)
            root = ET.parse(os.path.join(d, "cable_planar_sim.svg")).getroot()
            self.assertEqual(root.tag, "{http://www.w3.org/2000/svg}svg")
            # Issue 15: one panel per state, then H_d and each input; x* dashed in the states'.
            ns = "{http://www.w3.org/2000/svg}"
            panels = [g for g in root.iter(ns + "g") if g.get("class") == "panel"]
            self.assertEqual([g.get("data-column") for g in panels],
                             ["x", "y", "theta", "p1", "p2", "p3", "H_d", "u1", "u2"])
            for g in panels:
                self.assertEqual(len([l for l in g.iter(ns + "polyline") if l.get("class") == "series"]), 1)
                targets = [l for l in g.iter(ns + "line") if l.get("class") == "target"]
                self.assertEqual(len(targets), 0 if g.get("data-column") in ("H_d", "u1", "u2") else 1)
                self.assertGreater(len(list(g.iter(ns + "text"))), 2)  # tick labels and the axis label
            # The time axis covers the transient, not the whole run.
            last_tick = max(float(t.text) for t in panels[0].iter(ns + "text")
                            if t.get("text-anchor") == "middle" and t.text.replace(".", "").isdigit())
            self.assertLess(last_tick, 60)

    def test_tune_chooses_certifies_and_simulates(self):
        # Issue 13: the shipped maglev as written is not assignable; with c3 tuned it is, and
        # every later output uses the chosen value.
        p = run("solve", os.path.join(SPECS, "maglev_tune.yaml"), "--format", "json")
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        d = j["design_choice"]
        c3 = d["values"]["c3"]
        self.assertTrue(-5 <= c3 <= 5)
        self.assertGreater(d["margin"], 0)
        self.assertIn("grid", d["method"])
        self.assertTrue(j["equilibrium"]["assignable"])
        self.assertTrue(j["equilibrium"]["hessian_positive"])
        self.assertTrue(j["controller"]["closed_loop_verified"])
        text = run("solve", os.path.join(SPECS, "maglev_tune.yaml")).stdout
        self.assertIn("design choice: c3 = %s" % d["exact"]["c3"], text)
        code = run("solve", os.path.join(SPECS, "maglev_tune.yaml"), "--format", "python").stdout
        self.assertIn("= c3  (%s, chosen by the design search)" % d["exact"]["c3"], code)
        with tempfile.TemporaryDirectory() as dd:
            p = run("simulate", os.path.join(SPECS, "maglev_tune.yaml"), "--format", "json", cwd=dd)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertTrue(json.loads(p.stdout)["simulation"]["converged"])
        # As written (c3 = 0.5): not assignable, and the condition on the design's constants.
        p = run("solve", os.path.join(SPECS, "maglev.yaml"), "--format", "json")
        self.assertEqual(p.returncode, 1)
        e = json.loads(p.stdout)["equilibrium"]
        self.assertFalse(e["assignable"])
        self.assertFalse(e["proved"])
        self.assertTrue(e["conditions"])
        self.assertFalse(e["conditions"][0]["holds"])

    def test_tune_proves_when_no_value_works(self):
        p = run("solve", os.path.join(SPECS, "pendubot_tune.yaml"), "--format", "json")
        self.assertEqual(p.returncode, 1)
        j = json.loads(p.stdout)
        self.assertNotIn("design_choice", j)
        self.assertFalse(j["equilibrium"]["assignable"])
        self.assertTrue(j["equilibrium"]["proved"])
        self.assertIn("proved: the Hessian of H_d at x* restricted to the kernel", j["equilibrium"]["reason"])
        self.assertIn("lambda1", j["equilibrium"]["reason"])
        p = run("solve", os.path.join(SPECS, "iwp_tune.yaml"), "--format", "json")
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        a2 = j["design_choice"]["values"]["a2"]
        self.assertLess(a2 * a2, 3.0 * 2.0)  # M_d = [[3, a2], [a2, 2]] positive definite
        self.assertTrue(j["kinetic"]["M_d_positive_at_equilibrium"])

    def test_report_is_one_document(self):
        with tempfile.TemporaryDirectory() as d:
            p = run("report", os.path.join(SPECS, "maglev_tune.yaml"), "-o", os.path.join(d, "r.tex"), "--no-pdf")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("wrote " + os.path.join(d, "r.tex"), p.stdout)
            text = open(os.path.join(d, "r.tex")).read()
            for part in ("The system", "Matching PDEs", "Integrable combinations", "curl test", "Solution",
                         "Controller", "Equilibrium", "Simulation", "\\begin{picture}", "\\end{document}"):
                self.assertIn(part, text)
            if shutil.which("pdflatex"):
                p = run("report", os.path.join(SPECS, "pendubot.yaml"), "-o", os.path.join(d, "p.tex"))
                self.assertEqual(p.returncode, 1, p.stderr)  # not assignable: no simulation, still a report
                self.assertIn("wrote " + os.path.join(d, "p.pdf"), p.stdout)
                self.assertNotIn("\\begin{picture}", open(os.path.join(d, "p.tex")).read())
                # Every shipped spec's report compiles with no line (or page) overfull by more than 20 pt.
                for spec in shipped():
                    tex = os.path.join(d, os.path.basename(spec) + ".tex")
                    p = run("report", spec, "-o", tex)
                    self.assertIn(p.returncode, (0, 1), (spec, p.stderr))
                    self.assertIn("wrote " + tex[:-4] + ".pdf", p.stdout, spec)
                    log = open(tex[:-4] + ".log", errors="replace").read()
                    worst = max([float(x) for x in re.findall(r"Overfull \\[hv]box \(([0-9.]+)pt too", log)] or [0])
                    self.assertLessEqual(worst, 20, spec)

    def test_no_ginac_notation_in_any_output(self):
        # Issue 15: derivatives print as diff(f, i)(args) (text, JSON, code) or f', D_i f (LaTeX).
        for spec in shipped():
            for fmt in ("text", "json", "latex"):
                out = run("solve", spec, "--format", fmt).stdout
                self.assertNotIn("D[", out, (spec, fmt))
                self.assertNotIn("\\partial_{0}", out, (spec, fmt))
        out = run("solve", os.path.join(SPECS, "maglev.yaml")).stdout
        self.assertIn("diff(Phi, 1)(", out)

    def test_simulate_bad_x0_is_a_usage_error(self):
        with tempfile.TemporaryDirectory() as d:
            p = run("simulate", os.path.join(SPECS, "cable_planar.yaml"), "--x0", "1,2", cwd=d)
            self.assertEqual(p.returncode, 2)
            self.assertIn("--x0 needs 6 values, one per state, not 2", p.stderr)
            p = run("simulate", os.path.join(SPECS, "cable_planar.yaml"), "--x0", "1,a", cwd=d)
            self.assertEqual(p.returncode, 2)
            self.assertIn("--x0: 'a' is not a number", p.stderr)

    # Issue 13, item 4: every shipped spec whose equilibrium is assigned reports its region of
    # attraction estimate; the others say why there is no law (and so no region).
    def test_region_on_every_shipped_spec_with_an_equilibrium(self):
        import yaml
        assigned = []
        for spec in shipped():
            with open(spec) as fh:
                if "equilibrium" not in (yaml.safe_load(fh).get("design") or {}):
                    continue
            j = json.loads(run("solve", spec, "--format", "json").stdout)
            eq = j.get("equilibrium")
            if eq is None or not eq["assignable"]:
                self.assertNotIn("region", eq or {}, spec)
                continue
            assigned.append(os.path.basename(spec))
            r = eq["region"]
            self.assertTrue(r["estimated"], (spec, r))
            self.assertGreater(r["level"], 0, spec)
            self.assertLessEqual(r["level"], r["limit_level"], spec)
            self.assertEqual(sorted(r["box"]), sorted(r["boundary_point"]), spec)
            self.assertLessEqual(set(eq["x"]), set(r["box"]), spec)  # mechanical: q and p
            for name, (lo, hi) in r["box"].items():
                self.assertLessEqual(lo, r["boundary_point"][name], (spec, name))
                self.assertLessEqual(r["boundary_point"][name], hi, (spec, name))
            text = run("solve", spec).stdout
            self.assertIn("region of attraction (estimate): H_d <= H_d(x*) + ", text)
        self.assertGreaterEqual(len(assigned), 4, assigned)

    # simulate --from-region starts on the estimate's boundary (H_d(x0) = H_d(x*) + c) and
    # converges where the default start does; cable_spatial keeps its undamped z oscillation
    # (README), but H_d still decreases from the boundary.
    def test_simulate_from_the_region_boundary(self):
        for name, converges in (("cable_planar", True), ("mems_switch", True), ("cable_spatial", False)):
            spec = os.path.join(SPECS, name + ".yaml")
            with tempfile.TemporaryDirectory() as d:
                p = run("simulate", spec, "--from-region", "--format", "json", cwd=d)
                self.assertEqual(p.returncode, 0 if converges else 1, (name, p.stderr))
                j = json.loads(p.stdout)
                sim, r = j["simulation"], j["equilibrium"]["region"]
                self.assertEqual(sim["start"], "region_boundary")
                self.assertEqual(sorted(sim["x0"]), sorted(r["boundary_point"].values()))
                self.assertTrue(sim["H_d_decreasing"], name)
                self.assertIs(sim["converged"], converges, name)
                p = run("simulate", spec, "--from-region", "--t-end", "1", cwd=d)
                self.assertIn("start: on the boundary of the region-of-attraction estimate", p.stdout)
                self.assertIn("from the boundary of the region estimate",
                              open(os.path.join(d, name + "_sim.svg")).read())

    def test_simulate_from_region_with_x0_is_a_usage_error(self):
        with tempfile.TemporaryDirectory() as d:
            p = run("simulate", os.path.join(SPECS, "cable_planar.yaml"), "--from-region", "--x0",
                    "1,2,3,4,5,6", cwd=d)
            self.assertEqual(p.returncode, 2)
            self.assertEqual(p.stderr, "idapbc: error[usage]: --x0 excludes --from-region; see "
                                       "'idapbc --help'\n")
            self.assertEqual(os.listdir(d), [])
            # no law, no region: the reason why there is no law
            p = run("simulate", os.path.join(SPECS, "maglev.yaml"), "--from-region", cwd=d)
            self.assertEqual(p.returncode, 1)
            self.assertIn("error[no_controller]: nothing to simulate: ", p.stderr)

    @unittest.skipIf("ASAN_OPTIONS" in os.environ, "the limit is off under AddressSanitizer")
    def test_memory_limit_is_a_clear_error(self):
        # 8 MiB: less address space than the executable maps (the limit caps the address space).
        p = run("solve", os.path.join(SPECS, "mems_switch.yaml"), "--memory-limit", "8")
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertEqual(p.stdout, "")
        self.assertRegex(p.stderr, r"mems_switch.yaml: error\[memory\]: the memory limit of 8 MiB "
                                   r"was reached; nothing is reported that was not verified\n$")
        # Under a limit that leaves a second malloc arena no room, the region's thread shares the
        # main one: no mmap per allocation (71 000 page faults on furuta, 16 times slower).
        import resource
        before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_minflt
        p = run("solve", os.path.join(SPECS, "furuta.yaml"), "--memory-limit", "64")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertLess(resource.getrusage(resource.RUSAGE_CHILDREN).ru_minflt - before, 5000)
        # Where a thread's stack no longer fits, the region is sampled in place: the same answer.
        p = run("solve", os.path.join(SPECS, "mems_switch.yaml"), "--memory-limit", "16", "--format", "json")
        self.assertEqual(p.returncode, 0, p.stderr)
        q = run("solve", os.path.join(SPECS, "mems_switch.yaml"), "--format", "json")
        strip = lambda j: {k: v for k, v in json.loads(j).items() if k != "timing_ms"}
        self.assertEqual(strip(p.stdout), strip(q.stdout))
        p = run("solve", os.path.join(SPECS, "mems_switch.yaml"), "--memory-limit", "2048")
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_code_needs_an_assigned_equilibrium(self):
        for fmt in ("c", "python", "matlab"):
            p = run("solve", os.path.join(SPECS, "maglev.yaml"), "--format", fmt)
            self.assertEqual(p.returncode, 1)
            self.assertEqual(p.stdout, "")
            self.assertIn("error[no_controller]: no controller to emit: no Phi makes x* a strict "
                          "minimum", p.stderr)


    # Issue 12: no certificate, no code and no simulation; exit 1 from solve.
    def test_no_code_or_simulation_without_a_certificate(self):
        specs = trust_specs(False)
        self.assertGreaterEqual(len(specs), 4)
        for spec in specs:
            p = run("solve", spec, "--format", "json")
            self.assertEqual(p.returncode, 1, spec)
            self.assertIs(json.loads(p.stdout)["equilibrium"]["assignable"], False, spec)
            for fmt in ("c", "python", "matlab"):
                p = run("solve", spec, "--format", fmt)
                self.assertEqual(p.returncode, 1, spec)
                self.assertEqual(p.stdout, "", spec)
                self.assertIn("error[no_controller]: no controller to emit: ", p.stderr)
            with tempfile.TemporaryDirectory() as d:
                p = run("simulate", spec, "--t-end", "1", cwd=d)
                self.assertEqual(p.returncode, 1, spec)
                self.assertIn("error[no_controller]: nothing to simulate: ", p.stderr)
                self.assertEqual(os.listdir(d), [], spec)

    def test_certified_designs_emit_code(self):
        for spec in trust_specs(True):
            p = run("solve", spec, "--format", "c")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("_u(const double *x, const double *p, double *u)", p.stdout)

    # Exit 0 only when solved and, where the spec gives x*, assigned (SPEC.md).
    def test_exit_status_follows_the_certificate(self):
        p = run("solve", os.path.join(SPECS, "maglev.yaml"), "--format", "json")
        j = json.loads(p.stdout)
        self.assertEqual(j["status"], "solved")
        self.assertIs(j["equilibrium"]["assignable"], False)
        self.assertEqual(p.returncode, 1)
        self.assertEqual(run("solve", os.path.join(SPECS, "mems_switch.yaml")).returncode, 0)
        # without the controller stage the solution alone decides
        p = run("solve", os.path.join(SPECS, "maglev.yaml"), "--emit", "solution")
        self.assertEqual(p.returncode, 0, p.stderr)

    # A time limit in any stage: exit 3, the stage named, what was found before it kept.
    def test_time_limit_in_each_stage(self):
        cases = [("pendubot.yaml", "kinetic", "kinetic-energy matching"),
                 ("pendubot_pe.yaml", "solve", "solution"),
                 ("pendubot.yaml", "solve", "solution"),
                 ("mems_switch.yaml", "solve", "solution"),
                 ("mems_switch.yaml", "controller", "controller"),
                 ("pendubot.yaml", "controller", "controller")]
        for spec, stage, name in cases:
            p = run("solve", os.path.join(SPECS, spec), "--format", "json", "--expire-at", stage)
            self.assertEqual(p.returncode, 3, (spec, stage, p.stderr))
            j = json.loads(p.stdout)
            self.assertEqual(j["time_limit_reached"], name, (spec, stage))
            self.assertIn(f"error[timeout]: the time limit of 60 s was reached in the {name} stage",
                          p.stderr)
            self.assertTrue(j["pdes"], (spec, stage))  # the derived PDEs are kept
            if (spec, stage) == ("pendubot.yaml", "solve"):
                self.assertEqual(j["kinetic"]["status"], "solved")  # the stage before is kept
                self.assertTrue(j["kinetic"]["verified"])
            if stage == "kinetic":
                self.assertTrue(j["kinetic"]["conditions"])  # so are the KE conditions
                self.assertEqual(j["kinetic"]["status"], "unsolved")
            if stage == "controller":
                self.assertEqual(j["status"], "solved")  # and the verified solution
                self.assertTrue(all(s["verified"] for s in j["solutions"]))
                self.assertNotIn("controller", j)
        # a real limit, not an injected one: a time limit, never "no first integral"
        p = run("solve", os.path.join(SPECS, "pendubot.yaml"), "--timeout", "0.005")
        self.assertEqual(p.returncode, 3, p.stdout)
        self.assertIn("time limit", p.stdout)
        self.assertNotIn("no first integral", p.stdout)

    # The watchdog (one second past --timeout) is a timer signal: when it fires, the process
    # writes "time limit reached" and exits 3 at once, whatever it is computing. Fired early
    # here by sending the signal; a run that ends first disarms it.
    def test_watchdog_ends_the_process_with_exit_3(self):
        import signal
        p = subprocess.Popen([BIN, "solve", os.path.join(SPECS, "furuta.yaml"), "--format", "json"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

        def catches_alarm():  # the handler installed (Linux: SigCgt in /proc/PID/status)
            try:
                with open(f"/proc/{p.pid}/status") as fh:
                    caught = next(int(l.split()[1], 16) for l in fh if l.startswith("SigCgt:"))
                return bool(caught & (1 << (signal.SIGALRM - 1)))
            except (OSError, StopIteration):
                return False
        deadline = time.monotonic() + 30
        while not catches_alarm() and p.poll() is None and time.monotonic() < deadline:
            time.sleep(0.001)
        p.send_signal(signal.SIGALRM)
        out, err = p.communicate(timeout=60)
        self.assertEqual(p.returncode, 3, err)
        self.assertEqual(json.loads(out), {"status": "unsolved", "reason": "time limit reached", "timed_out": True})
        self.assertIn("error[timeout]: the time limit of 60 s was reached", err)
        # No watchdog without a limit: the signal's default action ends the process.
        p = subprocess.Popen([BIN, "solve", os.path.join(SPECS, "furuta.yaml"), "--timeout", "0"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(0.02)
        p.send_signal(signal.SIGALRM)
        out, _ = p.communicate(timeout=60)
        self.assertEqual(p.returncode, -signal.SIGALRM)
        self.assertEqual(out, "")

    # Issue 16: the executable's code is mapped whole before main (MADV_POPULATE_READ), not page
    # by page as it is first run: read while idapbc waits for its spec on standard input.
    @unittest.skipIf("ASAN_OPTIONS" in os.environ, "not under AddressSanitizer")
    def test_code_is_mapped_at_start(self):
        p = subprocess.Popen([BIN, "solve", "-"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
        try:
            def waits_for_input():
                try:
                    with open(f"/proc/{p.pid}/syscall") as fh:
                        return fh.read().split()[0] == "0"  # read(2), on standard input
                except (OSError, IndexError):
                    return False
            deadline = time.monotonic() + 30
            while not waits_for_input() and p.poll() is None and time.monotonic() < deadline:
                time.sleep(0.001)
            self.assertTrue(waits_for_input())
            code = {}  # the executable's mapping with execute permission: Size and Rss (kB)
            with open(f"/proc/{p.pid}/smaps") as fh:
                inside = False
                for line in fh:
                    fields = line.split()
                    if "-" in fields[0] and len(fields) >= 5 and ":" in fields[3]:  # a mapping's head
                        inside = fields[1].startswith("r-x") and len(fields) == 6 and \
                            os.path.realpath(fields[5]) == os.path.realpath(BIN)
                    elif inside and fields[0] in ("Size:", "Rss:"):
                        code[fields[0]] = int(fields[1])
            self.assertGreater(code.get("Size:", 0), 1000)
            self.assertEqual(code.get("Rss:"), code["Size:"])
        finally:
            p.communicate("", timeout=60)

    # Issue 16: the invariants found before a time limit are kept (partial, verified), not lost.
    # sum x_(i+1)^2 u_i + u_n = 0 (n = 8): its last pairs close at once, the rest takes seconds.
    def test_time_limit_keeps_the_invariants_found(self):
        n = 8
        coeffs = ", ".join(f'"x{i + 1}^2"' for i in range(1, n)) + ', "1"'
        spec = ("name: chain\npde:\n  variables: [%s]\n  equations:\n    - coefficients: [%s]\n"
                "      rhs: \"0\"\n" % (", ".join(f"x{i}" for i in range(1, n + 1)), coeffs))
        p = run("solve", "-", "--format", "json", "--timeout", "0.3", stdin=spec)
        self.assertEqual(p.returncode, 3, p.stderr)
        j = json.loads(p.stdout)
        self.assertEqual(j["time_limit_reached"], "solution")
        s = j["solutions"][0]
        self.assertEqual(s["status"], "partial", s.get("reason"))
        self.assertTrue(s["verified"])
        self.assertGreaterEqual(len(s["invariants"]), 1)
        self.assertLess(len(s["invariants"]), n - 1)
        self.assertIn("time limit reached", s["reason"])

    # A parameter named like an internal symbol (xi1, C) changes nothing but names.
    def test_parameter_names_never_collide_with_internal_ones(self):
        import yaml
        with open(os.path.join(SPECS, "mems_switch.yaml")) as fh:
            text = fh.read()
        spec = yaml.safe_load(text)
        victim = sorted(spec["parameters"])[0]
        base = json.loads(run("solve", os.path.join(SPECS, "mems_switch.yaml"), "--format",
                              "json").stdout)
        with tempfile.TemporaryDirectory() as d:
            for new in ("xi1", "C"):
                import re
                renamed = re.sub(rf"\b{victim}\b", new, text)
                path = os.path.join(d, "renamed.yaml")
                with open(path, "w") as fh:
                    fh.write(renamed)
                p = run("solve", path, "--format", "json")
                j = json.loads(p.stdout)
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertEqual(j["status"], base["status"])
                self.assertEqual(j["equilibrium"]["assignable"], base["equilibrium"]["assignable"])
                for a, b in zip(j["equilibrium"]["hessian_eigenvalues"],
                                base["equilibrium"]["hessian_eigenvalues"]):
                    self.assertAlmostEqual(a, b, delta=1e-9 * max(1, abs(b)))
                names = {i["name"] for i in j["equilibrium"]["invariants_at_x"]}
                declared = set(yaml.safe_load(renamed)["parameters"]) | set(spec["states"])
                self.assertFalse(names & declared, names)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--idapbc", required=True)
    ap.add_argument("--specs", required=True)
    ap.add_argument("--trust", required=True)
    a, rest = ap.parse_known_args()
    BIN, SPECS, TRUST = os.path.abspath(a.idapbc), os.path.abspath(a.specs), os.path.abspath(a.trust)
    unittest.main(argv=[sys.argv[0], *rest])
