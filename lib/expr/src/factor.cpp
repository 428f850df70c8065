// Factorization with weighted homogeneities taken out (see factor.hpp).
#include "idapbc/expr/factor.hpp"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

namespace idapbc::expr {

namespace {

using GiNaC::ex;
using GiNaC::numeric;

using Exponents = std::vector<int>;
using Terms = std::vector<std::pair<numeric, Exponents>>;

// The terms of the expanded polynomial p in `vars`, as coefficients and exponent vectors;
// false if p is not such a polynomial with rational coefficients.
bool terms_of(const ex& p, const std::vector<ex>& vars, Terms& out) {
  const std::size_t n = vars.size();
  for (std::size_t i = 0; i < (GiNaC::is_a<GiNaC::add>(p) ? p.nops() : 1); ++i) {
    const ex t = GiNaC::is_a<GiNaC::add>(p) ? p.op(i) : p;
    numeric c = 1;
    Exponents a(n, 0);
    for (std::size_t j = 0; j < (GiNaC::is_a<GiNaC::mul>(t) ? t.nops() : 1); ++j) {
      const ex f = GiNaC::is_a<GiNaC::mul>(t) ? t.op(j) : t;
      if (GiNaC::is_a<numeric>(f)) {
        if (!GiNaC::ex_to<numeric>(f).is_rational()) return false;
        c *= GiNaC::ex_to<numeric>(f);
        continue;
      }
      ex base = f;
      int k = 1;
      if (GiNaC::is_a<GiNaC::power>(f)) {
        if (!GiNaC::is_a<numeric>(f.op(1)) || !GiNaC::ex_to<numeric>(f.op(1)).is_pos_integer()) return false;
        base = f.op(0);
        k = GiNaC::ex_to<numeric>(f.op(1)).to_int();
      }
      std::size_t v = 0;
      while (v < n && !vars[v].is_equal(base)) ++v;
      if (v == n) return false;
      a[v] += k;
    }
    out.emplace_back(c, std::move(a));
  }
  return true;
}

ex monomial(const std::vector<ex>& vars, const Exponents& a) {
  ex m = 1;
  for (std::size_t v = 0; v < vars.size(); ++v)
    if (a[v] != 0) m *= GiNaC::pow(vars[v], a[v]);
  return m;
}

// A weight vector w (integers) under which every term has the same weight w . a, with
// w[v] = 1 at some variable v (returned), the first such in the null space's basis; nullopt if
// the terms have no such homogeneity.
std::optional<std::pair<std::vector<numeric>, std::size_t>> unit_weight(const Terms& terms, std::size_t n) {
  std::vector<std::vector<numeric>> rows;
  for (std::size_t i = 1; i < terms.size(); ++i) {
    std::vector<numeric> r(n);
    for (std::size_t v = 0; v < n; ++v) r[v] = terms[i].second[v] - terms[0].second[v];
    rows.push_back(std::move(r));
  }
  std::vector<std::size_t> pivots;  // pivot column of row k (reduced row echelon form)
  for (std::size_t col = 0; col < n && pivots.size() < rows.size(); ++col) {
    const std::size_t rank = pivots.size();
    std::size_t at = rank;
    while (at < rows.size() && rows[at][col].is_zero()) ++at;
    if (at == rows.size()) continue;
    std::swap(rows[rank], rows[at]);
    const numeric inv = rows[rank][col].inverse();
    for (auto& x : rows[rank]) x *= inv;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (r == rank || rows[r][col].is_zero()) continue;
      const numeric f = rows[r][col];
      for (std::size_t v = 0; v < n; ++v) rows[r][v] -= f * rows[rank][v];
    }
    pivots.push_back(col);
  }
  std::vector<bool> is_pivot(n, false);
  for (std::size_t c : pivots) is_pivot[c] = true;
  for (std::size_t f = 0; f < n; ++f) {
    if (is_pivot[f]) continue;
    // The basis vector of free column f, scaled to coprime integers.
    std::vector<numeric> w(n, 0);
    w[f] = 1;
    for (std::size_t k = 0; k < pivots.size(); ++k) w[pivots[k]] = -rows[k][f];
    numeric den = 1, num = 0;
    for (const auto& x : w) den = GiNaC::lcm(den, x.denom());
    for (auto& x : w) x *= den, num = GiNaC::gcd(num, x);
    for (auto& x : w) x /= num;
    for (std::size_t v = 0; v < n; ++v)
      if (abs(w[v]) == 1) {
        if (w[v] < 0)
          for (auto& x : w) x = -x;
        return std::make_pair(w, v);
      }
  }
  return std::nullopt;
}

// The factorization of p (expanded, a polynomial in `vars` with rational coefficients, terms
// `terms`): its monomial content, then, for a homogeneity with a unit weight at v, the
// factorization of p(v = 1) (recursively), each factor made homogeneous again by the powers of
// v whose lowest exponent is zero; GiNaC::factor on what is left.
std::optional<ex> factored(const ex& p, const std::vector<ex>& vars, Terms terms) {
  const std::size_t n = vars.size();
  Exponents low = terms.front().second;
  for (const auto& t : terms)
    for (std::size_t v = 0; v < n; ++v) low[v] = std::min(low[v], t.second[v]);
  const ex content = monomial(vars, low);
  ex rest = 0;
  for (auto& [c, a] : terms) {
    for (std::size_t v = 0; v < n; ++v) a[v] -= low[v];
    rest += c * monomial(vars, a);
  }
  const auto unit = terms.size() > 1 ? unit_weight(terms, n) : std::nullopt;
  if (!unit) return content * GiNaC::factor(rest);
  const auto& [w, at] = *unit;
  // p(v = 1): the same terms without v (no two of them fall together, they differ in weight).
  std::vector<ex> fewer = vars;
  fewer.erase(fewer.begin() + static_cast<long>(at));
  Terms reduced_terms;
  ex reduced = 0;
  for (const auto& [c, a] : terms) {
    Exponents b = a;
    b.erase(b.begin() + static_cast<long>(at));
    reduced += c * monomial(fewer, b);
    reduced_terms.emplace_back(c, std::move(b));
  }
  const auto f = factored(reduced, fewer, std::move(reduced_terms));
  if (!f) return std::nullopt;
  ex out = content;
  for (std::size_t i = 0; i < (GiNaC::is_a<GiNaC::mul>(*f) ? f->nops() : 1); ++i) {
    const ex g = GiNaC::is_a<GiNaC::mul>(*f) ? f->op(i) : *f;
    if (GiNaC::is_a<numeric>(g)) {
      out *= g;
      continue;
    }
    ex base = g, k = 1;
    if (GiNaC::is_a<GiNaC::power>(g)) base = g.op(0), k = g.op(1);
    Terms gt;
    if (!terms_of(base.expand(), vars, gt)) return std::nullopt;
    std::vector<numeric> weight;
    numeric top = 0;
    for (const auto& [c, a] : gt) {
      numeric s = 0;
      for (std::size_t v = 0; v < n; ++v) s += w[v] * a[v];
      weight.push_back(s);
      if (weight.size() == 1 || s > top) top = s;
    }
    ex h = 0;
    for (std::size_t j = 0; j < gt.size(); ++j)
      h += gt[j].first * monomial(vars, gt[j].second) * GiNaC::pow(vars[at], top - weight[j]);
    out *= GiNaC::pow(h, k);
  }
  return out;
}

}  // namespace

std::optional<ex> factor_weighted(const ex& p0) {
  const ex p = p0.expand();
  if (!GiNaC::is_a<GiNaC::add>(p)) return std::nullopt;
  GiNaC::exset symbols;
  for (GiNaC::const_preorder_iterator it = p.preorder_begin(); it != p.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) symbols.insert(*it);
  const std::vector<ex> vars(symbols.begin(), symbols.end());
  Terms terms;
  if (vars.empty() || !terms_of(p, vars, terms)) return std::nullopt;
  bool content = false;
  for (std::size_t v = 0; v < vars.size() && !content; ++v)
    content = std::all_of(terms.begin(), terms.end(), [&](const auto& t) { return t.second[v] > 0; });
  if (!content && !unit_weight(terms, vars.size())) return std::nullopt;  // nothing to take out
  const auto f = factored(p, vars, std::move(terms));
  if (!f || !(f->expand() - p).is_zero()) return std::nullopt;
  return f;
}

ex factor(const ex& p) {
  if (auto f = factor_weighted(p)) return *f;
  return GiNaC::factor(p);
}

}  // namespace idapbc::expr
