// First integrals of dy/dx = Py/Px (see ode.hpp).
#include "idapbc/integrals/ode.hpp"

#include <functional>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/integrals/quadrature.hpp"

namespace idapbc::integrals {

namespace {

using GiNaC::ex;
using GiNaC::symbol;

bool annihilates(const ex& phi, const ex& Px, const ex& Py, const symbol& x, const symbol& y) {
  if (!phi.has(x) && !phi.has(y)) return false;
  return expr::vanishes(Px * phi.diff(x) + Py * phi.diff(y));
}

// F = f(x) g(y): phi = int dy/g - int f dx.
std::optional<ex> separable(const ex& F, const symbol& x, const symbol& y) {
  ex fac = GiNaC::factor(GiNaC::normal(F));
  ex fx = 1, gy = 1;
  auto take = [&](const ex& t) {
    bool hx = t.has(x), hy = t.has(y);
    if (hx && hy) return false;
    (hy ? gy : fx) *= t;
    return true;
  };
  if (GiNaC::is_a<GiNaC::mul>(fac)) {
    for (std::size_t i = 0; i < fac.nops(); ++i)
      if (!take(fac.op(i))) return std::nullopt;
  } else if (!take(fac)) {
    return std::nullopt;
  }
  auto a = integrate(GiNaC::normal(1 / gy), y);
  auto b = integrate(fx, x);
  if (!a || !b) return std::nullopt;
  return *a - *b;
}

// F = a(x) y + b(x): phi = y mu - int b mu dx, mu = exp(-int a dx).
std::optional<ex> linear(const ex& F, const symbol& x, const symbol& y) {
  ex Fn = GiNaC::normal(F);
  ex a = GiNaC::normal(Fn.diff(y));
  if (a.has(y)) return std::nullopt;
  ex b = GiNaC::normal(Fn - a * y);
  if (b.has(y)) return std::nullopt;
  auto ia = integrate(a, x);
  if (!ia) return std::nullopt;
  ex mu = expr::exp_of(-*ia);
  auto ib = integrate(GiNaC::normal(b * mu), x);
  if (!ib) {
    ib = integrate((b * mu).expand(), x);
    if (!ib) return std::nullopt;
  }
  return y * mu - *ib;
}

// t = c y^k with c free of y: k (a number), else nullopt.
std::optional<GiNaC::numeric> power_of(const ex& t, const symbol& y) {
  if (!t.has(y)) return GiNaC::numeric(0);
  if (t == y) return GiNaC::numeric(1);
  if (GiNaC::is_a<GiNaC::power>(t) && t.op(0) == y && GiNaC::is_a<GiNaC::numeric>(t.op(1)))
    return GiNaC::ex_to<GiNaC::numeric>(t.op(1));
  if (!GiNaC::is_a<GiNaC::mul>(t)) return std::nullopt;
  GiNaC::numeric k = 0;
  for (std::size_t i = 0; i < t.nops(); ++i) {
    auto e = power_of(t.op(i), y);
    if (!e) return std::nullopt;
    k += *e;
  }
  return k;
}

// Bernoulli: F = a(x) y + b(x) y^n, n != 0, 1. v = y^(1-n) solves the linear
// v' = (1-n)(a v + b): phi = y^(1-n) mu - (1-n) int b mu dx, mu = exp(-(1-n) int a dx).
std::optional<ex> bernoulli(const ex& F, const symbol& x, const symbol& y) {
  const ex Fe = GiNaC::normal(F).expand();
  const ex terms = GiNaC::is_a<GiNaC::add>(Fe) ? Fe : GiNaC::lst{Fe};
  ex a = 0, b = 0;
  std::optional<GiNaC::numeric> n;
  for (std::size_t i = 0; i < terms.nops(); ++i) {
    const ex& t = terms.op(i);
    auto k = power_of(t, y);
    if (!k || k->is_zero()) return std::nullopt;
    if (*k == 1) {
      a += t / y;
    } else {
      if (n && *n != *k) return std::nullopt;
      n = *k;
      b += t / GiNaC::pow(y, *k);
    }
  }
  if (!n) return std::nullopt;
  const ex m = 1 - *n;
  ex mu = 1;
  if (!a.is_zero()) {
    auto ia = integrate(GiNaC::normal(a), x);
    if (!ia) return std::nullopt;
    mu = expr::exp_of(-m * *ia);
  }
  auto ib = integrate(GiNaC::normal(m * b * mu), x);
  if (!ib) {
    ib = integrate((m * b * mu).expand(), x);
    if (!ib) return std::nullopt;
  }
  return GiNaC::pow(y, m) * mu - *ib;
}

// Riccati: F = a(x) y^2 + b(x) y + c(x), a != 0, with a particular solution y1 = k x^m
// (m = -2..2, k by undetermined coefficients: the rational roots of the gcd of the
// residual's coefficients). y = y1 + 1/v gives the linear v' = -(2 a y1 + b) v - a.
std::optional<ex> riccati(const ex& F, const symbol& x, const symbol& y) {
  const ex nd = GiNaC::normal(F).numer_denom();
  const ex num = nd.op(0).expand(), den = nd.op(1);
  if (den.has(y) || !num.is_polynomial(y) || num.degree(y) != 2) return std::nullopt;
  const ex a = GiNaC::normal(num.coeff(y, 2) / den), b = GiNaC::normal(num.coeff(y, 1) / den),
           c = GiNaC::normal(num.coeff(y, 0) / den);
  if (c.is_zero()) return std::nullopt;  // Bernoulli
  symbol k("k_riccati");
  for (int m : {-1, 0, 1, -2, 2}) {
    const ex y1 = k * GiNaC::pow(x, m);
    for (const ex& k0 : expr::identity_roots(a * y1 * y1 + b * y1 + c - y1.diff(x), {x}, k)) {
      if (k0.is_zero()) continue;
      const ex p = GiNaC::normal(y1.subs(k == k0));
      symbol v("v_riccati");
      auto lin = linear(GiNaC::normal(-(2 * a * p + b) * v - a), x, v);
      if (lin) return lin->subs(v == 1 / (y - p));
    }
  }
  return std::nullopt;
}

// M dx + N dy = 0 exact: phi = int M dx + int (N - d/dy int M dx) dy.
std::optional<ex> exact(const ex& M, const ex& N, const symbol& x, const symbol& y) {
  if (!expr::vanishes(M.diff(y) - N.diff(x))) return std::nullopt;
  auto im = integrate(M, x);
  if (!im) return std::nullopt;
  ex rest = GiNaC::normal(N - im->diff(y));
  if (rest.has(x)) return std::nullopt;
  auto ir = integrate(rest, y);
  if (!ir) return std::nullopt;
  return *im + *ir;
}

std::optional<ex> integrating_factor(const ex& M, const ex& N, const symbol& x, const symbol& y) {
  ex d = M.diff(y) - N.diff(x);
  if (!N.is_zero()) {
    ex r = GiNaC::normal(d / N);
    if (!r.has(y)) {
      if (auto ir = integrate(r, x)) {
        ex mu = expr::exp_of(*ir);
        if (auto e = exact(GiNaC::normal(mu * M), GiNaC::normal(mu * N), x, y)) return e;
      }
    }
  }
  if (!M.is_zero()) {
    ex r = GiNaC::normal(-d / M);
    if (!r.has(x)) {
      if (auto ir = integrate(r, y)) {
        ex mu = expr::exp_of(*ir);
        if (auto e = exact(GiNaC::normal(mu * M), GiNaC::normal(mu * N), x, y)) return e;
      }
    }
  }
  return std::nullopt;
}

// F(t x, t y) = F(x, y): with y = v x, log x - int dv/(F(1, v) - v).
std::optional<ex> homogeneous(const ex& F, const symbol& x, const symbol& y) {
  symbol t("t_h"), v("v_h");
  if (!expr::vanishes(F.subs(GiNaC::lst{x == t * x, y == t * y}) - F)) return std::nullopt;
  ex g = GiNaC::normal(F.subs(GiNaC::lst{x == 1, y == v}) - v);
  if (g.is_zero()) return std::nullopt;
  auto iv = integrate(GiNaC::normal(1 / g), v);
  if (!iv) return std::nullopt;
  return GiNaC::log(x) - iv->subs(v == y / x);
}

}  // namespace

std::optional<OdeIntegral> ode_first_integral(const GiNaC::ex& Px, const GiNaC::ex& Py,
                                              const GiNaC::symbol& x, const GiNaC::symbol& y) {
  return expr::cas_attempt([&]() -> std::optional<OdeIntegral> {
    if (Py.is_zero()) return OdeIntegral{y, "zero coefficient"};
    if (Px.is_zero()) return OdeIntegral{x, "zero coefficient"};
    const ex F = GiNaC::normal(Py / Px);
    const ex M = -Py, N = Px;  // Px dy - Py dx = 0
    struct Try {
      const char* name;
      std::function<std::optional<ex>()> f;
    };
    const Try tries[] = {
        {"separable", [&] { return separable(F, x, y); }},
        {"linear", [&] { return linear(F, x, y); }},
        {"linear", [&] { return linear(GiNaC::normal(1 / F), y, x); }},
        {"Bernoulli", [&] { return bernoulli(F, x, y); }},
        {"Bernoulli", [&] { return bernoulli(GiNaC::normal(1 / F), y, x); }},
        {"exact", [&] { return exact(M, N, x, y); }},
        {"integrating factor", [&] { return integrating_factor(M, N, x, y); }},
        {"homogeneous", [&] { return homogeneous(F, x, y); }},
        {"Riccati", [&] { return riccati(F, x, y); }},
    };
    for (const auto& t : tries) {
      auto r = t.f();
      if (r && annihilates(*r, Px, Py, x, y)) return OdeIntegral{*r, t.name};
    }
    return std::nullopt;
  });
}

}  // namespace idapbc::integrals
