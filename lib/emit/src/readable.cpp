// Readable forms (see readable.hpp).
#include "readable.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/factor.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/expr/print.hpp"

namespace idapbc::emit {

namespace {

using GiNaC::ex;
using GiNaC::cos_SERIAL;
using GiNaC::sin_SERIAL;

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

bool has_trig(const ex& e) {
  if (is_ex_the_function(e, sin) || is_ex_the_function(e, cos)) return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_trig(e.op(i))) return true;
  return false;
}

// A power >= 2 of a sine (of a cosine when !of_sin) in e.
bool has_trig_square(const ex& e, bool of_sin) {
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
      GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer() && GiNaC::ex_to<GiNaC::numeric>(e.op(1)) >= 2 &&
      (of_sin ? is_ex_the_function(e.op(0), sin) : is_ex_the_function(e.op(0), cos)))
    return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_trig_square(e.op(i), of_sin)) return true;
  return false;
}

// Bottom up: every sum with sines and cosines in it written with sin^2 = 1 - cos^2 (or
// cos^2 = 1 - sin^2), expanded and its common factors collected, when that prints shorter.
// Each distinct subexpression once (a controller repeats its denominators many times).
struct TrigShorter : GiNaC::map_function {
  std::map<ex, ex, GiNaC::ex_is_less>& done;  // the caller's memo, shared by its expressions
  explicit TrigShorter(std::map<ex, ex, GiNaC::ex_is_less>& memo) : done(memo) {}
  ex operator()(const ex& e) override {
    if (e.nops() == 0) return e;
    if (auto it = done.find(e); it != done.end()) return it->second;
    const ex r = e.map(*this);
    ex best = r;
    if (GiNaC::is_a<GiNaC::add>(r) && expr::tree_size(r, 800) < 800) {
      // Compared by tree size (printing every subtree at every level would be quadratic); the
      // final choice among whole forms is by printed length (shortest).
      std::size_t size = expr::tree_size(r);
      for (bool to_cos : {true, false}) {
        if (!has_trig_square(r, to_cos)) continue;
        auto c = expr::cas_attempt([&] { return GiNaC::collect_common_factors(expr::pythagorean(r, to_cos).expand()); });
        if (!c) continue;
        const std::size_t l = expr::tree_size(*c);
        // Clearly smaller only (10% fewer nodes): a marginal gain is not worth another form of a
        // sum that recurs elsewhere as it was (a rewritten copy of a repeated denominator is no
        // longer recognized by the abbreviations).
        if (10 * l < 9 * size) best = *c, size = l;
      }
    }
    done.emplace(e, best);
    return best;
  }
};

ex trig_shorter(const ex& e, std::map<ex, ex, GiNaC::ex_is_less>& done) {
  TrigShorter shorter(done);
  return shorter(e);
}

void trig_calls(const ex& e, GiNaC::exset& args) {
  if (is_ex_the_function(e, sin) || is_ex_the_function(e, cos)) args.insert(e.op(0));
  for (std::size_t i = 0; i < e.nops(); ++i) trig_calls(e.op(i), args);
}

// p with every s^n (n >= 2) written as s^(n mod 2) (1 - c^2)^(n div 2), expanded.
ex reduce_squares(const ex& p, const std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>>& sc) {
  ex r = p.expand();
  for (const auto& [s, c] : sc) r = expr::reduce_square_powers(r, s, 1 - GiNaC::pow(c, 2));
  return r;
}

// Sizes (expression tree nodes) above which the costly forms are not tried: GiNaC's factor is
// multivariate and slow on large polynomials with many parameters, collect_common_factors on
// very large sums.
constexpr std::size_t kFactorSize = 300;
constexpr std::size_t kCollectSize = 2000;
// Printed length above which an expression is also tried collected (collected_trig_rational).
constexpr std::size_t kLong = 1500;

using SinCos = std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>>;

// The terms of `sum` over one common denominator: the product of their denominators' bases,
// each to its highest power (bases compared after reduce_squares, up to sign; no gcd is
// computed), then every base that divides the numerator exactly cancelled.
// Bases recur in many terms, and their factors in many bases: each base is factored once
// (keyed as it stands), and the irreducible factors found so far are divided out of a new base
// before the rest of it is factored.
struct FactorCache {
  // A factor of a base, expanded (a number kept as it is), its negative, and its power.
  struct Piece {
    ex base, negated;
    int times;
  };
  std::map<ex, std::vector<Piece>, GiNaC::ex_is_less> pieces;  // base as it stands -> its factors
  std::vector<ex> irreducible;
  std::map<ex, ex, GiNaC::ex_is_less> collected;  // a base with its common factors collected

  ex factored(const ex& p) {
    ex rest = p, known = 1;
    // (divide gives up on coefficients that are not rational, Pi or sqrt(2): then factor alone.)
    for (const ex& g : irreducible)
      for (ex q; !GiNaC::is_a<GiNaC::numeric>(rest) &&
                 expr::may_divide(rest, g) &&
                 expr::cas_attempt([&] { return GiNaC::divide(rest, g, q); }).value_or(false);)
        rest = q, known *= g;
    const ex f = GiNaC::is_a<GiNaC::numeric>(rest) ? rest : expr::factor(rest);
    for (std::size_t i = 0; i < (GiNaC::is_a<GiNaC::mul>(f) ? f.nops() : 1); ++i) {
      const ex g = GiNaC::is_a<GiNaC::mul>(f) ? f.op(i) : f;
      const ex b = GiNaC::is_a<GiNaC::power>(g) ? g.op(0) : g;
      if (!GiNaC::is_a<GiNaC::numeric>(b)) irreducible.push_back(b);
    }
    return known * f;
  }
};

ex common_fraction(const ex& sum, const SinCos& sc, FactorCache& factored_bases) {
  std::vector<std::pair<ex, int>> bases;  // base (reduced), highest power
  struct Term {
    GiNaC::exvector num;  // factors
    std::vector<std::pair<std::size_t, int>> den;
  };
  std::vector<Term> terms;
  const ex x = sum.expand();
  for (std::size_t i = 0; i < (GiNaC::is_a<GiNaC::add>(x) ? x.nops() : 1); ++i) {
    const ex t = GiNaC::is_a<GiNaC::add>(x) ? x.op(i) : x;
    Term term{{}, {}};
    for (std::size_t j = 0; j < (GiNaC::is_a<GiNaC::mul>(t) ? t.nops() : 1); ++j) {
      const ex f = GiNaC::is_a<GiNaC::mul>(t) ? t.op(j) : t;
      const bool reciprocal = GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                              GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_integer() &&
                              GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative();
      if (!reciprocal) {
        term.num.push_back(f);
        continue;
      }
      const int k = -GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_int();
      auto cached = factored_bases.pieces.find(f.op(0));
      if (cached == factored_bases.pieces.end()) {
        const ex reduced = reduce_squares(f.op(0), sc);
        const bool small = expr::tree_size(reduced, kFactorSize) < kFactorSize;
        const ex factored =
            small ? expr::cas_attempt([&] { return factored_bases.factored(reduced); }).value_or(reduced) : reduced;
        std::vector<FactorCache::Piece> pieces;
        for (std::size_t l = 0; l < (GiNaC::is_a<GiNaC::mul>(factored) ? factored.nops() : 1); ++l) {
          const ex g = GiNaC::is_a<GiNaC::mul>(factored) ? factored.op(l) : factored;
          ex b = g;
          int times = 1;
          if (GiNaC::is_a<GiNaC::power>(g) && GiNaC::is_a<GiNaC::numeric>(g.op(1)) &&
              GiNaC::ex_to<GiNaC::numeric>(g.op(1)).is_pos_integer())
            b = g.op(0), times = GiNaC::ex_to<GiNaC::numeric>(g.op(1)).to_int();
          if (!GiNaC::is_a<GiNaC::numeric>(b)) b = b.expand();
          pieces.push_back({b, -b, times});
        }
        cached = factored_bases.pieces.emplace(f.op(0), std::move(pieces)).first;
      }
      for (const FactorCache::Piece& piece : cached->second) {
        const int kb = k * piece.times;
        if (GiNaC::is_a<GiNaC::numeric>(piece.base)) {
          term.num.push_back(GiNaC::pow(piece.base, -kb));
          continue;
        }
        // The same base, or its negative (expanded polynomials: b + c = 0 iff c is -b).
        std::size_t at = bases.size();
        for (std::size_t m = 0; m < bases.size() && at == bases.size(); ++m) {
          if (bases[m].first.is_equal(piece.base)) at = m;
          else if (bases[m].first.is_equal(piece.negated)) at = m, term.num.push_back(GiNaC::pow(-1, kb));
        }
        if (at == bases.size()) bases.emplace_back(piece.base, 0);
        bases[at].second = std::max(bases[at].second, kb);
        term.den.emplace_back(at, kb);
      }
    }
    terms.push_back(std::move(term));
  }
  GiNaC::exvector over;  // the terms over the common denominator
  for (const Term& t : terms) {
    std::vector<int> power(bases.size(), 0);
    for (const auto& [m, k] : t.den) power[m] += k;
    GiNaC::exvector f = t.num;
    for (std::size_t m = 0; m < bases.size(); ++m) f.push_back(GiNaC::pow(bases[m].first, bases[m].second - power[m]));
    over.push_back(GiNaC::mul(f));
  }
  ex num = reduce_squares(GiNaC::add(over), sc);
  ex den = 1;
  for (auto& [b, k] : bases) {
    // A symbol divides the numerator as often as it divides its every term, expanded: only so
    // many divisions are made (a failing one is a long division in another variable).
    int times = k;
    if (GiNaC::is_a<GiNaC::symbol>(b)) {
      const ex e = num.expand();
      for (std::size_t i = 0; i < (GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1) && times > 0; ++i)
        times = std::max(0, std::min(times, (GiNaC::is_a<GiNaC::add>(e) ? e.op(i) : e).ldegree(b)));
    }
    for (; k > 0 && times > 0; --k, --times) {
      ex q;
      const bool divides =
          GiNaC::is_a<GiNaC::symbol>(b)
              ? expr::divide_by_symbol(num, GiNaC::ex_to<GiNaC::symbol>(b), q)
              : expr::may_divide(num, b) &&
                    expr::cas_attempt([&] { return GiNaC::divide(num, b, q); }).value_or(false);
      if (!divides) break;
      num = q;
    }
    auto c = factored_bases.collected.find(b);
    if (c == factored_bases.collected.end()) c = factored_bases.collected.emplace(b, GiNaC::collect_common_factors(b)).first;
    den *= GiNaC::pow(c->second, k);
  }
  return GiNaC::collect_common_factors(num) / den;
}

// The symbols standing for sin a and cos a, one pair per argument a, shared by the
// coefficients of one expression (so that FactorCache, keyed by bases in these symbols, is
// shared too).
using TrigSymbols = std::map<ex, std::pair<GiNaC::symbol, GiNaC::symbol>, GiNaC::ex_is_less>;

// The sines and cosines of e named by symbols: sin a -> s and cos a -> c, one pair per argument
// a (`symbols`, shared by the coefficients of one expression, so that FactorCache, keyed by
// bases in these symbols, is shared too). `args`: the arguments of e's sines and cosines
// (trig_calls). `sc` gets the pairs, `back` the way back.
ex trig_as_symbols(const ex& e, const GiNaC::exset& args, TrigSymbols& symbols, SinCos& sc, GiNaC::exmap& back) {
  GiNaC::exmap to;
  for (const ex& a : args) {
    auto it = symbols.find(a);
    if (it == symbols.end()) it = symbols.emplace(a, std::make_pair(GiNaC::symbol(), GiNaC::symbol())).first;
    const auto& [s, c] = it->second;
    sc.emplace_back(s, c);
    to[GiNaC::sin(a)] = s, to[GiNaC::cos(a)] = c;
    back[s] = GiNaC::sin(a), back[c] = GiNaC::cos(a);
  }
  return e.subs(to, GiNaC::subs_options::no_pattern);
}

// e with every sum that holds a call other than sin and cos (log, atan, ...: what the
// invariants bring), and every such call, named by a fresh symbol (`named`: value -> symbol).
ex opaque(const ex& e, GiNaC::exmap& named);

struct Opaque : GiNaC::map_function {
  GiNaC::exmap& named;
  explicit Opaque(GiNaC::exmap& n) : named(n) {}
  ex operator()(const ex& x) override { return opaque(x, named); }
};

bool is_other_call(const ex& e) {
  return GiNaC::is_a<GiNaC::function>(e) && !is_ex_the_function(e, sin) && !is_ex_the_function(e, cos);
}

// A sum with such a call as a term or a factor of a term (2 log(...) + q1, not a sum of which
// a call is buried deeper).
bool has_direct_call(const ex& sum) {
  for (std::size_t i = 0; i < sum.nops(); ++i) {
    const ex& t = sum.op(i);
    if (is_other_call(t)) return true;
    if (GiNaC::is_a<GiNaC::mul>(t))
      for (std::size_t j = 0; j < t.nops(); ++j)
        if (is_other_call(t.op(j))) return true;
  }
  return false;
}

ex opaque(const ex& e, GiNaC::exmap& named) {
  const bool call = is_other_call(e);
  if (call || (GiNaC::is_a<GiNaC::add>(e) && has_direct_call(e))) {
    auto it = named.find(e);
    if (it == named.end()) it = named.emplace(e, GiNaC::symbol()).first;
    return it->second;
  }
  if (e.nops() == 0) return e;
  Opaque again(named);
  return e.map(again);
}

// The symbols e is not a polynomial in (as ex::is_polynomial says, for all of them in one walk):
// those in a function's arguments, an exponent, or the base of a power whose exponent is not a
// natural number. `inside`: e is in such a place.
void non_polynomial_symbols(const ex& e, bool inside, GiNaC::exset& out) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    if (inside) out.insert(e);
    return;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const bool natural = e.op(1).info(GiNaC::info_flags::nonnegint);
    non_polynomial_symbols(e.op(0), inside || !natural, out);
    if (!natural) non_polynomial_symbols(e.op(1), true, out);
    return;
  }
  const bool call = inside || GiNaC::is_a<GiNaC::function>(e);
  for (std::size_t i = 0; i < e.nops(); ++i) non_polynomial_symbols(e.op(i), call, out);
}

// e collected in the symbols it is a polynomial in (the transcendental sums kept whole, as
// symbols), each coefficient as one fraction in the sines and cosines of its arguments,
// numerator and denominator reduced by sin^2 + cos^2 = 1 (at most linear in each sine).
// The sines and cosines are named once, in e as it stands (a shared DAG, much smaller than the
// expansion), and the coefficients of the expansion are rational in those names.
ex collected_trig_rational(const ex& e0) {
  GiNaC::exmap named;
  const ex e1 = opaque(e0, named);
  GiNaC::exmap back;
  for (const auto& [v, sym] : named) back[sym] = v;
  GiNaC::exset syms;
  for (GiNaC::const_preorder_iterator it = e1.preorder_begin(); it != e1.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) syms.insert(*it);
  GiNaC::exset trig_args;
  trig_calls(e1, trig_args);
  const auto in_trig = [&](const ex& x) {
    return std::any_of(trig_args.begin(), trig_args.end(), [&](const ex& a) { return a.has(x); });
  };
  GiNaC::exset not_polynomial;
  non_polynomial_symbols(e1, false, not_polynomial);
  GiNaC::lst vars;
  for (const ex& x : syms)
    if (!not_polynomial.count(x) && !in_trig(x)) vars.append(x);
  TrigSymbols symbols;
  SinCos sc;
  const ex e = trig_as_symbols(e1, trig_args, symbols, sc, back);
  FactorCache cache;
  if (vars.nops() == 0) return common_fraction(e, sc, cache).subs(back, GiNaC::subs_options::no_pattern);
  // The terms of the expansion grouped by their monomials in vars (what collect(..., true)
  // gives, without its recursion over every term).
  const ex c = e.expand();
  const auto is_mono = [&](const ex& f) {
    for (const ex& v : vars)
      if (f.is_equal(v) || (GiNaC::is_a<GiNaC::power>(f) && f.op(0).is_equal(v))) return true;
    return false;
  };
  // (Products and sums built at once from their operands: one by one, each step would copy
  // and sort what was built so far.)
  std::map<ex, GiNaC::exvector, GiNaC::ex_is_less> groups;  // monomial -> the terms of its coefficient
  for (std::size_t i = 0; i < (GiNaC::is_a<GiNaC::add>(c) ? c.nops() : 1); ++i) {
    const ex t = GiNaC::is_a<GiNaC::add>(c) ? c.op(i) : c;
    GiNaC::exvector mono, coeff;
    for (std::size_t j = 0; j < (GiNaC::is_a<GiNaC::mul>(t) ? t.nops() : 1); ++j) {
      const ex f = GiNaC::is_a<GiNaC::mul>(t) ? t.op(j) : t;
      (is_mono(f) ? mono : coeff).push_back(f);
    }
    groups[GiNaC::mul(mono)].push_back(GiNaC::mul(coeff));
  }
  ex out = 0;
  for (const auto& [mono, coeff] : groups) out += mono * common_fraction(GiNaC::add(coeff), sc, cache);
  return out.subs(back, GiNaC::subs_options::no_pattern);
}

}  // namespace


ex shortest(const ex& e) { return Shortener()(e); }

ex Shortener::operator()(const ex& e) { return chosen(e).first; }

std::string Shortener::text(const ex& e) { return chosen(e).second; }

std::pair<ex, std::string> Shortener::chosen(const ex& e) {
  // Each form printed once (printing sorts terms: it is not cheap on large expressions).
  std::vector<std::pair<ex, std::string>> forms{{e, expr::print(e)}};
  const auto add = [&](const ex& f) { forms.emplace_back(f, expr::print(f)); };
  ex base = e;
  std::size_t base_length = forms.front().second.size();
  const bool trig = has_trig(e);
  // The collected form only for long expressions (what a reader cannot take in): it costs
  // normal forms. When it is under half the expression's length, the sums rewritten one by one
  // (trig_shorter) are not tried: they keep the expression's shape, and only shorten it.
  std::optional<std::pair<ex, std::string>> collected;
  if (trig && base_length > kLong && expr::tree_size(e, 4000) < 4000)
    if (auto t = expr::cas_attempt([&] { return collected_trig_rational(e); })) collected.emplace(*t, expr::print(*t));
  const bool far_shorter = collected && 2 * collected->second.size() < base_length;
  if (trig && !far_shorter)
    if (auto t = expr::cas_attempt([&] { return trig_shorter(e, trig_); })) {
      add(*t);
      if (forms.back().second.size() < base_length) base = *t, base_length = forms.back().second.size();
    }
  if (collected && base_length > kLong) forms.push_back(std::move(*collected));
  ex last = base;
  if (auto r = expr::cas_attempt([&] { return canonical_radicals(base); })) add(last = *r);
  if (expr::tree_size(last, kCollectSize) < kCollectSize) add(last = GiNaC::collect_common_factors(last));
  if (expr::tree_size(base, kFactorSize) < kFactorSize)
    if (auto n = expr::cas_attempt([&] { return GiNaC::normal(last); })) {
      add(*n);
      if (expr::tree_size(*n, kFactorSize) < kFactorSize)
        if (auto f = expr::cas_attempt([&] { return GiNaC::factor(*n); })) add(*f);
    }
  // The shortest, the first of equals (the order above).
  std::size_t best = 0;
  for (std::size_t k = 1; k < forms.size(); ++k)
    if (forms[k].second.size() < forms[best].second.size()) best = k;
  return std::move(forms[best]);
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
