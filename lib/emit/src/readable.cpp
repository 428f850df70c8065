// Readable forms (see readable.hpp).
#include "readable.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/expr/print.hpp"

namespace idapbc::emit {

namespace {

using GiNaC::ex;

// A let worth putting back: not a bare number or symbol (a name for a constant is no shorter).
bool worth_it(const ex& v) { return !GiNaC::is_a<GiNaC::numeric>(v) && !GiNaC::is_a<GiNaC::symbol>(v); }

struct Pattern {
  ex expanded;   // the value, expanded (what a subexpression is compared with)
  ex replacement;
  std::size_t size;
};

ex rewrite(const ex& e, const std::vector<Pattern>& patterns);

struct Rewrite : GiNaC::map_function {
  const std::vector<Pattern>& patterns;
  explicit Rewrite(const std::vector<Pattern>& p) : patterns(p) {}
  ex operator()(const ex& x) override { return rewrite(x, patterns); }
};

ex rewrite(const ex& e, const std::vector<Pattern>& patterns) {
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::power>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const std::size_t size = expr::tree_size(e, 4000);
    for (const auto& p : patterns) {
      // Only near the value's size (a much smaller or larger subexpression is not it, and
      // expanding a large product costs).
      if (size + 8 < p.size / 2 || size > 3 * p.size + 16) continue;
      if ((e.expand() - p.expanded).is_zero()) return p.replacement;
    }
  }
  if (e.nops() == 0) return e;
  Rewrite again(patterns);
  return e.map(again);
}

}  // namespace

Lets::Lets(const spec::Spec& s) {
  for (const auto& [name, v] : s.lets)
    if (worth_it(v.value)) values.emplace_back(GiNaC::symbol(name), v.value);
  std::stable_sort(values.begin(), values.end(), [](const auto& a, const auto& b) {
    return expr::tree_size(a.second) > expr::tree_size(b.second);
  });
}

ex with_lets(const ex& e, const Lets& lets) {
  if (lets.empty()) return e;
  std::vector<Pattern> patterns;
  for (const auto& [sym, v] : lets.values) {
    patterns.push_back({v.expand(), sym, expr::tree_size(v)});
    // sqrt(B): B itself is sym^2 (and 1/sqrt(B) is covered by the power's base).
    if (GiNaC::is_a<GiNaC::power>(v) && v.op(1).is_equal(GiNaC::numeric(1, 2)))
      patterns.push_back({v.op(0).expand(), GiNaC::pow(sym, 2), expr::tree_size(v.op(0))});
  }
  return rewrite(e, patterns);
}

namespace {

ex canonical_radicals(const ex& e);

struct Radicals : GiNaC::map_function {
  ex operator()(const ex& x) override { return canonical_radicals(x); }
};

ex canonical_radicals(const ex& e) {
  if (e.nops() == 0) return e;
  Radicals again;
  ex r = e.map(again);
  if (GiNaC::is_a<GiNaC::power>(r) && GiNaC::is_a<GiNaC::numeric>(r.op(1)) &&
      !GiNaC::ex_to<GiNaC::numeric>(r.op(1)).is_integer() && expr::tree_size(r.op(0), 200) < 200) {
    if (auto f = expr::cas_attempt([&] { return GiNaC::factor(GiNaC::expand(r.op(0))); }))
      return GiNaC::pow(*f, r.op(1));
  }
  return r;
}

void count(const ex& e, std::map<ex, std::size_t, GiNaC::ex_is_less>& seen) {
  if (GiNaC::is_a<GiNaC::add>(e) || (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::add>(e.op(0)))) ++seen[e];
  for (std::size_t i = 0; i < e.nops(); ++i) count(e.op(i), seen);
}

}  // namespace

ex shortest(const ex& e) {
  std::vector<ex> forms{e};
  if (auto r = expr::cas_attempt([&] { return canonical_radicals(e); })) forms.push_back(*r);
  forms.push_back(GiNaC::collect_common_factors(forms.back()));
  if (expr::tree_size(e, 300) < 300)
    if (auto n = expr::cas_attempt([&] { return GiNaC::normal(forms.back()); })) {
      forms.push_back(*n);
      if (auto f = expr::cas_attempt([&] { return GiNaC::factor(*n); })) forms.push_back(*f);
    }
  ex best = e;
  std::size_t length = expr::print(e).size();
  for (const ex& f : forms) {
    const std::size_t l = expr::print(f).size();
    if (l < length) best = f, length = l;
  }
  return best;
}

std::vector<Abbreviation> abbreviate(std::vector<ex>& exprs, const spec::Spec& s, std::size_t max_count,
                                     std::size_t min_length) {
  std::vector<Abbreviation> out;
  expr::SymbolTable names = s.symbols;  // a copy: w1, w2, ... never a spec name
  for (std::size_t k = 0; k < max_count; ++k) {
    std::map<ex, std::size_t, GiNaC::ex_is_less> seen;
    for (const ex& e : exprs) count(e, seen);
    // The largest saving, ties by text (never by GiNaC's order).
    std::optional<std::pair<long, std::string>> best;
    ex chosen;
    for (const auto& [sub, n] : seen) {
      if (n < 2) continue;
      const std::string text = expr::print(sub);
      if (text.size() < min_length) continue;
      const long saving = static_cast<long>((text.size() - 2) * (n - 1)) - static_cast<long>(text.size());
      if (saving <= 0) continue;
      if (!best || saving > best->first || (saving == best->first && text < best->second)) {
        best = std::make_pair(saving, text);
        chosen = sub;
      }
    }
    if (!best) break;
    const GiNaC::symbol w = names.internal_symbol(fmt::format("w{}", k + 1));
    for (ex& e : exprs) e = e.subs(chosen == w, GiNaC::subs_options::no_pattern);
    for (auto& a : out) a.value = a.value.subs(chosen == w, GiNaC::subs_options::no_pattern);
    out.push_back({w, chosen});
  }
  return out;
}

}  // namespace idapbc::emit
