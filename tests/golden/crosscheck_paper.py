#!/usr/bin/env python3
"""Cross-check of the shipped specs against the paper (Sec. IV) and ERRATA.md, with SymPy.

For every spec the matching PDEs are derived independently (check_pdes.Spec) and the claims
of ERRATA.md are verified by substitution.  Prints one line per claim; exit 1 if any fails.
Run: python3 tests/golden/crosscheck_paper.py   (from anywhere)
"""

import os
import sys

import sympy as sp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_pdes  # noqa: E402

SPECS = os.path.join(os.path.dirname(os.path.dirname(HERE)), "specs")
FAILED = []


def spec(name, subst=None):
    return check_pdes.Spec(os.path.join(SPECS, name + ".yaml"), subst)


def residuals(s, u):
    """Residuals sum_i P_i du/dv_i - R of every derived PDE for the candidate u."""
    return [sp.simplify(sum(c * sp.diff(u, v) for c, v in zip(r[:-1], s.var_syms)) - r[-1])
            for r in s.rows]


def claim(text, ok):
    print(("ok    " if ok else "FAIL  ") + text)
    if not ok:
        FAILED.append(text)


def solves(s, u):
    return all(e == 0 for e in residuals(s, u))


def homogeneous(s, u):
    return all(sp.simplify(sum(c * sp.diff(u, v) for c, v in zip(r[:-1], s.var_syms))) == 0
               for r in s.rows)


def proportional(row_a, row_b):
    """Two augmented rows are proportional (2x2 minors vanish)."""
    return all(sp.simplify(sp.expand_trig(a1 * b2 - a2 * b1)) == 0
               for a1, b1 in zip(row_a, row_b) for a2, b2 in zip(row_a, row_b))


S = sp.Symbol


def main():
    # ------------------------------------------------------------------ maglev
    s = spec("maglev")
    x1, x2, x3, k, c1, c2, c3 = map(S, "x1 x2 x3 k c1 c2 c3".split())
    paper14 = [sp.Integer(1), c1 * x1 + c2 * x2 + c3, sp.Integer(0), -(1 - x2) * x1 / k]
    claim("maglev: rows are K3 = 0 and (14) K1 + (c1 x1 + c2 x2 + c3) K2 = -(1 - x2) x1/k",
          proportional(s.rows[0], [0, 0, 1, 0]) and proportional(s.rows[1], paper14))
    printed = (x1 * x2 / (c2 * k) - x2 / (c2**2 * k) - x1**2 / (2 * k)
               - c1 * x1**3 / (3 * c2 * k) - c3 * x1**2 / (2 * c2 * k)
               + c1 * x1**2 / (2 * c2**2 * k) - c3 * x1 / (c2**2 * k))
    fixed = printed + 2 * c3 * x1 / (c2**2 * k)
    claim("maglev: printed particular H_a is WRONG", not solves(s, printed))
    claim("maglev: with +c3 x1/(c2^2 k) it solves both rows", solves(s, fixed))
    inv = (c1 / c2 * x1 + x2 + c3 / c2 + c1 / c2**2) * sp.exp(-c2 * x1)
    claim("maglev: invariant (c1/c2 x1 + x2 + c3/c2 + c1/c2^2) exp(-c2 x1)", homogeneous(s, inv))

    # ------------------------------------------------------------------ MEMS
    s = spec("mems_switch")
    b, beta, c0, c1, r = map(S, "b beta c0 c1 r".split())
    alpha = beta * (x1 + c0) / x1
    claim("mems: rows K2 = 0 and -K1 - b K2 + alpha K3 = -alpha x3/(c1 (x1 + c0))",
          proportional(s.rows[0], [0, 1, 0, 0])
          and proportional(s.rows[1], [-1, -b, alpha, -alpha * x3 / (c1 * (x1 + c0))]))
    claim("mems: reduced system (20) dx1/-x1 = dx3/(beta (x1+c0)) = dH_a/(-beta x3/c1)",
          proportional([s.rows[1][i] - s.rows[1][1] / s.rows[0][1] * s.rows[0][i]
                        for i in range(4)],
                       [-x1, 0, beta * (x1 + c0), -beta * x3 / c1]))
    printed = (-x3**2 / (2 * c0 * c1) - beta * x1 * x3 / (c0 * c1)
               - beta * x1**2 / (2 * c0 * c1) - beta * x1 / c1)
    claim("mems: printed particular H_a is WRONG for beta != 1 (right for beta = 1)",
          not solves(s, printed)
          and all(sp.simplify(e.subs(beta, 1)) == 0 for e in residuals(s, printed)))
    claim("mems: -(x3 + beta x1)^2/(2 c0 c1) - beta^2 x1/c1 solves it",
          solves(s, -(x3 + beta * x1)**2 / (2 * c0 * c1) - beta**2 * x1 / c1))
    claim("mems: invariant beta x1 + beta c0 log(x1) + x3",
          homogeneous(s, beta * x1 + beta * c0 * sp.log(x1) + x3))
    claim("mems: Phi may not depend on x2 (x2 is not an invariant)", not homogeneous(s, x2))

    # ------------------------------------------------------------------ food chain
    s = spec("food_chain")
    claim("food_chain: rows -K1 - K3 = -x1 + x1 x2 + 2 and -K2 = -x1 x2 - x2 + x2 x3 + 1",
          proportional(s.rows[0], [-1, 0, -1, -x1 + x1 * x2 + 2])
          and proportional(s.rows[1], [0, -1, 0, -x1 * x2 - x2 + x2 * x3 + 1]))
    XA = lambda f: -sp.diff(f, x1) - sp.diff(f, x3)   # noqa: E731
    XB = lambda f: -sp.diff(f, x2)                    # noqa: E731
    a_, b_ = -x1 + x1 * x2 + 2, -x1 * x2 - x2 + x2 * x3 + 1
    obstr = sp.simplify(XA(b_) - XB(a_))
    claim(f"food_chain: operators commute, X_A(b) - X_B(a) = {obstr} != 0 -> incompatible",
          obstr == x1)
    printed = x2**2 / 2 + x2**2 * (x1 - x3) / 2 - x2
    res = residuals(s, printed)
    claim("food_chain: paper's final H_a solves row 2 but not row 1",
          res[1] == 0 and res[0] != 0)
    # general f, g: J2 = f(x1), J3 = g(x2)
    f, gf = sp.Function("f")(x1), sp.Function("g")(x2)
    A = [-1, 0, f, -x1 + x1 * x2 + 1 - f]
    B = [0, -1, gf, -x1 * x2 - x2 + x2 * x3 + 1 - gf]
    X = lambda row, h: sum(c * sp.diff(h, v) for c, v in zip(row[:3], (x1, x2, x3)))  # noqa
    claim("food_chain: for every f(x1), g(x2) X_A(b) - X_B(a) = x1 + x2 (1 + f)",
          sp.simplify(X(A, B[3]) - X(B, A[3]) - (x1 + x2 * (1 + f))) == 0)

    s = spec("food_chain_alt")
    claim("food_chain_alt: H_a = x1^2/2 - x1^2 x2/2 - 2 x1 solves both rows",
          solves(s, x1**2 / 2 - x1**2 * x2 / 2 - 2 * x1))

    # ------------------------------------------------------------------ pendubot
    s = spec("pendubot")
    q1, q2, c1, c2, c3, c5, g, l1 = map(S, "q1 q2 c1 c2 c3 c5 g lambda1".split())
    lam3 = sp.Function("lambda3")(q2)
    claim("pendubot: PE-PDE is (18) lambda3 V_q1 + lambda4 V_q2 = c5 g sin(q1 + q2)",
          proportional(s.rows[0], [lam3, -lam3, c5 * g * sp.sin(q1 + q2)]))
    s1 = spec("pendubot", {"lambda3": "1/cos(q2)"})
    claim("pendubot: lambda3 = 1/cos q2: V_d = -c5 g sin(q1 + q2) sin(q2) solves it",
          solves(s1, -c5 * g * sp.sin(q1 + q2) * sp.sin(q2)))
    claim("pendubot: invariant q1 + q2", homogeneous(s1, q1 + q2))
    sm = spec("pendubot", {"lambda3": "-1/cos(q2)"})
    claim("pendubot: paper's lambda3 = -1/cos q2: V_d = +c5 g sin(q1+q2) sin(q2)",
          solves(sm, c5 * g * sp.sin(q1 + q2) * sp.sin(q2)))
    # the kinetic-energy matching (4a), n = 2, J_2 = [[0, j], [-j, 0]], j linear in p
    raw = s1.raw
    M = s1.m(raw["mechanical"]["M"], "M")
    Amat = s1.m(raw["design"]["Md_Minv"], "Md_Minv")
    Md = (Amat * M).applyfunc(sp.simplify)
    claim(f"pendubot (C = +1): M_d22 = {sp.simplify(Md[1, 1])} (= c3 > 0), M_d symmetric",
          sp.simplify(Md[1, 1] - c3) == 0 and sp.simplify(Md[0, 1] - Md[1, 0]) == 0)
    p1, p2 = S("p1"), S("p2")
    p = sp.Matrix([p1, p2])
    Mdi = Md.inv()
    ke_M = (p.T * M.inv() * p)[0]
    ke_Md = (p.T * Mdi * p)[0]
    Q = sp.diff(ke_M, q2) - (Amat[1, 0] * sp.diff(ke_Md, q1) + Amat[1, 1] * sp.diff(ke_Md, q2))
    # Q - 2 j (Md^-1 p)_1 = 0 is solvable for j linear in p iff Q vanishes on (Md^-1 p)_1 = 0
    w = Mdi.row(0)
    Qk = sp.simplify(Q.subs({p1: w[1], p2: -w[0]}))
    claim("pendubot (C = +1): KE-PDE (4a) solvable for J_2 (any constant lambda1)", Qk == 0)
    d = sp.simplify(Md.det())
    lam1_min = sp.solve(sp.Eq(d.subs(q2, 0), 0), l1)
    print(f"      pendubot: det M_d(q2=0) = {sp.factor(d.subs(q2, 0))}; M_d > 0 at q2 = 0 iff "
          f"lambda1 > {lam1_min} = "
          f"{[sp.N(v.subs({c1: .0308, c2: .0106, c3: .0095})) for v in lam1_min]}")
    # no strict minimum: V_d = Phi(q1+q2) - c5 g sin(q1+q2) sin q2 at any q2 = 0 equilibrium
    sv, t = S("s"), S("t")
    F = -c5 * g * sp.sin(sv) * sp.sin(t)            # in (s, t) = (q1 + q2, q2)
    hes = sp.hessian(F, (sv, t))
    claim("pendubot: Hess V_d in (q1+q2, q2) has zero (q2,q2) entry and off-diagonal "
          "-c5 g cos(q1+q2) cos(q2): no Phi gives a strict minimum where sin(q1+q2) = 0",
          sp.simplify(hes[1, 1].subs(sv, sp.pi)) == 0 and sp.simplify(hes[1, 1].subs(sv, 0)) == 0
          and sp.simplify(hes[0, 1] + c5 * g * sp.cos(sv) * sp.cos(t)) == 0)

    # ------------------------------------------------------------------ cable spatial
    s = spec("cable_spatial")
    x, y, z, m, k1, k2, bb = map(S, "x y z m k1 k2 b".split())
    Md23 = sp.Function("Md23")(y, z)
    claim("cable_spatial: PE-PDE (-z Md22 + y Md23) V_y + (-z Md23 + y Md33) V_z = -m^2 g z",
          proportional(s.rows[0], [0, -z * (y**2 / 2 + k1) + y * Md23,
                                   -z * Md23 + y * (z**2 / 2 + k2), -m**2 * g * z]))
    s2 = spec("cable_spatial", {"Md23": "y*z/2"})
    claim("cable_spatial: with Md23 = y z/2: -m^2 g z = -k1 z V_y + k2 y V_z",
          proportional(s2.rows[0], [0, -k1 * z, k2 * y, -m**2 * g * z]))
    claim("cable_spatial: invariants x and k2 y^2 + k1 z^2",
          homogeneous(s2, x) and homogeneous(s2, k2 * y**2 + k1 * z**2))
    claim("cable_spatial: particular V_d = m^2 g y/k1", solves(s2, m**2 * g * y / k1))
    # G_perp = [0, -b z, b y]
    G = s.m(s.raw["mechanical"]["G"], "G")
    claim("cable_spatial: G_perp = [0, -b z, b y] annihilates G",
          (sp.Matrix([[0, -bb * z, bb * y]]) * G).applyfunc(sp.simplify) == sp.zeros(1, 2))
    # ERRATA: M_d12, M_d13 appear in the PE-PDE unless they are zero
    k0, d12, d13 = S("k0"), S("d12"), S("d13")
    Mdg = sp.Matrix([[k0, d12, d13], [d12, y**2 / 2 + k1, y * z / 2],
                     [d13, y * z / 2, z**2 / 2 + k2]])
    co = (sp.Matrix([[0, -bb * z, bb * y]]) * Mdg / m).applyfunc(sp.expand)
    claim(f"cable_spatial: with M_d12, M_d13 the V_x coefficient is {sp.factor(co[0])}",
          co[0] != 0 and co[0].subs({d12: 0, d13: 0}) == 0)

    # ------------------------------------------------------------------ cable planar
    s = spec("cable_planar")
    a, th = S("a"), S("theta")
    sn, cs = sp.sin(th), sp.cos(th)
    P1 = a * (2 * cs * y**2 - 2 * sn * x * y + bb * y * sn - a * bb * sn**2)
    P2 = a * (-2 * x * y * cs + bb * y * cs + a * bb * sn * cs + 2 * x**2 * sn
              - 2 * bb * x * sn)
    P3 = 2 * a * x * sn - 2 * a * y * cs + bb * y - a * bb * sn
    claim("cable_planar: PE-PDE is (42): P1 V_x + P2 V_y + P3 V_theta = m g P2",
          proportional(s.rows[0], [P1, P2, P3, m * g * P2]))
    claim("cable_planar: invariant (4a cos - 2b) x + 4a sin y - 2ab cos",
          homogeneous(s, (4 * a * cs - 2 * bb) * x + 4 * a * sn * y - 2 * a * bb * cs))
    claim("cable_planar: paper's 2nd invariant x^2 + y^2 - b x/2 - a b cos/2 is WRONG",
          not homogeneous(s, x**2 + y**2 - bb * x / 2 - a * bb * cs / 2))
    claim("cable_planar: x^2 + y^2 - b x - a b cos(theta) is an invariant",
          homogeneous(s, x**2 + y**2 - bb * x - a * bb * cs))
    claim("cable_planar: x^2 + y^2 - 2a (x cos + y sin) is an invariant",
          homogeneous(s, x**2 + y**2 - 2 * a * (x * cs + y * sn)))
    claim("cable_planar: particular V_d = m g y", solves(s, m * g * y))
    eqm = -2 * x * y * cs + bb * y * cs + a * bb * sn * cs + 2 * x**2 * sn - 2 * bb * x * sn
    claim("cable_planar: equilibrium x = b/2, theta = 0 is on the manifold",
          sp.simplify(eqm.subs({x: bb / 2, th: 0})) == 0)

    print(f"\n{len(FAILED)} claim(s) failed" if FAILED else "\nall claims verified")
    return 1 if FAILED else 0


if __name__ == "__main__":
    sys.exit(main())
