#!/usr/bin/env python3
"""SymPy check of the KNOWN ANSWERS written in the headers of tests/golden/unseen4/*.yaml.

This script never runs the solver. It reads each spec, derives the PDEs itself (for the PCH
kind from g_perp (J_d - R_d) grad H_a = g_perp ((J - R) - (J_d - R_d)) grad H, for the
mechanical kind from G_perp (grad V - M_d M^-1 grad V_d) = 0 plus the kinetic-energy
condition with J_2 = 0), and checks by substitution:

* every invariant is annihilated by every homogeneous operator (for quasi-linear equations
  the operator includes R d/du);
* the particular solution satisfies every equation;
* the invariants are functionally independent (numerical Jacobian rank), and their number
  equals n - rank(Lie closure) (brackets computed symbolically, ranks numerically);
* incompatible systems: the closure of the augmented fields X_a + f_a d/du has a larger rank
  than the closure of the X_a; the stated obstruction is re-derived;
* the stated equilibrium claims (gradient condition and the Hessian restricted to the kernel
  of the invariants' Jacobian) at the spec's parameter values.

Optional: --idapbc BIN compares the PDEs with `BIN solve SPEC --emit pdes --format json`
(derivation only: same row space at random points, and the known answers substituted into
the tool's rows). Nothing else of the tool is used.

Usage: python3 verify_known_answers.py [--idapbc BIN] [SPEC.yaml ...]
"""
import json
import random
import subprocess
import sys
from pathlib import Path

import mpmath as mpm
import sympy as sp
import yaml
from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations

HERE = Path(__file__).resolve().parent
mpm.mp.dps = 50
FUNCS = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "exp": sp.exp, "log": sp.log,
         "sqrt": sp.sqrt, "atan": sp.atan, "Pi": sp.pi}

# ---------------------------------------------------------------------------------------
# Known answers (the same as in the YAML headers). Expressions in the spec's names.
#   inv: invariants; part: particular solution (None for implicit/quasi-linear answers);
#   quasi: invariants live in (variables, unknown); incompatible: expected obstruction;
#   assignable: True/False claim at the spec's equilibrium (None: not claimed).
# ---------------------------------------------------------------------------------------
KNOWN = {
    "bernoulli_characteristic": dict(inv=["x^2/y^2 + x^4/2"], part="x^2/2"),
    "sneddon_tan_forcing": dict(inv=["y - 3*x"], part="-tan(y - 3*x)/5",
                                 quasi_inv=["y - 3*x", "(5*u + tan(y - 3*x))*exp(-5*x)"]),
    "trig_product_linear_u": dict(inv=["cos(x)*sin(y)"], part="(x/2 + sin(2*x)/4)/cos(x)",
                                  quasi_inv=["cos(x)*sin(y)", "u*cos(x) - x/2 - sin(2*x)/4"]),
    "lagrange_quadric": dict(quasi=True, inv=["x^2 + y^2 + z^2", "y^2 - 2*y*z - z^2"]),
    "lagrange_skew_multipliers": dict(quasi=True, inv=["x^2 + y^2 - z^2", "x*y + z"]),
    "kinematic_car": dict(inv=["ph", "x - L*sin(th)/tan(ph)", "y + L*cos(th)/tan(ph)"],
                          part="L*th/tan(ph)"),
    "resonant_oscillators_1_2": dict(inv=["q1^2 + p1^2", "p2^2 + 4*q2^2",
                                          "2*q2*(q1^2 - p1^2) + 2*q1*p1*p2"], part="0",
                                     dependent=["p2*(p1^2 - q1^2) + 4*q1*p1*q2"]),
    "drag_projectile_steady": dict(inv=["x + vx/k", "y + vy/k", "vy/vx", "(vz + g/k)/vx",
                                        "z + vz/k - g*log(vx)/k^2"], part="-log(vx)/k",
                                   positive_vars=["vx"]),
    "quasi_u_log_u": dict(quasi=True, inv=["y/x", "log(u)/x"], positive_vars=["u"]),
    "quasi_forced_burgers": dict(quasi=True, inv=["x^2 - u^2", "(x + u)*exp(-t)"]),
    "quasi_log_drift": dict(quasi=True, inv=["y/x", "u", "z - u*log(x)"], positive_vars=["x"]),
    "system_projective_line": dict(inv=["(x1 - x3)*(x2 - x4)/((x1 - x4)*(x2 - x3))"],
                                   part="log(x1 - x2) + log(x3 - x4)"),
    "system_rotation_closure": dict(inv=["x^2 + y^2 + z^2"], part="t + z"),
    "system_unicycle_incompatible": dict(incompatible="sin(th)"),
    "exp_param_linear_u": dict(inv=["y*exp(-a*exp(lam*x)/lam - b*x)"],
                               part="exp(lam*x)/(lam - c)"),
    "atan_addition": dict(inv=["(x - y)/(1 + x*y)", "(y - z)/(1 + y*z)"], part="atan(x)"),
    "consecutive_reactions": dict(inv=["a*exp(k1*t)", "a + b + c",
                                       "(b - k1*a/(k2 - k1))*exp(k2*t)"], part="-(a + b)/k2"),
    "tank_cascade": dict(inv=["x1 + x2 + x3 + x4", "x1*exp(k*t)", "x2/x1 - k*t",
                              "x3/x1 - (x2/x1)^2/2"], part="-(x1 + x2)/k",
                         positive_vars=["x1"]),
    # PCH
    "smib_flux_decay": dict(inv=["E - j*M*delta"],
                            part="-j*a*M*delta*E + j^2*a*M^2*delta^2/2 + j*b*M*sin(delta)",
                            assignable=True),
    "spacecraft_two_torques": dict(inv=["sg2*p1^2 + sg1*p2^2", "p3"],
                                   part="(1 - sg1)/sg1*p1^2/(2*I1) + (1 - sg2)/sg2*p2^2/(2*I2)",
                                   assignable=True),
    "flexible_drive_train": dict(inv=["(b1 + b2)*lam/(K + kap) + b2*phi + p1 + p2"],
                                 part="-kap*lam^2/(2*L*(K + kap))", assignable=True),
    "stepper_motor": dict(inv=["psia + bet*cos(N*th)/N", "psib + bet*sin(N*th)/N"],
                          part="bet*(psia*cos(N*th) + psib*sin(N*th))/(L*N) + bet^2/(L*N^2)",
                          assignable=True),
    "motor_driven_link": dict(inv=["lam + K*q + kap*sin(q)"],
                              part="(kap/L)*(lam*sin(q) - K*cos(q) + kap*sin(q)^2/2)",
                              assignable=True),
    "cstr_dimerization": dict(inv=["cB + (2*D/k)*log(j + k*cA/2)"],
                              part="cA^2/2 - 4*j*cA/k + (8*j^2/k^2)*log(k*cA + 2*j)",
                              assignable=True, positive_vars=["cA"]),
    "magnetic_bearing": dict(inv=["l1*exp(bet*x)", "l2*exp(-bet*x)"],
                             part="-l1^2*(g0 - x)/(2*k0) - l2^2*(g0 + x)/(2*k0)"
                                  " + (l1^2 + l2^2)/(4*bet*k0)", assignable=True),
    "dc_fan_drive": dict(inv=["lam + (K + kap)*(Jm/cd)*log(p)"],
                         part="-kap*lam^2/(2*L*(K + kap))", assignable=True,
                         positive_vars=["p"]),
    # mechanical (particular = V_d)
    "pvtol_pe": dict(inv=["x + sin(th)/eps", "y - cos(th)/eps"], part="m*g*y", assignable=False),
    "moored_vessel_pe": dict(inv=["psi", "x*cos(psi) + y*sin(psi)"], part="km*(x^2 + y^2)/2",
                             assignable=True),
    "rp_arm_diag_md": dict(inv=["r"], part="(I0 + m*r^2)*(m*r + m0*l0)*g*cos(th)/a1",
                           assignable=False),
    "elastic_acrobot_const_md": dict(
        inv=["q1 - (c2*q2 - c3*sin(q2))/(c1 - c2)"],
        part="ks/(a*(c1 - c2)^2)*((c1 - c2)*XI*(c1*c2*q2 - c3^2*(q2/2 + sin(2*q2)/4))"
             " + c2*(c1*c2*q2^2/2 - c3^2*(q2^2/4 + q2*sin(2*q2)/4 + cos(2*q2)/8 - 1/8))"
             " - c3*(c1*c2*(1 - cos(q2)) - c3^2*(1 - cos(q2)^3)/3))",
        subst={"XI": "q1 - (c2*q2 - c3*sin(q2))/(c1 - c2)"}, assignable=True),
}


class Spec:
    def __init__(self, path):
        self.path = Path(path)
        self.d = yaml.safe_load(self.path.read_text())
        self.name = self.d["name"]
        self.params = self.d.get("parameters") or {}
        self.syms = {}
        for p in self.params:
            self.syms[p] = sp.Symbol(p, real=True)
        if "pde" in self.d:
            self.kind = "pde"
            pde = self.d["pde"]
            self.vars = [sp.Symbol(v, real=True) for v in pde["variables"]]
            self.uname = pde.get("unknown", "u")
        elif "mechanical" in self.d:
            self.kind = "mech"
            self.vars = [sp.Symbol(v, real=True) for v in self.d["mechanical"]["q"]]
            self.uname = "V_d"
        else:
            self.kind = "pch"
            self.vars = [sp.Symbol(v, real=True) for v in self.d["states"]]
            self.uname = "H_a"
        for v in self.vars:
            self.syms[v.name] = v
        self.u = sp.Symbol(self.uname, real=True)
        self.syms[self.uname] = self.u
        for k, e in (self.d.get("let") or {}).items():
            self.syms[k] = self.parse(e)

    def parse(self, e):
        if isinstance(e, (int, float)):
            return sp.nsimplify(e)
        loc = dict(FUNCS)
        loc.update(self.syms)
        return parse_expr(str(e), local_dict=loc, global_dict={"Integer": sp.Integer,
                          "Float": sp.Float, "Rational": sp.Rational, "Symbol": sp.Symbol},
                          transformations=standard_transformations + (convert_xor,))

    def mat(self, m):
        return sp.Matrix([[self.parse(c) for c in row] for row in m])

    def values(self):
        return {self.syms[k]: sp.nsimplify(v) for k, v in self.params.items() if v is not None}

    def equations(self):
        """List of (coefficients, rhs) rows as SymPy expressions; may contain u."""
        if self.kind == "pde":
            return [([self.parse(c) for c in eq["coefficients"]], self.parse(eq.get("rhs", 0)))
                    for eq in self.d["pde"]["equations"]]
        if self.kind == "pch":
            x = self.vars
            H = self.parse(self.d["H"])
            J, R, g = self.mat(self.d["J"]), self.mat(self.d["R"]), self.mat(self.d["g"])
            des = self.d["design"]
            Jd = self.mat(des["J_d"])
            Rd = self.mat(des["R_d"]) if "R_d" in des else R
            gp = left_annihilator(g)
            gradH = sp.Matrix([sp.diff(H, v) for v in x])
            A = gp * (Jd - Rd)
            b = gp * ((J - R) - (Jd - Rd)) * gradH
            self.H = H
            return [([sp.simplify(A[i, j]) for j in range(len(x))], sp.simplify(b[i]))
                    for i in range(A.rows)]
        # mechanical
        q = self.vars
        me = self.d["mechanical"]
        M = self.mat(me["M"])
        V = self.parse(me["V"])
        G = self.mat(me["G"])
        Md = self.mat(self.d["design"]["M_d"]) if "M_d" in self.d.get("design", {}) else M
        Gp = left_annihilator(G)
        Mi = sp.simplify(M.inv())
        Mdi = sp.simplify(Md.inv())
        n = len(q)
        p = sp.Matrix(sp.symbols("pp1:%d" % (n + 1), real=True))
        ke = (sp.Matrix([sp.diff((p.T * Mi * p)[0], v) for v in q])
              - Md * Mi * sp.Matrix([sp.diff((p.T * Mdi * p)[0], v) for v in q]))
        self.ke_residual = sp.simplify(Gp * ke)  # with J_2 = 0
        A = sp.simplify(Gp * Md * Mi)
        b = sp.simplify(Gp * sp.Matrix([sp.diff(V, v) for v in q]))
        self.V = V
        return [([A[i, j] for j in range(n)], b[i]) for i in range(A.rows)]


def left_annihilator(g):
    ns = (g.T).nullspace()
    rows = []
    for v in ns:
        rows.append(sp.simplify(v.T))
    return sp.Matrix.vstack(*rows)


def apply(field, vs, f):
    return sum(c * sp.diff(f, v) for c, v in zip(field, vs))


def bracket(X, Y, vs):
    return [sp.simplify(apply(X, vs, Y[i]) - apply(Y, vs, X[i])) for i in range(len(vs))]


def num_rank(rows, pts, tol=1e-30):
    best = 0
    for pt in pts:
        try:
            m = mpm.matrix([[mpm.mpf(sp.N(sp.sympify(c).subs(pt), 40)) for c in r] for r in rows])
        except TypeError:  # a pole at this point
            continue
        if m.rows == 0:
            continue
        s = mpm.svd_r(m, compute_uv=False)
        smax = max(abs(s[i]) for i in range(len(s)))
        best = max(best, sum(1 for i in range(len(s)) if abs(s[i]) > tol * max(1, smax)))
    return best


def closure(fields, vs, pts, max_iter=4):
    fields = [list(f) for f in fields]
    r = num_rank(fields, pts)
    for _ in range(max_iter):
        new = []
        for i in range(len(fields)):
            for j in range(i + 1, len(fields)):
                b = bracket(fields[i], fields[j], vs)
                if any(c != 0 for c in b):
                    new.append(b)
        grown = False
        for b in new:
            r2 = num_rank(fields + [b], pts)
            if r2 > r:
                fields.append(b)
                r = r2
                grown = True
        if not grown or r == len(vs):
            break
    return fields, r


def zero(e, pts):
    e = sp.sympify(e)
    try:
        s = sp.simplify(e)
        if s == 0:
            return True
    except Exception:
        pass
    tried = 0
    for pt in pts:
        v = sp.N(e.subs(pt), 30)
        if not v.is_finite:
            continue
        tried += 1
        if abs(v) > 1e-20:
            return False
    return tried > 0


def restricted_hessian(H0, inv, xs, xstar, vals):
    pt = {v: sp.sympify(xstar[v]).subs(vals) for v in xs}
    n = len(xs)
    Jx = mpm.matrix([[sp.N(sp.diff(f, v).subs(vals).subs(pt), 40) for v in xs] for f in inv])
    gr = mpm.matrix([sp.N(sp.diff(H0, v).subs(vals).subs(pt), 40) for v in xs])
    U, S, V = mpm.svd_r(Jx.T, full_matrices=True)
    k = min(Jx.rows, n)
    smax = max([abs(S[i]) for i in range(k)] + [1])
    rank = sum(1 for i in range(k) if abs(S[i]) > 1e-25 * smax)
    a = mpm.zeros(len(inv), 1)
    if rank:
        c = U[:, :rank].T * (-gr)
        y = mpm.matrix([c[i] / S[i] for i in range(rank)])
        a = V[:rank, :].T * y
    resid = mpm.norm(Jx.T * a + gr)
    F = H0 + sum(sp.Float(mpm.nstr(a[i], 35), 35) * inv[i] for i in range(len(inv)))
    Hs = mpm.matrix([[sp.N(sp.diff(F, u, v).subs(vals).subs(pt), 40) for v in xs] for u in xs])
    if rank == n:
        return float(resid), []
    Kb = U[:, rank:]
    Hr = Kb.T * Hs * Kb
    ev = mpm.eigsy(Hr)[0]
    return float(resid), [float(ev[i]) for i in range(Hr.rows)]


def tool_pdes(binpath, spec_path):
    out = subprocess.run([binpath, "solve", str(spec_path), "--emit", "pdes", "--format", "json"],
                         capture_output=True, text=True, timeout=120)
    if out.returncode != 0:
        return None, out.stderr.strip() or out.stdout.strip()
    return json.loads(out.stdout), None


def compare_with_tool(S, path, binpath, eqs, pts, msgs):
    """Same row space as `idapbc solve SPEC --emit pdes` (derivation only)."""
    if not binpath:
        return True
    vs = S.vars
    js, err = tool_pdes(binpath, path)
    if js is None:
        msgs.append("tool rejected the spec: %s" % err)
        return False
    trows = []
    for pd in js["pdes"]:
        assert [str(v) for v in vs] == pd["variables"], pd["variables"]
        trows.append(([S.parse(c) for c in pd["coefficients"]], S.parse(pd["rhs"])))
    mine = [c + [b] for c, b in eqs]
    theirs = [c + [b] for c, b in trows]
    rm, rt, rb = num_rank(mine, pts), num_rank(theirs, pts), num_rank(mine + theirs, pts)
    same = rm == rt == rb
    msgs.append("tool --emit pdes: %d rows, same row space as the SymPy derivation: %s"
                % (len(trows), same))
    return same


def check(path, binpath=None):
    S = Spec(path)
    K = KNOWN[S.name]
    msgs = []
    ok = True
    vs = S.vars
    u = S.u
    eqs = S.equations()
    pos = set(K.get("positive_vars", []))
    vals = S.values()
    rnd = random.Random(7)
    pts = []
    for t in range(6):
        pt = {}
        for s in list(vs) + [u] + list(vals.keys()):
            x = sp.Rational(rnd.randint(300, 1900), 1000)
            if s.name not in pos and s not in vals and rnd.random() < 0.35:
                x = -x
            pt[s] = x
        pts.append(pt)
    quasi = K.get("quasi", False)

    subst = {k: S.parse(v) for k, v in K.get("subst", {}).items()}

    def P(e):
        ex = S.parse(e)
        for k, v in subst.items():
            ex = ex.subs(sp.Symbol(k), v)
        return ex

    if S.kind == "mech":
        if not all(zero(c, pts) for c in S.ke_residual):
            msgs.append("KE matching with J_2 = 0 FAILS: %s" % S.ke_residual)
            ok = False
        else:
            msgs.append("KE matching holds with J_2 = 0")

    if "incompatible" in K:
        fields = [r[0] for r in eqs]
        aug = [r[0] + [r[1]] for r in eqs]
        _, r0 = closure(fields, vs, pts)
        _, r1 = closure(aug, vs + [u], pts)
        msgs.append("closure rank %d, augmented %d" % (r0, r1))
        if not r1 > r0:
            ok = False
            msgs.append("NOT incompatible by the closure test")
        # the stated obstruction (unicycle): X1 u would be f1 - 2 sin(th)
        if S.name == "system_unicycle_incompatible":
            x, y, th = vs
            f1, f2 = eqs[0][1], eqs[1][1]
            X1 = lambda f: apply(eqs[0][0], vs, f)
            X2 = lambda f: apply(eqs[1][0], vs, f)
            Yf = [-sp.sin(th), sp.cos(th), 0]
            Y = lambda f: apply(Yf, vs, f)
            assert all(sp.simplify(X2(X1(v)) - X1(X2(v)) - Y(v)) == 0 for v in vs)
            Yu = X2(f1) - X1(f2)
            X1u = sp.simplify(-(X2(Yu) - Y(f2)))  # [X2, Y] = -X1
            obst = sp.simplify(X1u - f1)
            msgs.append("obstruction X1 u - f1 = %s" % obst)
            if sp.simplify(obst / P(K["incompatible"])).free_symbols:
                ok = False
                msgs.append("obstruction not proportional to %s" % K["incompatible"])
        ok = compare_with_tool(S, path, binpath, eqs, pts, msgs) and ok
        return S, ok, msgs, eqs

    inv = [P(e) for e in K["inv"]]
    # invariants
    if quasi:
        fields = [r[0] + [r[1]] for r in eqs]
        allv = vs + [u]
    else:
        fields = [r[0] for r in eqs]
        allv = vs
    for f in inv:
        for fl in fields:
            if not zero(apply(fl, allv, f), pts):
                ok = False
                msgs.append("invariant %s NOT annihilated" % f)
    for f in [P(e) for e in K.get("dependent", [])]:
        for fl in fields:
            if not zero(apply(fl, allv, f), pts):
                ok = False
                msgs.append("dependent invariant %s NOT annihilated" % f)
    # particular
    if K.get("part") is not None:
        up = P(K["part"])
        for c, rhs in eqs:
            res = apply(c, vs, up) - rhs.subs(u, up)
            if not zero(res, pts):
                ok = False
                msgs.append("particular NOT a solution: residual %s" % sp.simplify(res))
    # quasi-linear reading of a linear-in-u equation
    if "quasi_inv" in K:
        qf = [r[0] + [r[1]] for r in eqs]
        for f in [P(e) for e in K["quasi_inv"]]:
            for fl in qf:
                if not zero(apply(fl, vs + [u], f), pts):
                    ok = False
                    msgs.append("quasi-linear integral %s NOT annihilated" % f)
        qr = num_rank([[sp.diff(f, v) for v in vs + [u]] for f in [P(e) for e in K["quasi_inv"]]], pts)
        msgs.append("quasi-linear reading: %d independent integrals" % qr)
    # independence and count
    jac = [[sp.diff(f, v) for v in allv] for f in inv]
    r = num_rank(jac, pts)
    if r != len(inv):
        ok = False
        msgs.append("invariants dependent: rank %d of %d" % (r, len(inv)))
    _, rc = closure(fields, allv, pts)
    expected = len(allv) - rc
    msgs.append("%d invariants; n - rank(closure) = %d - %d = %d" % (len(inv), len(allv), rc, expected))
    if expected != len(inv):
        ok = False
        msgs.append("COUNT MISMATCH")
    # equilibrium claim
    if K.get("assignable") is not None:
        des = S.d["design"]
        xstar = {v: S.parse(des["equilibrium"][v.name]) for v in vs}
        H0 = (S.H + P(K["part"])) if S.kind == "pch" else P(K["part"])
        resid, ev = restricted_hessian(H0, inv, vs, xstar, vals)
        claim = resid < 1e-12 and all(e > 1e-9 for e in ev)
        if S.kind == "mech":
            Md = S.mat(des["M_d"]) if "M_d" in des else S.mat(S.d["mechanical"]["M"])
            pt = {v: xstar[v].subs(vals) for v in vs}
            mev = [sp.N(e) for e in Md.subs(vals).subs(pt).eigenvals()]
            claim = claim and all(e > 0 for e in mev)
        msgs.append("equilibrium: grad residual %.1e, restricted Hessian eigenvalues %s -> %s"
                    % (resid, ["%.4g" % e for e in ev], "assignable" if claim else "not assignable"))
        if claim != K["assignable"]:
            ok = False
            msgs.append("ASSIGNABILITY CLAIM WRONG")

    ok = compare_with_tool(S, path, binpath, eqs, pts, msgs) and ok
    return S, ok, msgs, eqs


def main(argv):
    binpath = None
    if "--idapbc" in argv:
        i = argv.index("--idapbc")
        binpath = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    paths = argv or sorted(str(p) for p in HERE.glob("*.yaml"))
    bad = 0
    for p in paths:
        S, ok, msgs, eqs = check(p, binpath)
        print("%-32s %s" % (S.name, "OK" if ok else "FAIL"))
        for c, b in eqs:
            print("    PDE: %s = %s" % (" + ".join("(%s)*d%s" % (sp.simplify(ci), v) for ci, v in zip(c, S.vars) if ci != 0), sp.simplify(b)))
        for m in msgs:
            print("    " + m)
        bad += not ok
    print("%d specs, %d failed" % (len(paths), bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
