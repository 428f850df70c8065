"""Random SOLVABLE first-order linear PDEs with known invariants (the property test's input).

A problem is built backwards from its answer:

* choose functionally independent invariants phi_1..phi_k in x1..xn from one class
  (poly, rational, trig in one or two angles, exp, param with symbolic parameters, mixed);
* a vector field P with P . grad phi_j = 0 for every j: for k = n - 1 the generalized cross
  product (the signed maximal minors of the Jacobian of the phi's), denominators cleared,
  times a random polynomial multiplier; class `kernel` takes k < n - 1 invariants and a
  combination of kernel vectors of their Jacobian with random polynomial multipliers (so the
  other invariants are usually not elementary: a test of `partial`);
* a particular part p from the same class, and R = P . grad p.

Class `system`: two such fields P_1, P_2 sharing n - 2 invariants (n = 3, 4): their Lie
closure has rank 2, so there are exactly n - 2 invariants, and R_a = P_a . grad p makes the
system compatible.

Everything is a pure function of (seed, index): `problem(seed, index)`.
"""

import os
import random
import sys

import mpmath
import sympy as sp

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "golden"))
from check_solution import num_rank  # noqa: E402

SINGLE_CLASSES = ["poly", "rational", "trig", "exp", "param", "mixed", "kernel"]
SINGLE_SIZES = {"poly": [2, 3, 4, 5], "rational": [2, 3, 4, 5], "trig": [2, 3, 4, 5],
                "exp": [2, 3, 4, 5], "param": [2, 3, 4, 5], "mixed": [2, 3, 4, 5],
                "kernel": [3, 4, 5]}
SYSTEM_SIZES = [3, 4]
COMBOS = [(c, n) for c in SINGLE_CLASSES for n in SINGLE_SIZES[c]] + \
    [("system", n) for n in SYSTEM_SIZES]
COEFS = [sp.Integer(c) for c in (1, -1, 2, -2, 3)] + [sp.Rational(1, 2), sp.Rational(-3, 2)]
PARAMS = sp.symbols("a b")
MAX_CHARS = 2500          # total length of the spec's expressions


class Ctx:
    """The variables of one problem: plain ones and (class trig) angles."""

    def __init__(self, rng, n, angles):
        self.rng = rng
        self.x = list(sp.symbols(f"x1:{n + 1}"))
        self.angles = self.x[n - angles:] if angles else []
        self.plain = self.x[:n - angles]
        self.used_params = set()

    def c(self):
        return self.rng.choice(COEFS)

    def some(self, pool, lo, hi):
        hi = min(hi, len(pool))
        if hi < lo:
            return None
        return self.rng.sample(pool, self.rng.randint(lo, hi))

    def param(self):
        p = self.rng.choice(PARAMS)
        self.used_params.add(p)
        return p


def monomial(ctx, vs, deg):
    return sp.Mul(*[ctx.rng.choice(vs) for _ in range(deg)])


def rand_poly(ctx, vs, terms=(1, 3), maxdeg=3):
    while True:
        e = sum(ctx.c() * monomial(ctx, vs, ctx.rng.randint(1, maxdeg))
                for _ in range(ctx.rng.randint(*terms)))
        e = sp.expand(e)
        if e.free_symbols:
            return e


# Each generator returns an expression or None (not applicable to these variables).

def g_poly(ctx):
    vs = ctx.some(ctx.x if not ctx.angles else ctx.plain, 1, 3)
    return rand_poly(ctx, vs) if vs else None


def two(ctx):
    """The pool of plain variables and two distinct ones of them, or None."""
    pool = ctx.plain or ctx.x
    if len(pool) < 2:
        return None
    return (pool, *ctx.rng.sample(pool, 2))


def g_rational(ctx):
    if not (t := two(ctx)):
        return None
    pool, i, j = t
    r = ctx.rng.randrange(4)
    if r == 0:
        return ctx.c() * i ** ctx.rng.randint(1, 2) / j ** ctx.rng.randint(1, 2)
    if r == 1:
        vs = ctx.some(pool, 1, 2)
        return rand_poly(ctx, vs, (1, 2), 2) / j
    if r == 2:
        return rand_poly(ctx, [i], (1, 2), 2) / (1 + j ** 2)
    others = [v for v in pool if v not in (i, j)]
    if others:
        return (i + ctx.c() * j) / ctx.rng.choice(others)
    return i + ctx.c() / j


def g_exp(ctx):
    if not (t := two(ctx)):
        return None
    pool, i, j = t
    r = ctx.rng.randrange(4)
    if r == 0:
        return i * sp.exp(ctx.c() * j)
    if r == 1:
        return sp.exp(ctx.c() * i) + rand_poly(ctx, [j], (1, 2), 2)
    if r == 2:
        others = [v for v in pool if v not in (i, j)]
        k = ctx.rng.choice(others) if others else j
        return (i + ctx.c() * k) * sp.exp(-j)
    return sp.exp(i - ctx.c() * j)


def g_trig(ctx):
    if not ctx.angles:
        return None
    th = ctx.rng.choice(ctx.angles)
    pl = ctx.plain
    r = ctx.rng.randrange(6)
    if r == 0 and len(pl) >= 2:
        i, j = ctx.rng.sample(pl, 2)
        return i * sp.cos(th) + ctx.c() * j * sp.sin(th)
    if r == 1 and pl:
        return ctx.rng.choice(pl) - ctx.c() * ctx.rng.choice([sp.sin, sp.cos])(th)
    if r == 2 and pl:
        return ctx.rng.choice(pl) * ctx.rng.choice([sp.sin, sp.cos])(th)
    if r == 3 and len(ctx.angles) == 2:
        t1, t2 = ctx.angles
        return ctx.c() * sp.sin(t1) * sp.cos(t2) + (ctx.rng.choice(pl) if pl else 0)
    if r == 4 and len(ctx.angles) == 2:
        t1, t2 = ctx.angles
        return t1 - ctx.c() * t2 if ctx.rng.random() < 0.5 else sp.cos(t1 - t2)
    if r == 5 and pl:
        return ctx.rng.choice(pl) + ctx.c() * sp.cos(th) ** 2
    return th + (ctx.rng.choice(pl) if pl else 0)


def g_param(ctx):
    if not (t := two(ctx)):
        return None
    pool, i, j = t
    a = ctx.param()
    r = ctx.rng.randrange(5)
    if r == 0:
        return j * i ** (-a)
    if r == 1:
        return i + a * j ** 2
    if r == 2:
        return i * sp.exp(-a * j)
    if r == 3:
        others = [v for v in pool if v not in (i, j)]
        return (i - a * j) / (ctx.rng.choice(others) if others else 1)
    b = ctx.param()
    return a * i * j + b * ctx.rng.choice(pool)


def g_alg(ctx):
    """sqrt and log (class mixed and those drawing from it only)."""
    if not (t := two(ctx)):
        return None
    pool, i, j = t
    r = ctx.rng.randrange(3)
    if r == 0:
        return sp.sqrt(i ** 2 + ctx.rng.choice([1, 2]) * j) - ctx.c() * ctx.rng.choice(pool)
    if r == 1:
        return sp.log(i) + ctx.c() * j
    return j * sp.log(i + ctx.rng.choice([1, 2]) * j)


GENS = {"poly": g_poly, "rational": g_rational, "trig": g_trig, "exp": g_exp,
        "param": g_param}


def draw(ctx, cls):
    """One expression of the class (mixed: of a random class)."""
    for _ in range(100):
        c = cls
        if cls in ("mixed", "kernel", "system"):
            c = ctx.rng.choice(list(GENS))
        e = GENS[c](ctx)
        if c == "poly" and cls in ("mixed", "kernel", "system") and ctx.rng.random() < 0.3:
            e = g_alg(ctx)
        if e is not None and e.free_symbols & set(ctx.x):
            return e
    return rand_poly(ctx, ctx.x)


# --------------------------------------------------------------------------- numerics

def rand_point(rng, syms):
    return {s: mpmath.mpf(rng.uniform(0.3, 2.0)) for s in syms}


def rank_of(rows, syms, rng, tries=3):
    """Max numerical rank over a few random points of a matrix of expressions."""
    f = sp.lambdify(syms, rows, modules="mpmath")
    best = 0
    for _ in range(tries * 4):
        p = rand_point(rng, syms)
        try:
            vals = f(*[p[s] for s in syms])
        except (ZeroDivisionError, ValueError, OverflowError):
            continue
        vals = [[mpmath.mpc(v) for v in r] for r in vals]
        if any(not mpmath.isfinite(v) for r in vals for v in r):
            continue
        best = max(best, num_rank(vals))
        tries -= 1
        if tries == 0:
            break
    return best


# --------------------------------------------------------------------------- fields

def grad(e, xs):
    return [sp.diff(e, v) for v in xs]


def cross(rows):
    """Generalized cross product of n-1 vectors in R^n (signed maximal minors)."""
    m = sp.Matrix(rows)
    n = m.shape[1]
    return [(-1) ** i * m[:, [j for j in range(n) if j != i]].det(method="berkowitz")
            for i in range(n)]


def clean(vec):
    """Clear denominators and common polynomial factors; expand."""
    vec = [sp.together(sp.expand(v)) for v in vec]
    nums_dens = [sp.fraction(v) for v in vec]
    try:
        den = sp.lcm_list([d for _, d in nums_dens])
        vec = [sp.cancel(num * den / d) for num, d in nums_dens]
        nz = [v for v in vec if v != 0]
        g = sp.sympify(sp.gcd_list(nz) if len(nz) > 1 else (nz[0] if nz else 1))
        if g != 0 and not g.is_number:
            vec = [sp.cancel(v / g) for v in vec]
    except (sp.PolynomialError, sp.polys.polyerrors.PolificationFailed,
            sp.polys.polyerrors.CoercionFailed, NotImplementedError):
        pass
    return [sp.expand(v) for v in vec]


def multiplier(ctx):
    r = ctx.rng.random()
    if r < 0.45:
        return sp.Integer(1)
    if r < 0.6:
        return ctx.c()
    pool = ctx.plain or ctx.x
    return rand_poly(ctx, ctx.some(pool, 1, 2), (1, 2), 2) + ctx.rng.choice([0, 1])


def shear_map(ctx):
    """x_i -> x_i + c x_j for one or two pairs (angles shifted by plain variables too):
    invertible, so independence is kept, and the invariants mix the variables."""
    m = {}
    for _ in range(ctx.rng.randint(1, 2)):
        i, j = ctx.rng.sample(ctx.x, 2)
        if i in m or (j in ctx.angles and i not in ctx.angles):
            continue
        m[i] = i + ctx.c() * j
    return m


def field_for(ctx, invs):
    """A nonzero field annihilating invs (len n-1): the cross product of the gradients."""
    vec = clean(cross([grad(e, ctx.x) for e in invs]))
    m = multiplier(ctx)
    return [sp.expand(m * v) for v in vec]


# --------------------------------------------------------------------------- problems

def tidy(e):
    """Expanded, or one fraction (numerator and denominator expanded) when there are
    denominators; products of exponentials merged."""
    e = sp.powsimp(sp.expand(e))
    den = sp.fraction(sp.together(e))[1]
    if den.replace(sp.exp, lambda *a: sp.Integer(1)) != 1:
        e = sp.cancel(sp.together(e))
    return e


def to_text(e):
    s = str(e).replace("**", "^")
    return s


class Problem:
    """cls, n, index, seed; xs; params {name: value or None}; fields [[P_i]]; rhs [R_a];
    invariants (known ones); particular p; expected (the number of invariants)."""

    def spec_yaml(self):
        q = lambda s: '"' + s.replace('"', '\\"') + '"'
        lines = [f"# generated by tests/property: class {self.cls}, n = {self.n}, "
                 f"seed {self.seed}, problem {self.index}",
                 f"# known invariants ({len(self.invariants)} of {self.expected}): "
                 + "; ".join(to_text(e) for e in self.invariants),
                 f"# a particular solution: {to_text(self.particular)}",
                 f"name: {self.name}",
                 f"source: {q('tests/property generator')}"]
        if self.params:
            vals = ", ".join(f"{k}: {'null' if v is None else v}"
                             for k, v in sorted(self.params.items()))
            lines.append(f"parameters: {{{vals}}}")
        lines += ["pde:", f"  variables: [{', '.join(str(v) for v in self.xs)}]",
                  "  equations:"]
        for P, R in zip(self.fields, self.rhs):
            lines.append(f"    - coefficients: [{', '.join(q(to_text(c)) for c in P)}]")
            lines.append(f"      rhs: {q(to_text(R))}")
        return "\n".join(lines) + "\n"


def problem(seed, index, combo=None):
    cls, n = combo or COMBOS[index % len(COMBOS)]
    rng = random.Random(f"{seed}:{index}:{cls}:{n}")
    best = None
    for attempt in range(40):
        angles = 0
        if cls == "trig":
            angles = 1 if n <= 3 else rng.randint(1, 2)
        elif cls in ("mixed", "kernel", "system") and n >= 3 and rng.random() < 0.3:
            angles = 1
        ctx = Ctx(rng, n, angles)
        k = rng.randint(1, n - 2) if cls == "kernel" else n - 2 if cls == "system" else n - 1
        invs = [draw(ctx, cls) for _ in range(k)]
        shear = shear_map(ctx) if rng.random() < 0.4 else {}
        invs = [sp.expand(e.xreplace(shear)) if shear else e for e in invs]
        syms = ctx.x + list(PARAMS)
        cover = set().union(*[e.free_symbols for e in invs])
        if cls != "kernel" and (not cover >= set(ctx.x) or
                                sum(len(e.free_symbols & set(ctx.x)) == 1 for e in invs) > 1):
            continue    # every variable involved; at most one invariant of one variable
        if rank_of([grad(e, ctx.x) for e in invs], syms, rng) != k:
            continue
        if cls == "system":
            fields = [field_for(ctx, invs + [draw(ctx, cls)]) for _ in range(2)]
        elif cls == "kernel":
            # basis of the kernel of the Jacobian: cross products with constant rows
            consts = [[sp.Integer(rng.randint(-2, 2)) for _ in range(n)]
                      for _ in range(n - k)]
            basis = [clean(cross([grad(e, ctx.x) for e in invs]
                                 + [c for j, c in enumerate(consts) if j != i]))
                     for i in range(n - k)]
            ms = [multiplier(ctx) + rand_poly(ctx, ctx.some(ctx.plain or ctx.x, 1, 2),
                                              (1, 1), 2) for _ in basis]
            fields = [[sp.expand(sum(m * b[i] for m, b in zip(ms, basis)))
                       for i in range(n)]]
        else:
            fields = [field_for(ctx, invs)]
        if cls == "system":
            if rank_of(fields, syms, rng) != 2:
                continue
        elif all(c == 0 for c in fields[0]) or rank_of(fields, syms, rng) != 1:
            continue
        r = rng.random()
        p = sp.Integer(0) if r < 0.1 else draw(ctx, cls)
        if r > 0.7:
            p += draw(ctx, cls)
        p = p.xreplace(shear)
        rhs = [tidy(sum(c * sp.diff(p, v) for c, v in zip(P, ctx.x))) for P in fields]
        size = sum(len(to_text(e)) for P in fields for e in P) + \
            sum(len(to_text(e)) for e in rhs)
        pr = Problem()
        pr.cls, pr.n, pr.index, pr.seed = cls, n, index, seed
        pr.name = f"prop_{cls}_n{n}_{seed}_{index}"
        pr.xs = ctx.x
        pr.fields, pr.rhs, pr.invariants, pr.particular = fields, rhs, invs, p
        pr.expected = n - len(fields)
        used = set().union(*[e.free_symbols for P in fields for e in P + rhs]) & set(PARAMS)
        pr.params = {str(s): (None if rng.random() < 0.3 else
                              rng.choice([0.5, 1.5, 2, 3, 0.25, 1.25]))
                     for s in sorted(used, key=str)}
        pr.size = size
        if size <= MAX_CHARS:
            return pr
        if best is None or size < best.size:
            best = pr
    if best is None:
        raise RuntimeError(f"no problem generated for {cls} n={n} seed {seed} index {index}")
    return best
