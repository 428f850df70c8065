// Multiplier combinations and the integration of Pfaffian equations (see multipliers.hpp).
#include "idapbc/integrals/multipliers.hpp"

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/integrals/ode.hpp"
#include "idapbc/integrals/quadrature.hpp"

namespace idapbc::integrals {

namespace {

using GiNaC::ex;
using GiNaC::symbol;

bool depends_on_any(const ex& e, const std::vector<symbol>& x) {
  for (const auto& v : x)
    if (e.has(v)) return true;
  return false;
}

bool exact(const std::vector<ex>& l, const std::vector<symbol>& x) {
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      if (!expr::vanishes(l[i].diff(x[j]) - l[j].diff(x[i]))) return false;
  return true;
}

// phi with d phi = sum l_i dx_i (the form is exact): integrate variable by variable.
std::optional<ex> potential(const std::vector<ex>& l, const std::vector<symbol>& x) {
  ex phi = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const ex rest = GiNaC::normal(l[k] - phi.diff(x[k]));
    if (rest.is_zero()) continue;
    for (std::size_t j = 0; j < k; ++j)
      if (rest.has(x[j])) return std::nullopt;
    auto I = integrate(rest, x[k]);
    if (!I) return std::nullopt;
    phi += *I;
  }
  for (std::size_t k = 0; k < x.size(); ++k)
    if (!expr::vanishes(phi.diff(x[k]) - l[k])) return std::nullopt;
  return phi;
}

// X . curl X of a form in three variables.
ex curl_value(const std::vector<ex>& l, const std::vector<symbol>& x) {
  return l[0] * (l[2].diff(x[1]) - l[1].diff(x[2])) + l[1] * (l[0].diff(x[2]) - l[2].diff(x[0])) +
         l[2] * (l[1].diff(x[0]) - l[0].diff(x[1]));
}

// x_v = (c - B)/A on U = c, if U = A x_v + B with A, B free of x_v.
std::optional<ex> solve_linear(const ex& U, const symbol& v, const symbol& c) {
  const ex A = GiNaC::normal(U.diff(v));
  if (A.is_zero() || A.has(v)) return std::nullopt;
  const ex B = GiNaC::normal(U - A * v);
  if (B.has(v)) return std::nullopt;
  return (c - B) / A;
}

// Sneddon's staged method, holding x[h] fixed; the form is integrable.
std::optional<ex> staged(const std::vector<ex>& l, const std::vector<symbol>& x, std::size_t h) {
  const std::size_t a = h == 0 ? 1 : 0, b = h == 2 ? 1 : 2;
  const ex &P = l[a], &Q = l[b], &R = l[h];
  if (P.is_zero() && Q.is_zero()) return R.is_zero() ? std::nullopt : std::optional<ex>(x[h]);
  // P dx_a + Q dx_b = 0 with x_h a constant: dx_b/dx_a = -P/Q.
  auto r = ode_first_integral(Q, -P, x[a], x[b]);
  if (!r) return std::nullopt;
  symbol c("c_staged");
  for (const ex& U : {r->value, expr::exp_of(r->value)}) {
    const ex mu = !P.is_zero() ? GiNaC::normal(U.diff(x[a]) / P) : GiNaC::normal(U.diff(x[b]) / Q);
    if (mu.is_zero()) continue;
    const ex K = GiNaC::normal(mu * R - U.diff(x[h]));
    if (expr::vanishes(K)) return U;
    // K as a function of (U, x_h).
    for (const symbol& v : {x[b], x[a]}) {
      auto xv = solve_linear(U, v, c);
      if (!xv) continue;
      const ex Kc = GiNaC::normal(K.subs(v == *xv));
      if (Kc.has(x[a]) || Kc.has(x[b])) continue;
      // dc + Kc(c, x_h) dx_h = 0.
      auto s = ode_first_integral(1, -Kc, x[h], c);
      if (!s) continue;
      return s->value.subs(c == U);
    }
  }
  return std::nullopt;
}

// The null vectors lambda(template) of sum lambda_i P_i = 0 (P polynomial in x), the
// template linear in the unknowns `a`; with `exact_only`, also d(lambda . dx) = 0.
std::vector<std::vector<ex>> null_vectors(const std::vector<ex>& tmpl, const std::vector<symbol>& a,
                                          const std::vector<ex>& P, const std::vector<symbol>& x,
                                          bool exact_only) {
  std::vector<ex> conditions;
  ex s = 0;
  for (std::size_t i = 0; i < P.size(); ++i) s += tmpl[i] * P[i];
  conditions.push_back(GiNaC::normal(s).numer().expand());
  if (exact_only)
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = i + 1; j < x.size(); ++j)
        conditions.push_back(GiNaC::normal(tmpl[i].diff(x[j]) - tmpl[j].diff(x[i])).numer().expand());
  // Coefficients of the monomials in x, each linear in a.
  GiNaC::exmap rows;
  for (const ex& e : conditions) {
    const ex terms = GiNaC::is_a<GiNaC::add>(e) ? e : GiNaC::lst{e};
    for (std::size_t t = 0; t < terms.nops(); ++t) {
      ex mono = 1, rest = 1;
      const ex& term = terms.op(t);
      const ex fs = GiNaC::is_a<GiNaC::mul>(term) ? term : GiNaC::lst{term};
      for (std::size_t k = 0; k < fs.nops(); ++k) (depends_on_any(fs.op(k), x) ? mono : rest) *= fs.op(k);
      rows[mono] += rest;
    }
  }
  GiNaC::lst eqs, unknowns;
  for (const auto& u : a) unknowns.append(u);
  for (const auto& [m, c] : rows) {
    const ex cc = c.expand();
    if (!cc.is_zero()) eqs.append(cc == 0);
  }
  ex sol = GiNaC::lst{};
  if (eqs.nops() > 0) {
    const auto solved = expr::cas_attempt([&] { return GiNaC::lsolve(eqs, unknowns); });
    if (!solved || solved->nops() == 0) return {};
    sol = *solved;
  }
  std::vector<ex> general;
  for (const auto& t : tmpl) general.push_back(t.subs(sol, GiNaC::subs_options::no_pattern));
  std::vector<std::vector<ex>> out;
  for (const auto& f : a) {
    bool free = false;
    for (const auto& g : general) free = free || g.has(f);
    if (!free) continue;
    GiNaC::exmap pick;
    for (const auto& g : a) pick[g] = g == f ? 1 : 0;
    std::vector<ex> l;
    bool zero = true;
    for (const auto& g : general) {
      l.push_back(GiNaC::normal(g.subs(pick, GiNaC::subs_options::no_pattern)));
      zero = zero && l.back().is_zero();
    }
    if (!zero) out.push_back(std::move(l));
  }
  return out;
}

}  // namespace

std::optional<PfaffianIntegral> integrate_pfaffian(const std::vector<GiNaC::ex>& lambda,
                                                   const std::vector<GiNaC::symbol>& x) {
  return expr::cas_attempt([&]() -> std::optional<PfaffianIntegral> {
    if (exact(lambda, x)) {
      auto phi = potential(lambda, x);
      if (!phi || !depends_on_any(*phi, x)) return std::nullopt;
      return PfaffianIntegral{*phi, "exact", lambda};
    }
    if (x.size() != 3) return std::nullopt;
    const ex curl = GiNaC::normal(curl_value(lambda, x));
    if (!expr::vanishes(curl)) return std::nullopt;
    for (std::size_t h = 3; h-- > 0;) {
      auto phi = staged(lambda, x, h);
      if (!phi || !depends_on_any(*phi, x)) continue;
      // grad phi parallel to lambda: lambda x grad phi = 0.
      std::vector<ex> g;
      for (const auto& v : x) g.push_back(phi->diff(v));
      bool parallel = true;
      for (std::size_t i = 0; i < 3 && parallel; ++i) {
        const std::size_t j = (i + 1) % 3;
        parallel = expr::vanishes(lambda[i] * g[j] - lambda[j] * g[i]);
      }
      if (parallel)
        return PfaffianIntegral{*phi, "integrable (curl test 0), Sneddon's staged method holding " +
                                          x[h].get_name() + " fixed",
                                lambda};
    }
    return std::nullopt;
  });
}

std::vector<PfaffianIntegral> multiplier_invariants(const Operator& op,
                                                    const std::vector<GiNaC::symbol>& x,
                                                    const Deadline& deadline) {
  std::vector<PfaffianIntegral> out;
  const std::size_t n = x.size();
  if (n < 2) return out;
  GiNaC::lst vars;
  for (const auto& v : x) vars.append(v);
  // Polynomial coefficients over a common denominator.
  std::vector<ex> P;
  ex L = 1;
  // False when a coefficient is no rational function of x (or GiNaC gives up on it).
  auto over_common_denominator = [&] {
    std::vector<ex> num, den;
    for (const auto& c : op.coefficients) {
      const ex nd = GiNaC::normal(c).numer_denom();
      if (!nd.op(0).is_polynomial(vars) || !nd.op(1).is_polynomial(vars)) return false;
      num.push_back(nd.op(0));
      den.push_back(nd.op(1));
    }
    GiNaC::exmap repl;
    for (const auto& d : den) L = GiNaC::lcm(L, d.to_rational(repl));
    L = L.subs(repl, GiNaC::subs_options::no_pattern);
    for (std::size_t i = 0; i < n; ++i) P.push_back(GiNaC::normal(num[i] * L / den[i]));
    return true;
  };
  if (!expr::cas_attempt(over_common_denominator).value_or(false)) return out;
  auto offer = [&](const PfaffianIntegral& r) {
    ex Xphi = 0;
    for (std::size_t i = 0; i < n; ++i) Xphi += op.coefficients[i] * r.value.diff(x[i]);
    if (expr::vanishes(Xphi)) out.push_back(r);
  };
  // Family 1: lambda_i = c_i / x_i + d_i (always exact: logarithms and linear terms).
  {
    std::vector<symbol> a;
    std::vector<ex> tmpl;
    for (std::size_t i = 0; i < n; ++i) {
      a.emplace_back("c_m" + std::to_string(i));
      a.emplace_back("d_m" + std::to_string(i));
      tmpl.push_back(a[2 * i] / x[i] + a[2 * i + 1]);
    }
    deadline.check();
    for (const auto& l : null_vectors(tmpl, a, P, x, false)) {
      // Only those with a logarithmic part; the linear ones are the ansatz's.
      bool log_part = false;
      for (std::size_t i = 0; i < n; ++i) log_part = log_part || l[i].has(x[i]);
      if (!log_part) continue;
      if (auto r = integrate_pfaffian(l, x)) offer(*r);
    }
  }
  // Family 2 (three variables): lambda_i of degree <= 1, integrable but not exact forms.
  if (n == 3) {
    std::vector<symbol> a;
    std::vector<ex> tmpl;
    for (std::size_t i = 0; i < n; ++i) {
      a.emplace_back("a_m" + std::to_string(i) + "_0");
      ex t = a.back();
      for (std::size_t j = 0; j < n; ++j) {
        a.emplace_back("a_m" + std::to_string(i) + "_" + std::to_string(j + 1));
        t += a.back() * x[j];
      }
      tmpl.push_back(t);
    }
    deadline.check();
    const auto V = null_vectors(tmpl, a, P, x, false);
    auto attempt = [&](const std::vector<ex>& l) {
      deadline.check();
      if (exact(l, x)) return;  // polynomial potentials: the ansatz finds them
      if (auto r = integrate_pfaffian(l, x)) offer(*r);
    };
    for (const auto& l : V) attempt(l);
    // A basis vector of the null space may mix an integrable form with exact ones; on a
    // pencil v + t w the curl test is a polynomial identity quadratic in t: its rational
    // roots give the integrable members.
    if (out.empty() && V.size() <= 4)
      for (std::size_t i = 0; i < V.size(); ++i)
        for (std::size_t j = 0; j < V.size(); ++j) {
          if (i == j) continue;
          symbol t("t_pencil");
          std::vector<ex> l;
          for (std::size_t k = 0; k < n; ++k) l.push_back(V[i][k] + t * V[j][k]);
          for (const ex& t0 : expr::identity_roots(curl_value(l, x), x, t)) {
            std::vector<ex> l0;
            for (const auto& e : l) l0.push_back(GiNaC::normal(e.subs(t == t0)));
            attempt(l0);
          }
          if (!out.empty()) return out;
        }
  }
  return out;
}

}  // namespace idapbc::integrals
