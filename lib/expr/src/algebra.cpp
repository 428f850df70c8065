// Simplification, zero tests and row cleaning (see algebra.hpp).
#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/builtins.hpp"

#include "idapbc/expr/gave_up.hpp"
#include "idapbc/expr/cse.hpp"
#include "idapbc/expr/zero_rows.hpp"
#include "idapbc/expr/print.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

namespace idapbc::expr {

namespace {

bool is_builtin_function(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::fderivative>(e)) return false;
  return expr::is_builtin_function(GiNaC::ex_to<GiNaC::function>(e).get_name());
}

void collect(const GiNaC::ex& e, GiNaC::exset& symbols, GiNaC::exset& calls) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    symbols.insert(e);
    return;
  }
  if (GiNaC::is_a<GiNaC::function>(e) && !is_builtin_function(e)) {
    calls.insert(e);
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect(e.op(i), symbols, calls);
}

// Restores GiNaC::Digits on scope exit.
struct DigitsGuard {
  long saved = GiNaC::Digits;
  explicit DigitsGuard(long d) { GiNaC::Digits = d; }
  ~DigitsGuard() { GiNaC::Digits = saved; }
};

}  // namespace

bool sign_is_negative(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) return GiNaC::ex_to<GiNaC::numeric>(e).is_negative();
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    const GiNaC::ex last = e.op(e.nops() - 1);
    return GiNaC::is_a<GiNaC::numeric>(last) && GiNaC::ex_to<GiNaC::numeric>(last).is_negative();
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i)
      if (!sign_is_negative(e.op(i))) return false;
    return true;
  }
  return false;
}

GiNaC::ex simplify(const GiNaC::ex& e) { return GiNaC::normal(e); }

GiNaC::exset unknown_function_calls(const GiNaC::ex& e) {
  GiNaC::exset symbols, calls;
  collect(e, symbols, calls);
  return calls;
}

namespace {

// Square roots as symbols: every power b^(k/2), k odd, becomes s^k, with s standing for
// sqrt(b) (one symbol per base; a root inside a base first). Function calls are atoms, as
// the normal form takes them.
struct Radicals : GiNaC::map_function {
  std::vector<std::pair<GiNaC::symbol, GiNaC::ex>> roots;  // s and s^2, inner roots first
  std::map<GiNaC::ex, GiNaC::symbol, GiNaC::ex_is_less> by_base;
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    if (GiNaC::is_a<GiNaC::function>(e)) return e;
    if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
      const GiNaC::numeric k = GiNaC::ex_to<GiNaC::numeric>(e.op(1)) * 2;
      if (k.is_integer() && k.is_odd()) {
        const GiNaC::ex b = (*this)(e.op(0));
        auto it = by_base.find(b);
        if (it == by_base.end()) {
          roots.emplace_back(GiNaC::symbol(), b);
          it = by_base.emplace(b, roots.back().first).first;
        }
        return GiNaC::pow(it->second, k);
      }
    }
    return e.map(*this);
  }
};

// True when `e` is identically zero by the relations s^2 = b of its square roots: its
// numerator, a polynomial in the roots' symbols, with each s^k reduced to b^(k div 2) s^(k mod 2)
// (outer roots first, so that the inner ones a base brings in are reduced after), is the zero
// polynomial. Every step is an identity, so true is a proof; false decides nothing (roots of
// different bases may still be related, sqrt(2) sqrt(3) = sqrt(6)).
bool zero_by_roots(const GiNaC::ex& e) {
  Radicals r;
  const GiNaC::ex m = r(e);
  if (r.roots.empty()) return false;
  GiNaC::ex num = GiNaC::numer(GiNaC::normal(m)).expand();
  for (auto it = r.roots.rbegin(); it != r.roots.rend(); ++it) {
    const auto& [s, b] = *it;
    if (!num.is_polynomial(s)) return false;
    num = reduce_square_powers(num, s, b);
  }
  return num.is_zero() || GiNaC::normal(num).is_zero();
}

// `e` itself when GiNaC gives up on it.
GiNaC::ex normal_form(const GiNaC::ex& e) {
  return cas_attempt([&] {
           GiNaC::ex n = GiNaC::normal(e);
           if (n.is_zero()) return n;
           if (zero_by_roots(n)) return GiNaC::ex(0);
           // exp(c log a) = a^c and a^b a^c = a^(b + c), identities of the principal power: a form
           // such as a^(k2/k1) exp(-k2 log(a)/k1) - 1 is zero only once they are applied.
           if (n.has(GiNaC::exp(GiNaC::wild())) && GiNaC::normal(exp_to_power(n)).is_zero()) return GiNaC::ex(0);
           if (!n.has(GiNaC::sin(GiNaC::wild())) && !n.has(GiNaC::cos(GiNaC::wild())) &&
               !n.has(GiNaC::tan(GiNaC::wild())))
             return n;
           GiNaC::ex t = n.subs(GiNaC::tan(GiNaC::wild()) == GiNaC::sin(GiNaC::wild()) / GiNaC::cos(GiNaC::wild()));
           t = GiNaC::normal(expand_trig(t)).numer().expand();
           t = t.subs(GiNaC::pow(GiNaC::sin(GiNaC::wild()), 2) == 1 - GiNaC::pow(GiNaC::cos(GiNaC::wild()), 2),
                      GiNaC::subs_options::algebraic);
           t = GiNaC::normal(t);
           return !t.is_zero() && zero_by_roots(t) ? GiNaC::ex(0) : t;
         })
      .value_or(e);
}

// Unknown function calls with their arguments in normal form, so that
// f(a + b) and f(b + a + 0*x) are one call (one random value).
struct CallArgNormalizer : GiNaC::map_function {
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    if (GiNaC::is_a<GiNaC::function>(e) && !is_builtin_function(e)) {
      GiNaC::exvector args;
      for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(GiNaC::normal(e.op(i)).expand());
      if (GiNaC::is_a<GiNaC::fderivative>(e)) {
        const auto& fd = GiNaC::ex_to<GiNaC::fderivative>(e);
        return GiNaC::fderivative(fd.get_serial(), fd.derivatives(), args);
      }
      return GiNaC::function(GiNaC::ex_to<GiNaC::function>(e).get_serial(), args);
    }
    return e.map(*this);
  }
};

// A builtin function of one real floating argument (nonzero; for log positive), taken directly:
// for such an argument the function's eval gives just this, after tests for exact special
// values (multiples of Pi, ...) that a floating number never meets, and which cost exp as
// much again as the exponential itself at 50 digits. nullptr for the others.
using NumericFunction = const GiNaC::numeric (*)(const GiNaC::numeric&);
NumericFunction numeric_function(unsigned serial) {
  namespace G = GiNaC;
  const std::pair<unsigned, NumericFunction> table[] = {
      {G::exp_SERIAL::serial, &G::exp},   {G::log_SERIAL::serial, &G::log},   {G::sin_SERIAL::serial, &G::sin},
      {G::cos_SERIAL::serial, &G::cos},   {G::tan_SERIAL::serial, &G::tan},   {G::sinh_SERIAL::serial, &G::sinh},
      {G::cosh_SERIAL::serial, &G::cosh}, {G::tanh_SERIAL::serial, &G::tanh}, {G::abs_SERIAL::serial, &G::abs}};
  for (const auto& [s, f] : table)
    if (s == serial) return f;
  return nullptr;
}

// f(x) for a builtin function f (by serial) at numbers: directly where numeric_function
// applies, else by the function's evaluation; nullopt when that leaves no number.
std::optional<GiNaC::numeric> call_at(unsigned serial, NumericFunction f, const std::vector<GiNaC::numeric>& x) {
  if (f && x.size() == 1 && x[0].is_real() && !x[0].is_rational() && !x[0].is_zero() &&
      (serial != GiNaC::log_SERIAL::serial || x[0].is_positive()))
    return f(x[0]);
  const GiNaC::ex v = GiNaC::evalf(GiNaC::function(serial, GiNaC::exvector(x.begin(), x.end())));
  if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::nullopt;
  return GiNaC::ex_to<GiNaC::numeric>(v);
}

// The value of an expression at a point (its symbols and unknown calls given numbers), node by
// node in the numbers' arithmetic: what evalf of the substituted expression computes, without
// building it. A subtree shared in the expression is evaluated once. nullopt for a node it
// does not take (a symbol without a value, a function it does not know, a value not a number);
// throws at a pole, as the substitution does.
class PointValue {
 public:
  explicit PointValue(const GiNaC::exmap& at) : at_(at) {}
  std::optional<GiNaC::numeric> operator()(const GiNaC::ex& e) {
    try {
      return value(e);
    } catch (const NotTaken&) {
      return std::nullopt;
    }
  }

 private:
  struct NotTaken {};
  const GiNaC::exmap& at_;
  // By the node's address, the node kept with its value: op() of a sum or product makes its
  // terms afresh, and a freed term's address would be taken by the next.
  std::unordered_map<const GiNaC::basic*, std::pair<GiNaC::ex, GiNaC::numeric>> done_;

  GiNaC::numeric value(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return GiNaC::ex_to<GiNaC::numeric>(e);
    const GiNaC::basic* key = &GiNaC::ex_to<GiNaC::basic>(e);
    if (auto it = done_.find(key); it != done_.end()) return it->second.second;
    GiNaC::numeric r;
    if (GiNaC::is_a<GiNaC::symbol>(e) || (GiNaC::is_a<GiNaC::function>(e) && !is_builtin_function(e))) {
      auto it = at_.find(e);
      if (it == at_.end() || !GiNaC::is_a<GiNaC::numeric>(it->second)) throw NotTaken{};
      r = GiNaC::ex_to<GiNaC::numeric>(it->second);
    } else if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
      const bool sum = GiNaC::is_a<GiNaC::add>(e);
      r = value(e.op(0));
      for (std::size_t k = 1; k < e.nops(); ++k) r = sum ? r + value(e.op(k)) : r * value(e.op(k));
    } else if (GiNaC::is_a<GiNaC::power>(e)) {
      const GiNaC::numeric b = value(e.op(0));
      if (GiNaC::is_a<GiNaC::numeric>(e.op(1)) && GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer()) {
        r = b.power(GiNaC::ex_to<GiNaC::numeric>(e.op(1)));
      } else {
        const GiNaC::ex v = GiNaC::evalf(GiNaC::pow(b, value(e.op(1))));
        if (!GiNaC::is_a<GiNaC::numeric>(v)) throw NotTaken{};
        r = GiNaC::ex_to<GiNaC::numeric>(v);
      }
    } else if (GiNaC::is_a<GiNaC::constant>(e)) {
      const GiNaC::ex v = GiNaC::evalf(e);
      if (!GiNaC::is_a<GiNaC::numeric>(v)) throw NotTaken{};
      r = GiNaC::ex_to<GiNaC::numeric>(v);
    } else if (GiNaC::is_a<GiNaC::function>(e)) {  // a builtin one
      std::vector<GiNaC::numeric> x;
      for (std::size_t k = 0; k < e.nops(); ++k) x.push_back(value(e.op(k)));
      const unsigned serial = GiNaC::ex_to<GiNaC::function>(e).get_serial();
      auto v = call_at(serial, numeric_function(serial), x);
      if (!v) throw NotTaken{};
      r = *v;
    } else {
      throw NotTaken{};
    }
    done_.emplace(key, std::pair(e, r));
    return r;
  }
};

// Values of an expression at random points (call next() with 50 digits set):
// symbols and unknown function calls (arguments in normal form) get random values.
class RandomValues {
 public:
  explicit RandomValues(const GiNaC::ex& e) : n_(e) {
    collect(n_, symbols_, calls_);
    if (calls_.empty()) return;  // nothing to normalize
    CallArgNormalizer norm;
    n_ = norm(e);
    symbols_.clear();
    calls_.clear();
    collect(n_, symbols_, calls_);
  }
  // The value at the next point; throws at a pole. The point's coordinates are floating
  // numbers of the current precision (Digits), so that the whole evaluation is in floating
  // arithmetic: exact rationals substituted into a large expression make numbers of
  // thousands of digits before evalf (90 % of a controller check, once).
  GiNaC::ex next() {
    GiNaC::exmap at;  // the symbols, then the calls (their arguments are not evaluated)
    for (const auto& s : symbols_) at[s] = GiNaC::numeric(pick_(rng_), 1000).evalf();
    for (const auto& c : calls_) at[c] = GiNaC::numeric(pick_(rng_), 1000).evalf();
    if (auto v = PointValue(at)(n_)) return *v;
    // Else substituted, the calls first: subs() substitutes inside arguments before matching.
    GiNaC::exmap at_calls, point;
    for (const auto& [k, v] : at) (GiNaC::is_a<GiNaC::symbol>(k) ? point : at_calls).emplace(k, v);
    return GiNaC::evalf(n_.subs(at_calls, GiNaC::subs_options::no_pattern)
                            .subs(point, GiNaC::subs_options::no_pattern));
  }

 private:
  GiNaC::ex n_;
  GiNaC::exset symbols_, calls_;
  std::mt19937 rng_{12345};
  std::uniform_int_distribution<int> pick_{300, 2300};
};

// Zero at 20 random points (50 digits)? Points with poles are skipped.
bool numerically_zero_impl(const GiNaC::ex& n0) {
  RandomValues values(n0);
  DigitsGuard digits(50);
  const GiNaC::numeric tol = GiNaC::ex_to<GiNaC::numeric>(GiNaC::pow(GiNaC::numeric(10), -35));
  int zeros = 0;
  for (int attempt = 0; attempt < 30 && zeros < 20; ++attempt) {
    const auto v = cas_attempt([&] { return values.next(); });
    if (!v) continue;  // a pole at this point: try another
    if (!GiNaC::is_a<GiNaC::numeric>(*v)) return false;
    if (GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(*v)) > tol) return false;
    ++zeros;
  }
  return zeros >= 20;
}

// Clearly nonzero at a random point (50 digits, |value| > 1e-20, far above the
// 1e-35 of the zero test): then `e` is not identically zero, and the normal form,
// the expensive part, is not needed. Poles and non-numeric values decide nothing.
bool clearly_nonzero(const GiNaC::ex& e) {
  RandomValues values(e);
  DigitsGuard digits(50);
  const GiNaC::numeric tol = GiNaC::ex_to<GiNaC::numeric>(GiNaC::pow(GiNaC::numeric(10), -20));
  for (int attempt = 0; attempt < 3; ++attempt) {
    const auto v = cas_attempt([&] { return values.next(); });
    if (!v) continue;  // a pole at this point: try another
    if (!GiNaC::is_a<GiNaC::numeric>(*v)) return false;
    return GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(*v)) > tol;
  }
  return false;
}

}  // namespace

std::optional<Evidence> zero_evidence(const GiNaC::ex& e) {
  if (e.is_zero()) return Evidence::symbolic;
  if (clearly_nonzero(e)) return std::nullopt;
  GiNaC::ex n = normal_form(e);
  if (n.is_zero()) return Evidence::symbolic;
  if (numerically_zero_impl(n)) return Evidence::numeric;
  // The normal form may have merged radicals across branches (sqrt(a) sqrt(b) -> sqrt(a b)),
  // which is nonzero where e is zero: e itself at the same points decides.
  if (!n.is_equal(e) && numerically_zero_impl(e)) return Evidence::numeric;
  return std::nullopt;
}

bool numerically_zero(const GiNaC::ex& e) { return e.is_zero() || numerically_zero_impl(e); }

bool symbolically_zero(const GiNaC::ex& e) { return e.is_zero() || normal_form(e).is_zero(); }

namespace {

// Rows compiled once for evaluation at random points in the current precision: unknown
// function calls (arguments in normal form) and symbols are the inputs, drawn like
// RandomValues draws them; common subexpressions are temporaries, each evaluated once per point.
class CompiledRows {
 public:
  explicit CompiledRows(const std::vector<GiNaC::ex>& rows) {
    struct Calls : GiNaC::map_function {
      std::map<GiNaC::ex, GiNaC::symbol, GiNaC::ex_is_less>& calls;
      explicit Calls(std::map<GiNaC::ex, GiNaC::symbol, GiNaC::ex_is_less>& c) : calls(c) {}
      std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> done;  // shared subtrees mapped once
      GiNaC::ex operator()(const GiNaC::ex& e) override {
        if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e)) return e;
        if (auto it = done.find(e); it != done.end()) return it->second;
        GiNaC::ex r;
        if (GiNaC::is_a<GiNaC::function>(e) && !is_builtin_function(e)) {
          CallArgNormalizer norm;
          const GiNaC::ex key = norm(e);
          auto it = calls.find(key);
          if (it == calls.end()) it = calls.emplace(key, GiNaC::symbol("call")).first;
          r = it->second;
        } else {
          r = e.map(*this);
        }
        done.emplace(e, r);
        return r;
      }
    } replace(calls_);
    std::vector<GiNaC::ex> plain;
    for (const auto& r : rows) plain.push_back(replace(r));
    GiNaC::exset calls;
    for (const auto& r : plain) collect(r, symbols_, calls);
    for (const auto& [c, s] : calls_) symbols_.erase(s);
    program_ = common_subexpressions(plain);
    numbers_ = NumericProgram::of(program_, symbols_, calls_);
  }
  // The rows' values at the next point (numbers, or whatever evalf leaves); throws at a pole.
  std::vector<GiNaC::ex> next(const std::vector<std::size_t>& which) {
    // The inputs in the program's order (symbols, then calls), drawn as before.
    std::vector<GiNaC::numeric> in(symbols_.size() + calls_.size());
    for (auto& x : in) x = GiNaC::ex_to<GiNaC::numeric>(GiNaC::numeric(pick_(rng_), 1000).evalf());
    if (numbers_)
      if (auto out = numbers_->at(in, which)) return *out;
    GiNaC::exmap v;
    std::size_t k = 0;
    for (const auto& s : symbols_) v[s] = in[k++];
    for (const auto& c : calls_) v[c.second] = in[k++];
    for (const auto& [t, e] : program_.temporaries) v[t] = GiNaC::evalf(e.subs(v, GiNaC::subs_options::no_pattern));
    std::vector<GiNaC::ex> out;
    for (std::size_t j : which) out.push_back(GiNaC::evalf(program_.outputs[j].subs(v, GiNaC::subs_options::no_pattern)));
    return out;
  }

 private:
  // The program on floating numbers of the current precision, node by node (what evalf of the
  // substituted temporaries computes, without building and evaluating an expression for each):
  // sums, products, powers, numbers, constants and builtin functions; nullopt (of) for anything
  // else, and then next() substitutes as before.
  class NumericProgram {
   public:
    static std::optional<NumericProgram> of(const Program& program, const GiNaC::exset& symbols,
                                            const std::map<GiNaC::ex, GiNaC::symbol, GiNaC::ex_is_less>& calls) {
      NumericProgram p;
      for (const auto& s : symbols) p.slot(s, Node{Kind::input, {}, 0, 0});
      for (const auto& [c, s] : calls) p.slot(s, Node{Kind::input, {}, 0, 0});
      p.inputs_ = p.nodes_.size();
      try {
        for (const auto& [t, e] : program.temporaries) p.index_.emplace(t, p.build(e));
        for (const auto& e : program.outputs) p.outputs_.push_back(p.build(e));
      } catch (const Unsupported&) {
        return std::nullopt;
      }
      return p;
    }
    // nullopt when a node is not a number at this point (the substitution then decides, as
    // before); throws at a pole.
    std::optional<std::vector<GiNaC::ex>> at(const std::vector<GiNaC::numeric>& in,
                                             const std::vector<std::size_t>& which) const {
      std::vector<GiNaC::numeric> v(nodes_.size());
      std::copy(in.begin(), in.end(), v.begin());
      for (std::size_t i = inputs_; i < nodes_.size(); ++i) {
        const Node& n = nodes_[i];
        switch (n.kind) {
          case Kind::input: break;  // not reached: the inputs are the first nodes
          case Kind::number: v[i] = n.value; break;
          case Kind::constant: v[i] = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(constants_[n.serial])); break;
          case Kind::add: {
            GiNaC::numeric r = v[n.args[0]];
            for (std::size_t k = 1; k < n.args.size(); ++k) r += v[n.args[k]];
            v[i] = r;
            break;
          }
          case Kind::mul: {
            GiNaC::numeric r = v[n.args[0]];
            for (std::size_t k = 1; k < n.args.size(); ++k) r *= v[n.args[k]];
            v[i] = r;
            break;
          }
          case Kind::powi: v[i] = v[n.args[0]].power(n.value); break;
          case Kind::call: {
            std::vector<GiNaC::numeric> x;
            for (int a : n.args) x.push_back(v[a]);
            const auto f = call_at(n.serial, n.direct, x);
            if (!f) return std::nullopt;
            v[i] = *f;
            break;
          }
          case Kind::other: {
            const GiNaC::ex f = GiNaC::evalf(GiNaC::pow(v[n.args[0]], v[n.args[1]]));
            if (!GiNaC::is_a<GiNaC::numeric>(f)) return std::nullopt;
            v[i] = GiNaC::ex_to<GiNaC::numeric>(f);
            break;
          }
        }
      }
      std::vector<GiNaC::ex> out;
      for (std::size_t k : which) out.push_back(v[outputs_[k]]);
      return out;
    }

   private:
    struct Unsupported {};
    enum class Kind { input, number, constant, add, mul, powi, call, other };
    struct Node {
      Kind kind;
      std::vector<int> args;
      GiNaC::numeric value;  // number; the exponent of powi
      unsigned serial;       // call: the function's; constant: its index in constants_
      NumericFunction direct = nullptr;  // call: numeric_function(serial)
    };
    std::vector<Node> nodes_;
    std::size_t inputs_ = 0;
    std::map<GiNaC::ex, int, GiNaC::ex_is_less> index_;
    std::vector<int> outputs_;
    std::vector<GiNaC::ex> constants_;

    int slot(const GiNaC::ex& e, Node n) {
      nodes_.push_back(std::move(n));
      const int i = static_cast<int>(nodes_.size() - 1);
      index_.emplace(e, i);
      return i;
    }
    int build(const GiNaC::ex& e) {
      if (auto it = index_.find(e); it != index_.end()) return it->second;
      if (GiNaC::is_a<GiNaC::numeric>(e)) return slot(e, Node{Kind::number, {}, GiNaC::ex_to<GiNaC::numeric>(e), 0});
      if (GiNaC::is_a<GiNaC::constant>(e)) {  // Pi: evaluated in the precision of the point
        constants_.push_back(e);
        return slot(e, Node{Kind::constant, {}, 0, static_cast<unsigned>(constants_.size() - 1)});
      }
      std::vector<int> args;
      if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        for (std::size_t k = 0; k < e.nops(); ++k) args.push_back(build(e.op(k)));
        return slot(e, Node{GiNaC::is_a<GiNaC::add>(e) ? Kind::add : Kind::mul, std::move(args), 0, 0});
      }
      if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
          GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer())
        return slot(e, Node{Kind::powi, {build(e.op(0))}, GiNaC::ex_to<GiNaC::numeric>(e.op(1)), 0});
      if (GiNaC::is_a<GiNaC::power>(e))  // sqrt(x), x^y: the power of its operands' values
        return slot(e, Node{Kind::other, {build(e.op(0)), build(e.op(1))}, 0, 0});
      if (GiNaC::is_a<GiNaC::function>(e) && !GiNaC::is_a<GiNaC::fderivative>(e) && is_builtin_function(e)) {
        for (std::size_t k = 0; k < e.nops(); ++k) args.push_back(build(e.op(k)));
        const unsigned serial = GiNaC::ex_to<GiNaC::function>(e).get_serial();
        return slot(e, Node{Kind::call, std::move(args), 0, serial, numeric_function(serial)});
      }
      throw Unsupported{};  // a symbol that is no input, an unknown's call, ...
    }
  };

  std::optional<NumericProgram> numbers_;
  std::map<GiNaC::ex, GiNaC::symbol, GiNaC::ex_is_less> calls_;  // normalized call -> input
  GiNaC::exset symbols_;
  Program program_;
  std::mt19937 rng_{12345};
  std::uniform_int_distribution<int> pick_{300, 2300};
};

}  // namespace

std::vector<std::optional<Evidence>> rows_zero_evidence(const std::vector<GiNaC::ex>& rows, std::size_t symbolic_nodes,
                                                        bool all_needed, const std::function<void()>& check) {
  const std::size_t n = rows.size();
  std::vector<std::optional<Evidence>> ev(n);
  std::vector<bool> open(n, false), alone(n, false);  // alone: by zero_evidence / numerically_zero
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < n; ++i) {
    if (rows[i].is_zero()) ev[i] = Evidence::symbolic;
    else todo.push_back(i);
  }
  auto by_itself = [&](std::size_t i) {
    if (tree_size(rows[i], symbolic_nodes) < symbolic_nodes) return zero_evidence(rows[i]);
    return numerically_zero(rows[i]) ? std::optional<Evidence>(Evidence::numeric) : std::nullopt;
  };
  if (todo.empty()) return ev;
  std::optional<CompiledRows> compiled = cas_attempt([&] { return std::optional<CompiledRows>(CompiledRows(rows)); });
  if (!compiled) {
    for (std::size_t i : todo) {
      if (check) check();
      ev[i] = by_itself(i);
      if (!ev[i] && all_needed) return ev;
    }
    return ev;
  }
  DigitsGuard digits(50);
  const GiNaC::numeric reject = GiNaC::ex_to<GiNaC::numeric>(GiNaC::pow(GiNaC::numeric(10), -20));
  const GiNaC::numeric tol = GiNaC::ex_to<GiNaC::numeric>(GiNaC::pow(GiNaC::numeric(10), -35));
  // 1. One point: the rows clearly nonzero are rejected.
  std::optional<std::vector<GiNaC::ex>> first;
  for (int attempt = 0; attempt < 3 && !first; ++attempt) first = cas_attempt([&] { return compiled->next(todo); });
  std::vector<std::size_t> rest;
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const std::size_t i = todo[k];
    if (!first || !GiNaC::is_a<GiNaC::numeric>((*first)[k])) {
      alone[i] = true;  // not decided at a point: the row alone, as before
    } else if (GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>((*first)[k])) > reject) {
      if (all_needed) return ev;  // ev[i] stays empty
      continue;
    } else {
      open[i] = true;
    }
  }
  // 2. The normal form of the small rows.
  for (std::size_t i : todo) {
    if (!open[i] || tree_size(rows[i], symbolic_nodes) >= symbolic_nodes) continue;
    if (check) check();
    if (symbolically_zero(rows[i])) {
      ev[i] = Evidence::symbolic;
      open[i] = false;
    }
  }
  // 3. The numeric test of the rows still open, on the compiled rows.
  for (std::size_t i : todo)
    if (open[i]) rest.push_back(i);
  if (!rest.empty()) {
    if (check) check();
    CompiledRows& points = *compiled;  // the next 20 points
    std::vector<int> zeros(rest.size(), 0);
    std::vector<bool> failed(rest.size(), false);
    int good = 0;
    for (int attempt = 0; attempt < 30 && good < 20; ++attempt) {
      const auto v = cas_attempt([&] { return points.next(rest); });
      if (!v) continue;  // a pole at this point: try another
      ++good;
      for (std::size_t k = 0; k < rest.size(); ++k)
        if (!GiNaC::is_a<GiNaC::numeric>((*v)[k]) || GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>((*v)[k])) > tol)
          failed[k] = true;
    }
    for (std::size_t k = 0; k < rest.size(); ++k)
      if (good >= 20 && !failed[k]) ev[rest[k]] = Evidence::numeric;
      else if (good < 20) alone[rest[k]] = true;  // too many poles together: each row alone
  }
  for (std::size_t i : todo) {
    if (!alone[i]) continue;
    if (check) check();
    ev[i] = by_itself(i);
  }
  if (all_needed)
    for (std::size_t i : todo)
      if (!ev[i]) return ev;
  return ev;
}

std::size_t tree_size(const GiNaC::ex& e, std::size_t cap) {
  std::size_t n = 0;
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end() && n < cap; ++it) ++n;
  return n;
}

bool vanishes(const GiNaC::ex& e) { return zero_evidence(e).has_value(); }

// exp(a + c log g) = exp(a) g^c, so that integrating factors stay algebraic.
namespace {
struct ExpMerger : GiNaC::map_function {
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    GiNaC::ex m = e.map(*this);
    auto is_exp = [](const GiNaC::ex& f) {
      return GiNaC::is_a<GiNaC::function>(f) && GiNaC::ex_to<GiNaC::function>(f).get_name() == "exp";
    };
    if (GiNaC::is_a<GiNaC::power>(m) && is_exp(m.op(0)) && GiNaC::is_a<GiNaC::numeric>(m.op(1)))
      return GiNaC::exp((m.op(0).op(0) * m.op(1)).expand());
    if (!GiNaC::is_a<GiNaC::mul>(m)) return m;
    GiNaC::ex arg = 0, rest = 1;
    int count = 0;
    for (std::size_t i = 0; i < m.nops(); ++i) {
      const GiNaC::ex& f = m.op(i);
      if (is_exp(f)) {
        arg += f.op(0);
        ++count;
      } else if (GiNaC::is_a<GiNaC::power>(f) && is_exp(f.op(0)) && GiNaC::is_a<GiNaC::numeric>(f.op(1))) {
        arg += f.op(0).op(0) * f.op(1);
        ++count;
      } else {
        rest *= f;
      }
    }
    if (count < 2) return m;
    return rest * GiNaC::exp(arg.expand());
  }
};
}  // namespace

GiNaC::ex merge_exp(const GiNaC::ex& e) {
  ExpMerger m;
  return m(e);
}

namespace {
GiNaC::ex exp_of_impl(const GiNaC::ex& arg, bool symbolic_);
}

GiNaC::ex exp_of(const GiNaC::ex& arg) { return exp_of_impl(arg, false); }

namespace {
struct ExpToPower : GiNaC::map_function {
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    const GiNaC::ex m = e.map(*this);
    if (GiNaC::is_a<GiNaC::function>(m) && GiNaC::ex_to<GiNaC::function>(m).get_name() == "exp")
      return exp_of_impl(m.op(0), true);
    return m;
  }
};
}  // namespace

GiNaC::ex exp_to_power(const GiNaC::ex& e) {
  ExpToPower m;
  return merge_powers(m(e));
}

namespace {
GiNaC::ex exp_of_impl(const GiNaC::ex& arg, bool symbolic_) {
  GiNaC::ex a = arg.expand();
  GiNaC::ex rest = 0, factor = 1;
  auto one = [&](const GiNaC::ex& t) {
    GiNaC::ex c = 1, lg;
    bool found = false;
    if (GiNaC::is_a<GiNaC::function>(t) && GiNaC::ex_to<GiNaC::function>(t).get_name() == "log") {
      lg = t;
      found = true;
    } else if (GiNaC::is_a<GiNaC::mul>(t)) {
      for (std::size_t i = 0; i < t.nops(); ++i) {
        const GiNaC::ex& f = t.op(i);
        if (!found && GiNaC::is_a<GiNaC::function>(f) && GiNaC::ex_to<GiNaC::function>(f).get_name() == "log") {
          lg = f;
          found = true;
        } else {
          c *= f;
        }
      }
    }
    if (found && (GiNaC::is_a<GiNaC::numeric>(c) || (symbolic_ && !c.has(GiNaC::log(GiNaC::wild())))))
      factor *= GiNaC::pow(lg.op(0), c);
    else rest += t;
  };
  if (GiNaC::is_a<GiNaC::add>(a))
    for (std::size_t i = 0; i < a.nops(); ++i) one(a.op(i));
  else
    one(a);
  return factor * GiNaC::exp(rest);
}
}  // namespace

namespace {
struct PowerMerger : GiNaC::map_function {
  // (base symbol, exponent) of x or x^a or (x^a)^k with integer k.
  static std::optional<std::pair<GiNaC::ex, GiNaC::ex>> split(const GiNaC::ex& t) {
    if (GiNaC::is_a<GiNaC::symbol>(t)) return std::make_pair(t, GiNaC::ex(1));
    if (!GiNaC::is_a<GiNaC::power>(t)) return std::nullopt;
    if (GiNaC::is_a<GiNaC::symbol>(t.op(0))) return std::make_pair(t.op(0), t.op(1));
    if (GiNaC::is_a<GiNaC::numeric>(t.op(1)) && GiNaC::ex_to<GiNaC::numeric>(t.op(1)).is_integer())
      if (auto inner = split(t.op(0))) return std::make_pair(inner->first, inner->second * t.op(1));
    return std::nullopt;
  }
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    const GiNaC::ex m = e.map(*this);
    if (GiNaC::is_a<GiNaC::power>(m)) {
      auto s = split(m);
      return s ? GiNaC::pow(s->first, s->second.expand()) : m;
    }
    if (!GiNaC::is_a<GiNaC::mul>(m)) return m;
    GiNaC::exmap exps;
    GiNaC::ex rest = 1;
    for (std::size_t i = 0; i < m.nops(); ++i) {
      if (auto s = split(m.op(i))) exps[s->first] += s->second;
      else rest *= m.op(i);
    }
    for (const auto& [b, k] : exps) rest *= GiNaC::pow(b, k.expand());
    return rest;
  }
};
}  // namespace

namespace {
struct PositiveSplitter : GiNaC::map_function {
  explicit PositiveSplitter(const std::vector<GiNaC::symbol>& p) : positive(p) {}
  bool is_positive(const GiNaC::ex& f) const {
    if (GiNaC::is_a<GiNaC::numeric>(f)) return GiNaC::ex_to<GiNaC::numeric>(f).is_positive();
    if (GiNaC::is_a<GiNaC::symbol>(f))
      return std::find(positive.begin(), positive.end(), f) != positive.end();
    if (GiNaC::is_a<GiNaC::power>(f))
      return is_positive(f.op(0)) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
             GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_real();
    return false;
  }
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    const GiNaC::ex m = e.map(*this);
    if (!GiNaC::is_a<GiNaC::power>(m) || !GiNaC::is_a<GiNaC::numeric>(m.op(1)) ||
        GiNaC::ex_to<GiNaC::numeric>(m.op(1)).is_integer() || !GiNaC::is_a<GiNaC::mul>(m.op(0)))
      return m;
    GiNaC::ex pos = 1, rest = 1;
    for (std::size_t i = 0; i < m.op(0).nops(); ++i) (is_positive(m.op(0).op(i)) ? pos : rest) *= m.op(0).op(i);
    if (pos.is_equal(1)) return m;
    return GiNaC::pow(pos, m.op(1)).expand() * GiNaC::pow(rest, m.op(1));
  }
  const std::vector<GiNaC::symbol>& positive;
};
}  // namespace

GiNaC::ex split_positive_powers(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& positive) {
  PositiveSplitter s(positive);
  return s(e);
}

std::vector<GiNaC::ex> coefficients_in(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& vars) {
  const GiNaC::ex p = GiNaC::normal(e).numer().expand();
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> rows;  // monomial in vars -> coefficient
  const GiNaC::ex terms = GiNaC::is_a<GiNaC::add>(p) ? p : GiNaC::lst{p};
  for (std::size_t i = 0; i < terms.nops(); ++i) {
    GiNaC::ex mono = 1, rest = 1;
    const GiNaC::ex fs = GiNaC::is_a<GiNaC::mul>(terms.op(i)) ? terms.op(i) : GiNaC::lst{terms.op(i)};
    for (std::size_t j = 0; j < fs.nops(); ++j) (depends_on(fs.op(j), vars) ? mono : rest) *= fs.op(j);
    rows[mono] += rest;
  }
  std::vector<GiNaC::ex> out;
  for (const auto& [mono, c] : rows) {
    const GiNaC::ex cc = c.expand();
    if (!cc.is_zero()) out.push_back(cc);
  }
  return out;
}

namespace {

// An upper bound of e's total degree in vars, read off its unexpanded structure; -1 when e is
// not a polynomial in them (a var under a function, a root, a negative power).
int total_degree(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& vars) {
  if (GiNaC::is_a<GiNaC::symbol>(e))
    return std::any_of(vars.begin(), vars.end(), [&](const GiNaC::symbol& v) { return e.is_equal(v); }) ? 1 : 0;
  if (GiNaC::is_a<GiNaC::numeric>(e)) return 0;
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    int d = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const int di = total_degree(e.op(i), vars);
      if (di < 0) return -1;
      d = GiNaC::is_a<GiNaC::add>(e) ? std::max(d, di) : d + di;
    }
    return d;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const int db = total_degree(e.op(0), vars);
    if (db <= 0) return db < 0 || depends_on(e.op(1), vars) ? -1 : 0;
    if (!e.op(1).info(GiNaC::info_flags::posint)) return -1;
    return db * GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_int();
  }
  return depends_on(e, vars) ? -1 : 0;
}

}  // namespace

namespace {

// A polynomial in vars with coefficients free of them: exponent vector -> coefficient.
using Poly = std::map<std::vector<int>, GiNaC::ex>;

// The coefficients of e (a polynomial in vars by its structure), built from its subexpressions
// as they stand: nothing free of vars is expanded or differentiated. Shared subtrees once.
class PolyCoefficients {
 public:
  explicit PolyCoefficients(const std::vector<GiNaC::symbol>& vars) : vars_(vars) {}

  Poly of(const GiNaC::ex& e) {
    if (!depends(e)) return {{std::vector<int>(vars_.size(), 0), e}};
    if (auto it = memo_.find(e); it != memo_.end()) return it->second;
    Poly out;
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      std::vector<int> a(vars_.size(), 0);
      for (std::size_t v = 0; v < vars_.size(); ++v)
        if (e.is_equal(vars_[v])) a[v] = 1;
      out[a] = 1;
    } else if (GiNaC::is_a<GiNaC::add>(e)) {
      for (std::size_t i = 0; i < e.nops(); ++i)
        for (auto& [a, c] : of(e.op(i))) add_to(out, a, c);
    } else if (GiNaC::is_a<GiNaC::mul>(e)) {
      out = {{std::vector<int>(vars_.size(), 0), 1}};
      for (std::size_t i = 0; i < e.nops(); ++i) out = times(out, of(e.op(i)));
    } else {  // a power with a positive integer exponent (total_degree said so)
      const Poly b = of(e.op(0));
      out = b;
      for (int k = GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_int(); k > 1; --k) out = times(out, b);
    }
    memo_.emplace(e, out);
    return out;
  }

 private:
  bool depends(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return false;
    if (auto it = depends_.find(e); it != depends_.end()) return it->second;
    bool d = false;
    if (GiNaC::is_a<GiNaC::symbol>(e))
      d = std::any_of(vars_.begin(), vars_.end(), [&](const GiNaC::symbol& v) { return e.is_equal(v); });
    else
      for (std::size_t i = 0; i < e.nops() && !d; ++i) d = depends(e.op(i));
    depends_.emplace(e, d);
    return d;
  }
  static void add_to(Poly& p, const std::vector<int>& a, const GiNaC::ex& c) {
    auto [it, fresh] = p.emplace(a, c);
    if (!fresh) it->second += c;
  }
  Poly times(const Poly& x, const Poly& y) const {
    Poly out;
    for (const auto& [a, c] : x)
      for (const auto& [b, d] : y) {
        std::vector<int> ab(vars_.size());
        for (std::size_t v = 0; v < ab.size(); ++v) ab[v] = a[v] + b[v];
        add_to(out, ab, c * d);
      }
    return out;
  }

  const std::vector<GiNaC::symbol>& vars_;
  std::map<GiNaC::ex, Poly, GiNaC::ex_is_less> memo_;
  std::map<GiNaC::ex, bool, GiNaC::ex_is_less> depends_;
};

}  // namespace

std::optional<std::vector<GiNaC::ex>> taylor_pieces(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& vars,
                                                    int max_degree) {
  const int degree = total_degree(e, vars);
  if (degree < 0 || degree > max_degree) return std::nullopt;
  // The Taylor coefficient at the exponent a is a! times the polynomial coefficient.
  PolyCoefficients coefficients(vars);
  const Poly p = coefficients.of(e);
  // In the order of the derivatives: by degree, then by the multiset of variables.
  std::vector<std::vector<int>> order{std::vector<int>(vars.size(), 0)};
  for (std::size_t from = 0; from < order.size(); ++from) {
    int d = 0, last = 0;
    for (std::size_t v = 0; v < vars.size(); ++v)
      if (order[from][v] > 0) d += order[from][v], last = static_cast<int>(v);
    if (d == max_degree) continue;
    for (std::size_t v = static_cast<std::size_t>(d > 0 ? last : 0); v < vars.size(); ++v) {
      std::vector<int> a = order[from];
      ++a[v];
      order.push_back(a);
    }
  }
  std::vector<GiNaC::ex> out;
  for (const auto& a : order) {
    auto it = p.find(a);
    if (it == p.end() || it->second.is_zero()) continue;
    GiNaC::numeric factorial = 1;
    for (int k : a)
      for (int j = 2; j <= k; ++j) factorial *= j;
    out.push_back(factorial * it->second);
  }
  return out;
}

std::vector<GiNaC::ex> identity_roots(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& vars,
                                      const GiNaC::symbol& t) {
  GiNaC::ex g = 0;
  for (const auto& cc : coefficients_in(e, vars)) {
    if (!cc.is_polynomial(t)) return {};
    g = g.is_zero() ? cc : GiNaC::gcd(g, cc);
  }
  if (g.is_zero() || g.degree(t) < 1) return {};
  std::vector<GiNaC::ex> out;
  const GiNaC::ex f = GiNaC::factor(g);
  const GiNaC::ex fs = GiNaC::is_a<GiNaC::mul>(f) ? f : GiNaC::lst{f};
  for (std::size_t i = 0; i < fs.nops(); ++i) {
    const GiNaC::ex b = GiNaC::is_a<GiNaC::power>(fs.op(i)) ? fs.op(i).op(0) : fs.op(i);
    if (b.degree(t) == 1) out.push_back(GiNaC::normal(-b.coeff(t, 0) / b.coeff(t, 1)));
  }
  return out;
}

GiNaC::ex merge_powers(const GiNaC::ex& e) {
  PowerMerger m;
  return m(e);
}

bool depends_on(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& symbols) {
  for (const auto& s : symbols)
    if (e.has(s)) return true;
  return false;
}

std::optional<double> evaluate(const GiNaC::ex& e, const GiNaC::exmap& point) {
  return cas_attempt([&]() -> std::optional<double> {
    DigitsGuard digits(30);
    GiNaC::ex v = GiNaC::evalf(e.subs(point, GiNaC::subs_options::no_pattern));
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::nullopt;
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(v);
    if (!n.is_real()) {
      if (GiNaC::abs(n.imag()) > GiNaC::numeric(1, 1000000000)) return std::nullopt;
      return n.real().to_double();
    }
    return n.to_double();
  });
}

void clean_row(std::vector<GiNaC::ex>& row) {
  GiNaC::exmap repl;
  std::vector<GiNaC::ex> num(row.size()), den(row.size());
  for (std::size_t i = 0; i < row.size(); ++i) {
    GiNaC::ex nd = GiNaC::normal(row[i]).to_rational(repl).numer_denom();
    num[i] = nd.op(0).expand();
    den[i] = nd.op(1).expand();
  }
  GiNaC::ex l = 1;
  for (std::size_t i = 0; i < row.size(); ++i)
    if (!num[i].is_zero()) l = GiNaC::lcm(l, den[i]);
  GiNaC::ex g = 0;
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (num[i].is_zero()) continue;
    GiNaC::ex q;
    if (GiNaC::divide(l, den[i], q)) num[i] = (num[i] * q).expand();
    else num[i] = GiNaC::normal(num[i] * l / den[i]);
    g = g.is_zero() ? num[i] : GiNaC::gcd(g, num[i]);
  }
  if (!g.is_zero() && g != 1) {
    for (auto& n : num) {
      GiNaC::ex q;
      if (!n.is_zero() && GiNaC::divide(n, g, q)) n = q;
    }
  }
  for (std::size_t i = 0; i < row.size(); ++i)
    row[i] = num[i].subs(repl, GiNaC::subs_options::no_pattern);
  // A canonical sign: the first nonzero entry's canonical form has no leading minus.
  for (const auto& r : row) {
    if (r.is_zero()) continue;
    if (leading_minus(r))
      for (auto& m : row) m = (-m).expand();
    break;
  }
}

unsigned rank(const GiNaC::matrix& m) {
  GiNaC::matrix n(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) n(i, j) = GiNaC::normal(m(i, j));
  return n.rank();
}

std::pair<GiNaC::ex, GiNaC::ex> divide_in(const GiNaC::ex& a, const GiNaC::ex& b,
                                          const GiNaC::symbol& x) {
  GiNaC::ex r = a.expand();
  const GiNaC::ex d = b.expand();
  if (d.is_zero()) throw std::invalid_argument("divide_in: division by zero");
  if (!r.is_polynomial(x) || !d.is_polynomial(x))
    throw std::invalid_argument("divide_in: not a polynomial in the variable");
  const int db = d.degree(x);
  const GiNaC::ex lead = d.coeff(x, db);
  GiNaC::ex q = 0;
  // Each step removes the leading term of r; the degree strictly falls, since the new
  // leading coefficient is brought to its normal form (and so is 0 when it cancels).
  for (int dr = r.degree(x); !r.is_zero() && dr >= db; dr = r.degree(x)) {
    const GiNaC::ex t = GiNaC::normal(r.coeff(x, dr) / lead) * GiNaC::pow(x, dr - db);
    q += t;
    GiNaC::ex next = 0;
    const GiNaC::ex diff = (r - t * d).expand();
    for (int i = 0; i < dr; ++i) next += GiNaC::normal(diff.coeff(x, i)) * GiNaC::pow(x, i);
    r = next;
  }
  return {q, r};
}

}  // namespace idapbc::expr
