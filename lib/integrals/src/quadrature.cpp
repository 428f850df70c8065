// Symbolic quadrature (see quadrature.hpp).
#include "idapbc/integrals/quadrature.hpp"

#include <functional>
#include <vector>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/expr/memo.hpp"

namespace idapbc::integrals {

namespace {


using GiNaC::ex;
using GiNaC::symbol;

constexpr int kMaxDepth = 12;

bool is_linear_in(const ex& g, const symbol& x) {
  if (!g.has(x)) return false;
  ex d = g.diff(x);
  return !d.has(x) && !d.is_zero();
}

bool is_polynomial_in(const ex& p, const symbol& x) {
  return p.is_polynomial(x);
}

std::optional<ex> raw(const ex& f, const symbol& x, int depth);

// Integral of one of exp/sin/cos of a linear argument.
std::optional<ex> elementary(const ex& f, const symbol& x) {
  if (!GiNaC::is_a<GiNaC::function>(f) || f.nops() != 1) return std::nullopt;
  const ex g = f.op(0);
  if (!is_linear_in(g, x)) return std::nullopt;
  const ex a = g.diff(x);
  const std::string n = GiNaC::ex_to<GiNaC::function>(f).get_name();
  if (n == "exp") return GiNaC::exp(g) / a;
  if (n == "sin") return -GiNaC::cos(g) / a;
  if (n == "cos") return GiNaC::sin(g) / a;
  if (n == "tan") return -GiNaC::log(GiNaC::cos(g)) / a;
  if (n == "log") return (g * GiNaC::log(g) - g) / a;
  if (n == "sinh") return GiNaC::cosh(g) / a;
  if (n == "cosh") return GiNaC::sinh(g) / a;
  return std::nullopt;
}

// Polynomial times exp/sin/cos of a linear argument, by parts.
std::optional<ex> by_parts(const ex& f, const symbol& x, int depth) {
  if (!GiNaC::is_a<GiNaC::mul>(f)) return std::nullopt;
  ex poly = 1, trans = 1;
  int ntrans = 0;
  for (std::size_t i = 0; i < f.nops(); ++i) {
    const ex& t = f.op(i);
    if (is_polynomial_in(t, x)) {
      poly *= t;
    } else if (elementary(t, x) && t.op(0).has(x)) {
      const std::string n = GiNaC::ex_to<GiNaC::function>(t).get_name();
      if (n != "exp" && n != "sin" && n != "cos" && n != "sinh" && n != "cosh") return std::nullopt;
      trans *= t;
      ++ntrans;
    } else {
      return std::nullopt;
    }
  }
  if (ntrans != 1 || !poly.has(x)) return std::nullopt;
  auto T = elementary(trans, x);
  if (!T) return std::nullopt;
  auto rest = raw((poly.diff(x) * *T).expand(), x, depth + 1);
  if (!rest) return std::nullopt;
  return poly * *T - *rest;
}

// Partial fractions of a proper rational function num/den in x.
std::optional<ex> rational(const ex& f, const symbol& x, int depth) {
  ex nd = GiNaC::normal(f).numer_denom();
  ex num = nd.op(0).expand(), den = nd.op(1).expand();
  if (!den.has(x) || !num.is_polynomial(x) || !den.is_polynomial(x)) return std::nullopt;
  // Over the field of the parameters: GiNaC::quo/rem would give up (a `fail` object) on a
  // leading coefficient such as c^3.
  const auto [q, r] = expr::divide_in(num, den, x);
  ex result = 0;
  if (!q.is_zero()) {
    auto iq = raw(q.expand(), x, depth + 1);
    if (!iq) return std::nullopt;
    result += *iq;
  }
  if (r.is_zero()) return result;
  // Factors of the denominator.
  ex fd = GiNaC::factor(den);
  std::vector<std::pair<ex, int>> factors;  // (factor, multiplicity) of those containing x
  ex lead = 1;
  auto add = [&](const ex& t) {
    if (!t.has(x)) {
      lead *= t;
      return;
    }
    if (GiNaC::is_a<GiNaC::power>(t) && GiNaC::is_a<GiNaC::numeric>(t.op(1)))
      factors.push_back({t.op(0), GiNaC::ex_to<GiNaC::numeric>(t.op(1)).to_int()});
    else
      factors.push_back({t, 1});
  };
  if (GiNaC::is_a<GiNaC::mul>(fd))
    for (std::size_t i = 0; i < fd.nops(); ++i) add(fd.op(i));
  else
    add(fd);
  // Ansatz: sum over factors p^k of (A_j x + B_j)/p^j (A_j = 0 for linear p).
  GiNaC::lst unknowns;
  ex ansatz = 0;
  for (const auto& [p, k] : factors) {
    int deg = p.degree(x);
    if (deg > 2) return std::nullopt;
    for (int j = 1; j <= k; ++j) {
      symbol B;
      unknowns.append(B);
      ex term = B;
      if (deg == 2) {
        symbol A;
        unknowns.append(A);
        term += A * x;
      }
      ansatz += term / GiNaC::pow(p, j);
    }
  }
  // ansatz*den - r must vanish identically in x.
  ex poly = GiNaC::normal(ansatz * den - r).expand();
  GiNaC::lst eqs;
  for (int i = poly.ldegree(x); i <= poly.degree(x); ++i) eqs.append(poly.coeff(x, i) == 0);
  const auto sol = expr::cas_attempt([&] { return GiNaC::lsolve(eqs, unknowns); });
  if (!sol || sol->nops() != unknowns.nops()) return std::nullopt;
  ex parts = ansatz.subs(*sol);
  // Integrate each simple fraction.
  ex pe = parts.expand();
  ex terms = GiNaC::is_a<GiNaC::add>(pe) ? pe : GiNaC::lst{pe};
  for (std::size_t i = 0; i < terms.nops(); ++i) {
    const ex t = terms.op(i);
    auto it = raw(t, x, depth + 1);
    if (!it) {
      // (A x + B)/(a x^2 + b x + c): log and atan.
      ex tn = GiNaC::normal(t).numer_denom();
      ex n = tn.op(0).expand(), d = tn.op(1).expand();
      if (d.degree(x) != 2 || n.degree(x) > 1) return std::nullopt;
      ex a = d.coeff(x, 2), b = d.coeff(x, 1), c = d.coeff(x, 0);
      ex A = n.coeff(x, 1), B = n.coeff(x, 0);
      // A x + B = (A/(2a)) (2 a x + b) + (B - A b/(2a))
      ex logpart = A / (2 * a) * GiNaC::log(d);
      ex rest = B - A * b / (2 * a);
      ex disc = GiNaC::normal(4 * a * c - b * b);
      ex s = GiNaC::sqrt(disc);
      ex atanpart = rest * 2 / s * GiNaC::atan((2 * a * x + b) / s);
      result += logpart + atanpart;
      continue;
    }
    result += *it;
  }
  return result;
}

// A ratio of two polynomials of degree <= 1 in one cos(g), g linear in x, the denominator's of
// degree 1 (see raw).
std::optional<ex> cos_ratio(const ex& f, const symbol& x) {
  if (!GiNaC::is_a<GiNaC::mul>(f) && !GiNaC::is_a<GiNaC::power>(f)) return std::nullopt;
  const ex nd = GiNaC::normal(f).numer_denom();
  GiNaC::exset coss;
  std::function<void(const ex&)> walk = [&](const ex& e) {
    if (GiNaC::is_a<GiNaC::function>(e) && e.has(x)) {
      if (GiNaC::ex_to<GiNaC::function>(e).get_name() == "cos" && is_linear_in(e.op(0), x)) coss.insert(e);
      else coss.insert(0);  // another function of x: not this case
      return;
    }
    for (std::size_t i = 0; i < e.nops(); ++i) walk(e.op(i));
  };
  walk(nd);
  if (coss.size() != 1 || coss.begin()->is_zero()) return std::nullopt;
  const ex c = *coss.begin();
  const ex g = c.op(0);
  symbol t("c_");
  const ex N = nd.op(0).subs(c == t).expand(), D = nd.op(1).subs(c == t).expand();
  if (N.has(x) || D.has(x) || !N.is_polynomial(t) || !D.is_polynomial(t) || N.degree(t) > 1 || D.degree(t) != 1)
    return std::nullopt;
  const ex alpha = D.coeff(t, 1), beta = D.coeff(t, 0), gamma = N.coeff(t, 1), delta = N.coeff(t, 0);
  const ex s2 = GiNaC::normal(beta * beta - alpha * alpha);
  // A real atan needs beta^2 > alpha^2: not where it is a nonpositive number.
  if (beta.is_zero() || expr::vanishes(s2) || (GiNaC::is_a<GiNaC::numeric>(s2) && !GiNaC::ex_to<GiNaC::numeric>(s2).is_positive()))
    return std::nullopt;
  const ex s = GiNaC::sqrt(s2);
  const ex a = g.diff(x);
  const ex half = GiNaC::atan((beta - alpha) * GiNaC::tan(g / 2) / s);
  return (gamma / alpha * g + GiNaC::normal(delta - gamma * beta / alpha) * 2 * half / s) / a;
}

// Derivative-divides: f = F(g(x)) g'(x) for a subexpression g.
std::optional<ex> substitution(const ex& f, const symbol& x, int depth) {
  GiNaC::exset cands;
  std::function<void(const ex&)> walk = [&](const ex& e) {
    if (cands.size() > 40) return;
    if (e.has(x) && !GiNaC::is_a<GiNaC::symbol>(e) && !GiNaC::is_a<GiNaC::numeric>(e)) cands.insert(e);
    for (std::size_t i = 0; i < e.nops(); ++i) walk(e.op(i));
  };
  walk(f);
  symbol t("t_");
  for (const ex& g : cands) {
    if (g == f) continue;
    ex dg = g.diff(x);
    if (dg.is_zero()) continue;
    ex q = GiNaC::normal(f / dg);
    ex qt = q.subs(g == t, GiNaC::subs_options::algebraic);
    if (qt.has(x)) {
      qt = GiNaC::normal(qt);
      if (qt.has(x)) continue;
    }
    auto F = raw(qt, t, depth + 1);
    if (F) return F->subs(t == g);
  }
  return std::nullopt;
}

std::optional<ex> raw(const ex& f, const symbol& x, int depth) {
  if (depth > kMaxDepth) return std::nullopt;
  if (!f.has(x)) return f * x;
  if (GiNaC::is_a<GiNaC::add>(f)) {
    ex sum = 0;
    for (std::size_t i = 0; i < f.nops(); ++i) {
      auto r = raw(f.op(i), x, depth + 1);
      if (!r) return rational(f, x, depth);
      sum += *r;
    }
    return sum;
  }
  if (GiNaC::is_a<GiNaC::mul>(f)) {
    ex c = 1, g = 1;
    for (std::size_t i = 0; i < f.nops(); ++i) (f.op(i).has(x) ? g : c) *= f.op(i);
    if (c != 1) {
      auto r = raw(g, x, depth + 1);
      if (r) return c * *r;
      return std::nullopt;
    }
  }
  if (f == x) return x * x / 2;
  if (GiNaC::is_a<GiNaC::power>(f) && is_linear_in(f.op(0), x) && !f.op(1).has(x)) {
    const ex& b = f.op(0);
    const ex& n = f.op(1);
    const ex a = b.diff(x);
    if (n == -1) return GiNaC::log(b) / a;
    return GiNaC::pow(b, n + 1) / ((n + 1) * a);
  }
  // (a x^2 + b x + c)^(-1/2): log(2 sqrt(a) sqrt(Q) + 2 a x + b) / sqrt(a) (the derivative is
  // the integrand for any a != 0; real where a > 0, the case of a sum of positive squares).
  if (GiNaC::is_a<GiNaC::power>(f) && f.op(1) == GiNaC::numeric(-1, 2) && is_polynomial_in(f.op(0), x)) {
    const ex Q = f.op(0).expand();
    if (Q.degree(x) == 2) {
      const ex a = Q.coeff(x, 2), b = Q.coeff(x, 1);
      if (!GiNaC::is_a<GiNaC::numeric>(a) || GiNaC::ex_to<GiNaC::numeric>(a).is_positive()) {
        const ex ra = GiNaC::sqrt(a);
        return GiNaC::log(2 * ra * GiNaC::sqrt(Q) + 2 * a * x + b) / ra;
      }
    }
  }
  if (GiNaC::is_a<GiNaC::power>(f) && f.op(1) == -1 && GiNaC::is_a<GiNaC::function>(f.op(0)) &&
      GiNaC::ex_to<GiNaC::function>(f.op(0)).get_name() == "cos" && is_linear_in(f.op(0).op(0), x)) {
    const ex g = f.op(0).op(0);
    return GiNaC::log((1 + GiNaC::sin(g)) / GiNaC::cos(g)) / g.diff(x);
  }
  if (auto e = elementary(f, x)) return e;
  if (is_polynomial_in(f, x)) {
    ex p = f.expand();
    if (GiNaC::is_a<GiNaC::add>(p) || p != f) return raw(p, x, depth + 1);
  }
  if (auto b = by_parts(f, x, depth)) return b;
  if (GiNaC::is_a<GiNaC::mul>(f) || GiNaC::is_a<GiNaC::power>(f)) {
    ex ex_f = expr::merge_exp(f.expand());  // exp(a)^-1 from the expansion: exp(-a)
    if (GiNaC::is_a<GiNaC::add>(ex_f)) {
      if (auto r = raw(ex_f, x, depth + 1)) return r;
    }
    if (auto r = rational(f, x, depth)) return r;
  }
  if (auto r = substitution(f, x, depth)) return r;
  // (gamma cos(g) + delta)/(alpha cos(g) + beta), g linear: gamma/alpha g plus, with
  // s = sqrt(beta^2 - alpha^2), (delta - gamma beta/alpha) 2 atan((beta - alpha) tan(g/2)/s)/s,
  // all over g' (Weierstrass' substitution); the last resort.
  return cos_ratio(f, x);
}

}  // namespace

std::optional<GiNaC::ex> integrate(const GiNaC::ex& f, const GiNaC::symbol& x) {
  // The same integrands recur (the characteristic systems of several PDEs and their pairs):
  // each (f, x) is integrated once. A pure function of its arguments, so the memo changes no
  // answer; it is bounded, and GiNaC is used from one thread.
  static expr::Memo<std::optional<ex>> memo;
  std::vector<ex> key{f, x};
  if (const auto* m = memo.find(key)) return *m;
  // Symbolic exponents meet the power rule: x^2 exp(-n log x) = x^(2 - n).
  std::optional<ex> r = expr::cas_attempt([&] { return raw(expr::exp_to_power(expr::merge_exp(f)), x, 0); });
  if (r && !expr::vanishes(r->diff(x) - f)) r.reset();
  return memo.store(std::move(key), std::move(r));
}

}  // namespace idapbc::integrals
