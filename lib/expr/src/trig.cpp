// Expansion of sin/cos of sums and small integer multiples (see algebra.hpp).
#include "idapbc/expr/algebra.hpp"


namespace idapbc::expr {

namespace {

using GiNaC::ex;

bool linear_combination_of_symbols(const ex& g, std::vector<std::pair<ex, int>>& terms) {
  ex e = g.expand();
  auto one = [&](const ex& t) {
    if (GiNaC::is_a<GiNaC::symbol>(t)) {
      terms.push_back({t, 1});
      return true;
    }
    if (GiNaC::is_a<GiNaC::mul>(t) && t.nops() == 2 && GiNaC::is_a<GiNaC::numeric>(t.op(1)) &&
        GiNaC::is_a<GiNaC::symbol>(t.op(0))) {
      const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(t.op(1));
      if (n.is_integer() && GiNaC::abs(n) <= 4) {
        terms.push_back({t.op(0), n.to_int()});
        return true;
      }
    }
    return false;
  };
  if (GiNaC::is_a<GiNaC::add>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i)
      if (!one(e.op(i))) return false;
    return true;
  }
  return one(e);
}

// sin and cos of sum_k n_k y_k as polynomials in sin y_k, cos y_k.
std::pair<ex, ex> sin_cos_of(const std::vector<std::pair<ex, int>>& terms) {
  ex s = 0, c = 1;
  for (const auto& [y, n] : terms) {
    int k = std::abs(n);
    ex sy = GiNaC::sin(y), cy = GiNaC::cos(y);
    if (n < 0) sy = -sy;
    for (int r = 0; r < k; ++r) {
      ex s2 = s * cy + c * sy, c2 = c * cy - s * sy;
      s = s2;
      c = c2;
    }
  }
  return {s.expand(), c.expand()};
}

struct TrigExpander : GiNaC::map_function {
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
      const std::string n = GiNaC::ex_to<GiNaC::function>(e).get_name();
      if (n == "sin" || n == "cos" || n == "tan") {
        ex arg = e.op(0).map(*this);
        std::vector<std::pair<ex, int>> terms;
        bool ok = linear_combination_of_symbols(arg, terms) &&
                  !(terms.size() == 1 && std::abs(terms[0].second) == 1);
        if (ok) {
          auto [s, c] = sin_cos_of(terms);
          if (n == "sin") return s;
          if (n == "cos") return c;
          return s / c;
        }
        if (n == "tan") return GiNaC::sin(arg) / GiNaC::cos(arg);
        return n == "sin" ? GiNaC::sin(arg) : GiNaC::cos(arg);
      }
    }
    return e.map(*this);
  }
};

}  // namespace

GiNaC::ex expand_trig(const GiNaC::ex& e) {
  TrigExpander t;
  return t(e);
}

GiNaC::ex pythagorean(const GiNaC::ex& e, bool to_cos) {
  const GiNaC::ex w = GiNaC::wild();
  return to_cos ? e.subs(GiNaC::pow(GiNaC::sin(w), 2) == 1 - GiNaC::pow(GiNaC::cos(w), 2), GiNaC::subs_options::algebraic)
                : e.subs(GiNaC::pow(GiNaC::cos(w), 2) == 1 - GiNaC::pow(GiNaC::sin(w), 2), GiNaC::subs_options::algebraic);
}

GiNaC::ex pythagorean_reduced(const GiNaC::ex& e) {
  if (!e.has(GiNaC::sin(GiNaC::wild())) || !e.has(GiNaC::cos(GiNaC::wild()))) return e;
  GiNaC::ex best = e;
  std::size_t size = tree_size(e);
  const GiNaC::ex x = e.expand();
  for (bool to_cos : {true, false}) {
    const GiNaC::ex r = pythagorean(x, to_cos).expand();
    const std::size_t sr = tree_size(r);
    if (sr < size) best = r, size = sr;
  }
  return best;
}

std::map<int, GiNaC::exvector, std::greater<int>> terms_by_degree(const GiNaC::ex& expanded, const GiNaC::ex& x) {
  std::map<int, GiNaC::exvector, std::greater<int>> out;
  for (std::size_t i = 0; i < (GiNaC::is_exactly_a<GiNaC::add>(expanded) ? expanded.nops() : 1); ++i) {
    const GiNaC::ex t = GiNaC::is_exactly_a<GiNaC::add>(expanded) ? expanded.op(i) : expanded;
    const int n = t.degree(x);
    out[n].push_back(n == 0 ? t : t.coeff(x, n));
  }
  return out;
}

GiNaC::ex reduce_square_powers(const GiNaC::ex& p, const GiNaC::symbol& s, const GiNaC::ex& square) {
  const GiNaC::ex r = p.expand();
  if (!r.has(s)) return r;
  const int d = r.degree(s);
  if (d < 2) return r;
  const auto by_power = terms_by_degree(r, s);
  GiNaC::exvector out;
  for (int n = 0; n <= d; ++n) {
    const auto it = by_power.find(n);
    if (it == by_power.end()) continue;
    const GiNaC::ex c = GiNaC::add(it->second);
    if (!c.is_zero()) out.push_back(c * GiNaC::pow(square, n / 2) * GiNaC::pow(s, n % 2));
  }
  return GiNaC::ex(GiNaC::add(out)).expand();
}

}  // namespace idapbc::expr
