// The symbolic conditions of assignability (see conditions.hpp).
#include "conditions.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "dense.hpp"
#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/expr/linear.hpp"
#include "idapbc/expr/print.hpp"
#include "landscape.hpp"

namespace idapbc::control::detail {

namespace {

using GiNaC::ex;

constexpr std::size_t kMaxEntry = 3000;  // tree size of an entry beyond which no condition is derived

bool in(const std::vector<GiNaC::symbol>& v, const ex& s) {
  return std::any_of(v.begin(), v.end(), [&](const GiNaC::symbol& x) { return GiNaC::ex(x).is_equal(s); });
}

// Positive wherever it is defined and real: a positive number, exp, a symbol assumed positive,
// an even power, a root of something positive, products and sums of such.
bool surely_positive(const ex& f, const std::vector<GiNaC::symbol>& positive) {
  if (GiNaC::is_a<GiNaC::numeric>(f)) return GiNaC::ex_to<GiNaC::numeric>(f).is_positive();
  if (GiNaC::is_a<GiNaC::symbol>(f)) return in(positive, f);
  if (GiNaC::is_exactly_a<GiNaC::function>(f) && GiNaC::ex_to<GiNaC::function>(f).get_name() == "exp") return true;
  if (GiNaC::is_a<GiNaC::power>(f)) {
    const ex e = f.op(1);
    if (GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_even()) return true;
    if (GiNaC::is_a<GiNaC::numeric>(e) && !GiNaC::ex_to<GiNaC::numeric>(e).is_integer()) return true;  // a root
    return surely_positive(f.op(0), positive);
  }
  if (GiNaC::is_a<GiNaC::mul>(f) || GiNaC::is_a<GiNaC::add>(f)) {
    for (std::size_t i = 0; i < f.nops(); ++i)
      if (!surely_positive(f.op(i), positive)) return false;
    return true;
  }
  return false;
}

// The factors of a product, nested products opened (collect_common_factors leaves some).
void flatten(const ex& f, std::vector<ex>& out) {
  if (!GiNaC::is_a<GiNaC::mul>(f)) {
    out.push_back(f);
    return;
  }
  for (std::size_t i = 0; i < f.nops(); ++i) flatten(f.op(i), out);
}

// e without its positive factors, and its sign folded in: sign(result) = sign(e).
ex essential(const ex& e, const std::vector<GiNaC::symbol>& positive) {
  const ex nd = GiNaC::numer_denom(GiNaC::normal(e));
  auto part = [&](ex f) {
    // The common factors of the terms first (cheap, and exp(...) or a constant often is one),
    // then a factorization of what is left when it is small.
    f = GiNaC::collect_common_factors(f);
    if (expr::tree_size(f, 2000) < 2000)
      if (auto g = expr::cas_attempt([&] { return GiNaC::factor(f); })) f = *g;
    ex kept = 1;
    std::vector<ex> factors;
    flatten(f, factors);
    for (const ex& x : factors) {
      if (GiNaC::is_a<GiNaC::numeric>(x)) {
        if (GiNaC::ex_to<GiNaC::numeric>(x).is_negative()) kept = -kept;
        continue;
      }
      if (!surely_positive(x, positive)) kept *= x;
    }
    return kept;
  };
  // A product's numeric coefficient (GiNaC may pull one out of the factors as they multiply)
  // only keeps its sign.
  std::vector<ex> factors;
  flatten(part(nd.op(0)) * part(nd.op(1)), factors);
  ex out = 1;
  for (const ex& x : factors)
    out *= GiNaC::is_a<GiNaC::numeric>(x) ? ex(GiNaC::ex_to<GiNaC::numeric>(x).is_negative() ? -1 : 1) : x;
  return out;
}

// "c3 < -0.9" when e (> 0) is linear in one symbol with numeric coefficients.
std::string bound_of(const ex& e, const std::vector<GiNaC::symbol>& keep) {
  std::vector<GiNaC::symbol> present;
  for (const auto& s : keep)
    if (e.has(s)) present.push_back(s);
  if (present.size() != 1) return "";
  const ex x = e.expand();
  if (!x.is_polynomial(present[0]) || x.degree(present[0]) != 1) return "";
  const ex a = x.coeff(present[0], 1), b = x.coeff(present[0], 0);
  if (!GiNaC::is_a<GiNaC::numeric>(a) || !GiNaC::is_a<GiNaC::numeric>(b)) return "";
  const double av = GiNaC::ex_to<GiNaC::numeric>(a).to_double(), bv = GiNaC::ex_to<GiNaC::numeric>(b).to_double();
  return fmt::format("{} {} {:.6g}", present[0].get_name(), av > 0 ? ">" : "<", -bv / av);
}

bool symbolically_zero(const ex& e) {
  const auto ev = expr::zero_evidence(e);
  return ev && *ev == Evidence::symbolic;
}

std::string names(const std::vector<GiNaC::symbol>& keep) {
  std::vector<std::string> n;
  for (const auto& s : keep) n.push_back(s.get_name());
  return n.empty() ? "the parameters" : fmt::format("{}", fmt::join(n, ", "));
}

bool too_large(const std::vector<std::vector<ex>>& m) {
  for (const auto& r : m)
    for (const ex& e : r)
      if (expr::tree_size(e, kMaxEntry) >= kMaxEntry) return true;
  return false;
}

}  // namespace

Analysis analyse(const Shaping& s, const GiNaC::matrix* Md, const std::vector<GiNaC::symbol>& keep,
                 const std::vector<GiNaC::symbol>& positive, const Deadline& deadline) {
  Analysis out;
  GiNaC::exmap values;
  for (const auto& [p, v] : s.parameters)
    if (!in(keep, p) && GiNaC::is_a<GiNaC::numeric>(v)) values[p] = exact(GiNaC::ex_to<GiNaC::numeric>(v));
  const Pieces p = pieces(s, Md, values, deadline);
  const std::size_t n = p.g0.size(), k = p.Jx.size();
  if (too_large(p.Jx) || too_large(p.HE) || too_large(p.Md)) return out;
  const std::string all = names(keep);
  auto add = [&](const ex& e, Condition::Relation rel, const std::string& what) {
    deadline.check();
    ex c = rel == Condition::Relation::zero ? GiNaC::numer(GiNaC::normal(e)) : essential(e, positive);
    if (GiNaC::is_a<GiNaC::numeric>(c)) {
      const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(c);
      const bool holds = rel == Condition::Relation::zero ? v.is_zero() : v.is_positive();
      if (!holds && out.proof.empty())
        out.proof = fmt::format("{} is {} for every value of {}", what,
                                rel == Condition::Relation::zero ? "nonzero" : (v.is_zero() ? "zero" : "negative"), all);
      return;  // decided: no condition to state
    }
    for (auto& earlier : out.conditions)  // the same condition from another minor: said once
      if (earlier.relation == rel && symbolically_zero(earlier.expression - c)) return;
    Condition cond{c, rel, what, rel == Condition::Relation::positive ? bound_of(c, keep) : "", std::nullopt};
    if (auto v = expr::evaluate(c, s.parameters))
      cond.holds = rel == Condition::Relation::zero ? std::abs(*v) < 1e-12 : *v > 0;
    out.conditions.push_back(std::move(cond));
  };
  expr::cas_attempt([&] {
    // M_d(q*): its leading minors positive.
    if (!p.Md.empty()) {
      GiNaC::matrix M(static_cast<unsigned>(p.Md.size()), static_cast<unsigned>(p.Md.size()));
      for (unsigned i = 0; i < M.rows(); ++i)
        for (unsigned j = 0; j < M.cols(); ++j) M(i, j) = GiNaC::normal(p.Md[i][j]);
      for (unsigned r = 1; r <= M.rows(); ++r) {
        GiNaC::matrix L(r, r);
        for (unsigned i = 0; i < r; ++i)
          for (unsigned j = 0; j < r; ++j) L(i, j) = M(i, j);
        add(expr::determinant(L), Condition::Relation::positive, fmt::format("M_d(q*) (leading minor {} of {})", r, M.rows()));
      }
    }
    // The gradient of Phi at xi*: (Jx Jx') a = -Jx g0; the residual g0 + Jx' a must vanish.
    GiNaC::matrix J(static_cast<unsigned>(k), static_cast<unsigned>(n)), g(static_cast<unsigned>(n), 1);
    for (unsigned i = 0; i < n; ++i) {
      g(i, 0) = p.g0[i];
      for (unsigned l = 0; l < k; ++l) J(l, i) = p.Jx[l][i];
    }
    std::vector<ex> a(k, 0);
    if (k > 0) {
      GiNaC::matrix JJ = J.mul(J.transpose()), rhs = J.mul(g).mul_scalar(-1);
      GiNaC::matrix vars(static_cast<unsigned>(k), 1);
      std::vector<GiNaC::symbol> as;
      for (unsigned l = 0; l < k; ++l) {
        as.emplace_back();
        vars(l, 0) = as.back();
      }
      const GiNaC::matrix sol = JJ.solve(vars, rhs);
      for (unsigned l = 0; l < k; ++l) a[l] = GiNaC::normal(sol(l, 0));
      for (unsigned l = 0; l < k; ++l)
        for (const auto& v : as)
          if (a[l].has(v)) return;  // Jx rank deficient: not the case this test covers
    }
    for (unsigned i = 0; i < n; ++i) {
      ex r = p.g0[i];
      for (unsigned l = 0; l < k; ++l) r += p.Jx[l][i] * a[l];
      if (!symbolically_zero(r)) add(r, Condition::Relation::zero, fmt::format("grad H_d(x*) (component {})", i + 1));
    }
    // The bordered Hessian: the coordinates reordered so that the first k columns of Jx are
    // independent, then the leading minors of order 2k+1 ... k+n, of sign (-1)^k.
    std::vector<unsigned> order, rest;
    for (unsigned c = 0; c < n; ++c) {
      if (order.size() == k) {
        rest.push_back(c);
        continue;
      }
      GiNaC::matrix sub(static_cast<unsigned>(k), static_cast<unsigned>(order.size() + 1));
      for (unsigned l = 0; l < k; ++l) {
        for (unsigned j = 0; j < order.size(); ++j) sub(l, j) = J(l, order[j]);
        sub(l, static_cast<unsigned>(order.size())) = J(l, c);
      }
      (expr::rank(sub) == order.size() + 1 ? order : rest).push_back(c);
    }
    if (order.size() < k) return;
    order.insert(order.end(), rest.begin(), rest.end());
    const unsigned N = static_cast<unsigned>(k + n);
    GiNaC::matrix Bb(N, N);
    for (unsigned i = 0; i < n; ++i) {
      for (unsigned l = 0; l < k; ++l) Bb(l, k + i) = Bb(k + i, l) = J(l, order[i]);
      for (unsigned j = 0; j < n; ++j) {
        ex b = p.HE[order[i]][order[j]];
        for (unsigned l = 0; l < k; ++l) b += a[l] * p.Hxi[l][order[i]][order[j]];
        Bb(k + i, k + j) = GiNaC::normal(b);  // once, not in every minor that holds it
      }
    }
    const int sign = k % 2 == 0 ? 1 : -1;
    for (unsigned r = static_cast<unsigned>(k) + 1; r <= n; ++r) {
      GiNaC::matrix L(static_cast<unsigned>(k) + r, static_cast<unsigned>(k) + r);
      for (unsigned i = 0; i < L.rows(); ++i)
        for (unsigned j = 0; j < L.cols(); ++j) L(i, j) = Bb(i, j);
      const ex d = sign * expr::determinant(L);
      const std::string what = fmt::format("the Hessian of H_d at x* on the directions Phi cannot shape (bordered minor {} of {})",
                                           r - k, n - k);
      if (r == n && symbolically_zero(d)) {
        if (out.proof.empty())
          out.proof = fmt::format("the Hessian of H_d at x* restricted to the kernel of the invariants' Jacobian "
                                  "is singular for every value of {} (its bordered determinant vanishes identically)",
                                  all);
        continue;
      }
      add(d, Condition::Relation::positive, what);
    }
  });
  return out;
}

}  // namespace idapbc::control::detail
