// Factorization with weighted homogeneities taken out (see factor.hpp).
#include "idapbc/expr/factor.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "idapbc/expr/algebra.hpp"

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

// A weight vector w (integers) with w . r = 0 for every row r, with w[v] = 1 at some variable
// v (returned) where `allowed` (all when empty), the first such in the null space's basis;
// nullopt if there is none.
std::optional<std::pair<std::vector<numeric>, std::size_t>> unit_weight_of_rows(std::vector<std::vector<numeric>> rows,
                                                                                 std::size_t n,
                                                                                 const std::vector<bool>& allowed = {}) {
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
      if (abs(w[v]) == 1 && (allowed.empty() || allowed[v])) {
        if (w[v] < 0)
          for (auto& x : w) x = -x;
        return std::make_pair(w, v);
      }
  }
  return std::nullopt;
}

// A weight vector under which every term has the same weight w . a (see unit_weight_of_rows).
std::optional<std::pair<std::vector<numeric>, std::size_t>> unit_weight(const Terms& terms, std::size_t n) {
  std::vector<std::vector<numeric>> rows;
  for (std::size_t i = 1; i < terms.size(); ++i) {
    std::vector<numeric> r(n);
    for (std::size_t v = 0; v < n; ++v) r[v] = terms[i].second[v] - terms[0].second[v];
    rows.push_back(std::move(r));
  }
  return unit_weight_of_rows(std::move(rows), n);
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


namespace {

// What normal_weighted treats as a variable besides symbols: anything that is not a sum, a
// product, an integer power, a symbol or a number (sin q, an unknown's call, a radical, ...).
bool is_atom(const ex& e) {
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e) || GiNaC::is_a<GiNaC::symbol>(e) ||
      GiNaC::is_a<numeric>(e))
    return false;
  return !(GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<numeric>(e.op(1)) &&
           GiNaC::ex_to<numeric>(e.op(1)).is_integer());
}

// The variables of e (symbols and atoms), the symbols inside atoms (`inside`: never set to 1),
// and whether an atom is a radical (`radical`: a power that could fall together with another
// variable, as sqrt(x)^2 with x).
void collect_variables(const ex& e, GiNaC::exset& vars, GiNaC::exset& inside, bool& radical) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    vars.insert(e);
  } else if (is_atom(e)) {
    vars.insert(e);
    radical = radical || GiNaC::is_a<GiNaC::power>(e);
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it)) inside.insert(*it);
  } else if (!GiNaC::is_a<numeric>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i) collect_variables(e.op(i), vars, inside, radical);
  }
}

// A linear form in the variables' weights, integer coefficients (exponents add up).
using Form = std::vector<long>;

// The weight of e as a linear form L in the weights w of the variables (weight(e) = L . w),
// every sum's terms required to weigh the same: a row L(term) - L(first term) for each, in
// `rows` (each row once: the null space is what counts). Shared subexpressions are weighed once
// (kept alive in `seen`: op() of a sum or a product may build a new object each time, whose
// address a later one could take). `overflow`: an exponent too large for the forms.
struct Weigher {
  const std::vector<ex>& vars;
  std::set<Form>& rows;
  std::map<const GiNaC::basic*, std::pair<ex, Form>> seen;
  bool overflow = false;

  Form operator()(const ex& e) {
    const std::size_t n = vars.size();
    if (GiNaC::is_a<numeric>(e)) return Form(n, 0);
    if (GiNaC::is_a<GiNaC::symbol>(e) || is_atom(e)) {
      Form l(n, 0);
      for (std::size_t v = 0; v < n; ++v)
        if (vars[v].is_equal(e)) l[v] = 1;
      return l;
    }
    const GiNaC::basic* key = &GiNaC::ex_to<GiNaC::basic>(e);
    if (auto it = seen.find(key); it != seen.end()) return it->second.second;
    Form l(n, 0);
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const numeric k = GiNaC::ex_to<numeric>(e.op(1));
      l = (*this)(e.op(0));
      if (GiNaC::abs(k) > numeric(1L << 20)) overflow = true;
      const long kk = overflow ? 0 : k.to_long();
      for (auto& x : l) {
        if (x > (1L << 40) || x < -(1L << 40)) overflow = true;
        x *= kk;
      }
    } else if (GiNaC::is_a<GiNaC::mul>(e)) {
      for (std::size_t i = 0; i < e.nops(); ++i) {
        const Form f = (*this)(e.op(i));
        for (std::size_t v = 0; v < n; ++v) {
          l[v] += f[v];
          if (l[v] > (1L << 50) || l[v] < -(1L << 50)) overflow = true;
        }
      }
    } else {  // a sum
      l = (*this)(e.op(0));
      for (std::size_t i = 1; i < e.nops(); ++i) {
        Form f = (*this)(e.op(i));
        if (f == l) continue;
        for (std::size_t v = 0; v < n; ++v) f[v] -= l[v];
        rows.insert(std::move(f));
      }
    }
    seen.emplace(key, std::make_pair(e, l));
    return l;
  }
};

// p (a polynomial in vars with rational coefficients) made weighted-homogeneous by the powers
// of vars[at] whose lowest exponent is zero; its weight in `top`.
std::optional<ex> homogenized(const ex& p, const std::vector<ex>& vars, const std::vector<numeric>& w,
                              std::size_t at, numeric& top) {
  Terms terms;
  if (!terms_of(p.expand(), vars, terms)) return std::nullopt;
  std::vector<numeric> weight;
  for (const auto& [c, a] : terms) {
    numeric s = 0;
    for (std::size_t v = 0; v < vars.size(); ++v) s += w[v] * a[v];
    weight.push_back(s);
    if (weight.size() == 1 || s > top) top = s;
  }
  ex h = 0;
  for (std::size_t j = 0; j < terms.size(); ++j)
    h += terms[j].first * monomial(vars, terms[j].second) * GiNaC::pow(vars[at], top - weight[j]);
  return h;
}

// A normal form in one variable fewer made homogeneous again factor by factor (GiNaC keeps a
// normal form's denominator factored: the structure is kept), its weight added to `total`.
std::optional<ex> homogenized_factors(const ex& f, const std::vector<ex>& vars, const std::vector<numeric>& w,
                                      std::size_t at, numeric& total) {
  GiNaC::exvector out;
  for (std::size_t i = 0; i < (GiNaC::is_a<GiNaC::mul>(f) ? f.nops() : 1); ++i) {
    const ex g = GiNaC::is_a<GiNaC::mul>(f) ? f.op(i) : f;
    if (GiNaC::is_a<numeric>(g)) {
      out.push_back(g);
      continue;
    }
    ex base = g;
    numeric k = 1;
    if (GiNaC::is_a<GiNaC::power>(g) && GiNaC::is_a<numeric>(g.op(1)) && GiNaC::ex_to<numeric>(g.op(1)).is_integer())
      base = g.op(0), k = GiNaC::ex_to<numeric>(g.op(1));
    numeric top = 0;
    const auto h = homogenized(base, vars, w, at, top);
    if (!h) return std::nullopt;
    out.push_back(GiNaC::pow(*h, k));
    total += k * top;
  }
  return GiNaC::mul(out);
}

}  // namespace

std::optional<ex> normal_weighted(const ex& e, std::size_t min_size) {
  GiNaC::exset found, inside;
  bool radical = false;
  collect_variables(e, found, inside, radical);
  if (found.empty() || radical) return std::nullopt;
  const std::vector<ex> vars(found.begin(), found.end());
  const std::size_t n = vars.size();
  std::set<Form> forms;
  Weigher weigh{vars, forms, {}};
  const Form delta_form = weigh(e);
  if (forms.empty() || weigh.overflow) return std::nullopt;  // no sum of two weights: nothing to gain
  std::vector<std::vector<numeric>> rows;
  for (const Form& f : forms) rows.emplace_back(f.begin(), f.end());
  std::vector<bool> allowed(n);
  for (std::size_t v = 0; v < n; ++v) allowed[v] = GiNaC::is_a<GiNaC::symbol>(vars[v]) && !inside.count(vars[v]);
  const auto unit = unit_weight_of_rows(std::move(rows), n, allowed);
  if (!unit) return std::nullopt;
  const auto& [w, at] = *unit;
  numeric delta = 0;
  for (std::size_t v = 0; v < n; ++v) delta += numeric(delta_form[v]) * w[v];
  // e(x) = v^delta e(v = 1)(x_i v^-w_i), and the normal form of e(v = 1) made homogeneous again
  // has no common factor (nor one v, whose lowest exponents are zero).
  const ex smaller = e.subs(vars[at] == 1, GiNaC::subs_options::no_pattern);
  const ex reduced = reduced_fraction(smaller, min_size);
  numeric weight = 0;
  const auto h = homogenized_factors(reduced, vars, w, at, weight);
  if (!h) return std::nullopt;
  const numeric shift = delta - weight;
  if (!shift.is_integer()) return std::nullopt;  // not expected: the weights are integers
  return *h * GiNaC::pow(vars[at], shift);
}

ex reduced_fraction(const ex& e, std::size_t min_size) {
  if (tree_size(e, min_size) < min_size) return GiNaC::normal(e);
  if (auto n = normal_weighted(e, min_size)) return *n;
  return GiNaC::normal(e);
}

namespace {

// GiNaC's get_first_symbol: the first symbol met in the operands of sums and products and in
// the bases of powers.
bool first_symbol(const ex& e, ex& x) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    x = e;
    return true;
  }
  if (GiNaC::is_exactly_a<GiNaC::add>(e) || GiNaC::is_exactly_a<GiNaC::mul>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i)
      if (first_symbol(e.op(i), x)) return true;
  } else if (GiNaC::is_exactly_a<GiNaC::power>(e)) {
    return first_symbol(e.op(0), x);
  }
  return false;
}

// GiNaC's divide(a, y, q, false), step for step in what it builds.
bool symbol_quotient(const ex& a, const ex& y, ex& q) {
  if (a.is_zero()) {
    q = 0;
    return true;
  }
  if (GiNaC::is_exactly_a<GiNaC::numeric>(a)) return false;
  if (a.is_equal(y)) {
    q = 1;
    return true;
  }
  if (GiNaC::is_exactly_a<GiNaC::mul>(a)) {
    // The first factor y divides, divided (GiNaC goes on to the expansion when none does,
    // whose division then fails: y is prime).
    for (std::size_t i = 0; i < a.nops(); ++i) {
      ex r;
      if (!symbol_quotient(a.op(i), y, r)) continue;
      GiNaC::exvector v;
      for (std::size_t j = 0; j < a.nops(); ++j) v.push_back(j == i ? r : a.op(j));
      q = GiNaC::mul(v);
      return true;
    }
    return false;
  }
  if (GiNaC::is_exactly_a<GiNaC::power>(a)) {
    ex r;
    if (!symbol_quotient(a.op(0), y, r)) return false;
    q = r * GiNaC::pow(a.op(0), GiNaC::ex_to<GiNaC::numeric>(a.op(1)).to_int() - 1);
    return true;
  }
  ex x = y;
  first_symbol(a, x);
  const ex r = a.expand();
  if (r.is_zero()) {
    q = 0;
    return true;
  }
  const auto parts = terms_by_degree(r, x);  // the coefficients of the powers of x, highest first
  GiNaC::exvector v;
  if (x.is_equal(y)) {
    // The coefficient is divided by 1: each power of y lowered by one, none of degree 0 left.
    if (parts.count(0)) return false;
    for (const auto& [d, c] : parts) v.push_back(GiNaC::add(c) * GiNaC::pow(x, d - 1));
  } else {
    for (const auto& [d, c] : parts) {
      ex t;
      if (!symbol_quotient(GiNaC::add(c), y, t)) return false;
      v.push_back(t * GiNaC::pow(x, d));
    }
  }
  q = GiNaC::add(v);
  return true;
}

}  // namespace

bool divide_by_symbol(const ex& a, const GiNaC::symbol& y, ex& q) {
  if (!a.info(GiNaC::info_flags::rational_polynomial)) return false;
  return symbol_quotient(a, y, q);
}

namespace {

constexpr std::uint64_t kPrime = 2147483647;  // 2^31 - 1

std::uint64_t power_mod(std::uint64_t b, long k) {
  std::uint64_t r = 1;
  for (b %= kPrime; k > 0; k >>= 1, b = b * b % kPrime)
    if (k & 1) r = r * b % kPrime;
  return r;
}

// n modulo the prime, for an integer n.
std::uint64_t residue(const numeric& n) {
  if (n.is_integer() && GiNaC::abs(n) < numeric(1L << 62)) {
    const long v = n.to_long() % static_cast<long>(kPrime);
    return static_cast<std::uint64_t>(v < 0 ? v + static_cast<long>(kPrime) : v);
  }
  return static_cast<std::uint64_t>(GiNaC::mod(n, numeric(static_cast<long>(kPrime))).to_long());
}

// The image of an expanded polynomial in F_p[x] (coefficients by degree), the other symbols at
// their values in `at` (one is drawn for a symbol met first); false when a term is not a
// rational multiple of a product of symbols' natural powers, or a denominator vanishes.
bool image(const ex& p, const ex& x, std::map<ex, std::uint64_t, GiNaC::ex_is_less>& at,
           std::vector<std::uint64_t>& out) {
  out.clear();
  for (std::size_t i = 0; i < (GiNaC::is_exactly_a<GiNaC::add>(p) ? p.nops() : 1); ++i) {
    const ex t = GiNaC::is_exactly_a<GiNaC::add>(p) ? p.op(i) : p;
    std::uint64_t value = 1;
    std::size_t degree = 0;
    for (std::size_t j = 0; j < (GiNaC::is_exactly_a<GiNaC::mul>(t) ? t.nops() : 1); ++j) {
      const ex f = GiNaC::is_exactly_a<GiNaC::mul>(t) ? t.op(j) : t;
      if (GiNaC::is_exactly_a<numeric>(f)) {
        const numeric& c = GiNaC::ex_to<numeric>(f);
        if (!c.is_rational()) return false;
        const std::uint64_t d = residue(c.denom());
        if (d == 0) return false;
        value = value * residue(c.numer()) % kPrime * power_mod(d, kPrime - 2) % kPrime;
        continue;
      }
      ex base = f;
      long k = 1;
      if (GiNaC::is_exactly_a<GiNaC::power>(f)) {
        if (!f.op(1).info(GiNaC::info_flags::posint)) return false;
        base = f.op(0), k = GiNaC::ex_to<numeric>(f.op(1)).to_long();
      }
      if (!GiNaC::is_a<GiNaC::symbol>(base)) return false;
      if (base.is_equal(x)) {
        degree += static_cast<std::size_t>(k);
        continue;
      }
      auto it = at.find(base);
      if (it == at.end()) {
        // Fixed values (a Weyl sequence): the answer never depends on them, only how often the
        // test is conclusive.
        const std::uint64_t v = 1 + (at.size() + 1) * 2654435761ULL % (kPrime - 1);
        it = at.emplace(base, v).first;
      }
      value = value * power_mod(it->second, k) % kPrime;
    }
    if (out.size() <= degree) out.resize(degree + 1, 0);
    out[degree] = (out[degree] + value) % kPrime;
  }
  return true;
}

}  // namespace

bool may_divide(const ex& a, const ex& b) {
  // The main variable: b's first symbol of positive degree.
  ex x;
  for (GiNaC::const_preorder_iterator it = b.preorder_begin(); it != b.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) {
      x = *it;
      break;
    }
  if (!GiNaC::is_a<GiNaC::symbol>(x)) return true;
  std::map<ex, std::uint64_t, GiNaC::ex_is_less> at;
  std::vector<std::uint64_t> r, d;
  if (!image(b.expand(), x, at, d) || !image(a.expand(), x, at, r)) return true;
  while (!d.empty() && d.back() == 0) d.pop_back();
  if (d.size() < 2 || static_cast<std::size_t>(b.degree(x)) + 1 != d.size()) return true;  // the lead vanished
  // The remainder of r by d in F_p[x].
  const std::uint64_t lead_inverse = power_mod(d.back(), kPrime - 2);
  for (std::size_t top = r.size(); top-- >= d.size();) {
    const std::uint64_t f = r[top] * lead_inverse % kPrime;
    if (f == 0) continue;
    const std::size_t shift = top + 1 - d.size();
    for (std::size_t j = 0; j < d.size(); ++j) r[shift + j] = (r[shift + j] + (kPrime - f) * d[j]) % kPrime;
  }
  for (std::size_t j = 0; j + 1 < d.size() && j < r.size(); ++j)
    if (r[j] != 0) return false;
  return true;
}

}  // namespace idapbc::expr
