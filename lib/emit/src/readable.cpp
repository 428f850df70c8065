// Readable forms (see readable.hpp).
#include "readable.hpp"

#include <algorithm>

#include "idapbc/expr/algebra.hpp"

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

}  // namespace idapbc::emit
