// The kinetic-energy conditions of M_d's unknown functions (see ke_system.hpp).
#include "ke_system.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/factor.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/integrals/quadrature.hpp"
#include "idapbc/matching/matching.hpp"

namespace idapbc::solution::ke {

namespace {

using GiNaC::ex;
using GiNaC::symbol;

// True if the polynomial P is at most linear in the symbols `d`, jointly.
bool linear_in(const ex& P, const std::vector<symbol>& d) {
  symbol t("t");
  GiNaC::exmap scale;
  for (const auto& s : d) scale[s] = t * s;
  return P.subs(scale, GiNaC::subs_options::no_pattern).expand().degree(t) <= 1;
}

// f(args) -> u and D[k](f)(args) -> d[k]; nullopt if a derivative is not first order or the
// expression holds another unknown.
std::optional<ex> to_symbols(const ex& c, const ex& call, const symbol& u, const std::vector<symbol>& d) {
  GiNaC::exmap rep;
  bool ok = true;
  std::function<void(const ex&)> walk = [&](const ex& e) {
    if (GiNaC::is_a<GiNaC::fderivative>(e)) {
      const auto& fd = GiNaC::ex_to<GiNaC::fderivative>(e);
      GiNaC::paramset ps = fd.derivatives();
      if (fd.get_serial() != GiNaC::ex_to<GiNaC::function>(call).get_serial() || ps.size() != 1) {
        ok = false;
        return;
      }
      rep[e] = d[*ps.begin()];
      return;
    }
    for (std::size_t i = 0; i < e.nops(); ++i) walk(e.op(i));
  };
  walk(c);
  if (!ok) return std::nullopt;
  ex r = c.subs(rep, GiNaC::subs_options::no_pattern);
  r = r.subs(call == u, GiNaC::subs_options::no_pattern);
  if (!expr::unknown_function_calls(r).empty()) return std::nullopt;
  return r;
}

bool has_derivative(const ex& e) {
  for (const auto& c : expr::unknown_function_calls(e))
    if (GiNaC::is_a<GiNaC::fderivative>(c)) return true;
  return false;
}

// The unknowns (their indices, in the spec's order) whose value or derivative occurs in e, and
// those whose derivative does.
std::pair<std::vector<std::size_t>, std::vector<std::size_t>> occurring(const ex& e, const std::vector<Unknown>& us) {
  std::vector<std::size_t> all, with_d;
  const GiNaC::exset calls = expr::unknown_function_calls(e);
  for (std::size_t i = 0; i < us.size(); ++i) {
    const unsigned serial = GiNaC::ex_to<GiNaC::function>(us[i].call).get_serial();
    bool any = false, d = false;
    for (const auto& c : calls) {
      if (GiNaC::is_a<GiNaC::fderivative>(c)) {
        if (GiNaC::ex_to<GiNaC::fderivative>(c).get_serial() == serial) any = d = true;
      } else if (GiNaC::ex_to<GiNaC::function>(c).get_serial() == serial) {
        any = true;
      }
    }
    if (any) all.push_back(i);
    if (d) with_d.push_back(i);
  }
  return {all, with_d};
}

std::string show(const ex& e) { return expr::print(e); }

// Deterministic order of expressions: size, then printed form.
bool simpler(const ex& a, const ex& b) {
  const std::size_t sa = expr::tree_size(a), sb = expr::tree_size(b);
  return sa != sb ? sa < sb : show(a) < show(b);
}

// The factors of the polynomial e that carry an unknown, without multiplicity, simplest first.
std::vector<ex> unknown_factors(const ex& e) {
  GiNaC::exmap repl;
  const ex P = e.to_polynomial(repl);
  ex f = P;
  expr::cas_attempt([&] { f = expr::factor(P); }, [&](const std::exception&) {});
  std::vector<ex> out;
  const ex fs = GiNaC::is_a<GiNaC::mul>(f) ? f : GiNaC::lst{f};
  for (std::size_t i = 0; i < fs.nops(); ++i) {
    const ex b0 = GiNaC::is_a<GiNaC::power>(fs.op(i)) ? fs.op(i).op(0) : fs.op(i);
    const ex b = b0.subs(repl, GiNaC::subs_options::no_pattern).expand();
    if (expr::unknown_function_calls(b).empty()) continue;
    if (std::none_of(out.begin(), out.end(), [&](const ex& o) { return o.is_equal(b); })) out.push_back(b);
  }
  if (out.empty()) out.push_back(e);
  std::sort(out.begin(), out.end(), simpler);
  return out;
}

}  // namespace

// A first-order ODE P u' = R(u), R a Laurent polynomial in u with coefficients c_k free of u,
// reduced to a linear one and solved with its integrating factor:
//   - linear, R = c1 u + c0: with mu = exp(-int c1/P), (mu u)' = mu c0/P, so mu u - int mu c0/P
//     is a first integral (A u + B, A = mu);
//   - Bernoulli, R = c1 u + cn u^n (n != 0, 1): v = u^(1-n) is linear, v' = (1-n)(c1 v + cn)/P,
//     so the first integral is A u^(1-n) + B;
//   - Riccati, R = c2 u^2 + c1 u + c0, with a known solution u1 (a root of R that solves the ODE,
//     such as a constant root): u = u1 + 1/v gives the linear P v' = -(2 c2 u1 + c1) v - c2, so the
//     first integral is A (u - u1)^(-1) + B.
// Nullopt when R is none of these or a quadrature fails.
std::optional<FamilyForm> ode_by_substitution(const matching::Pde& pde, const symbol& u) {
  const ex P = pde.coefficients.front();
  if (P.has(u) || P.is_zero()) return std::nullopt;
  const symbol& x = pde.variables.front();
  const ex R = GiNaC::expand(GiNaC::normal(pde.rhs));
  std::map<int, ex> c;  // u's exponent -> coefficient
  int lo = 0, hi = 0;
  if (!expr::cas_attempt([&] { lo = R.ldegree(u), hi = R.degree(u); })) return std::nullopt;
  if (hi - lo > 8) return std::nullopt;
  for (int k = lo; k <= hi; ++k) {
    const ex ck = GiNaC::normal(R.coeff(u, k));
    if (ck.has(u)) return std::nullopt;
    if (!ck.is_zero()) c[k] = ck;
  }
  ex sum = 0;  // R must be exactly this Laurent polynomial (1/(1 + u) is not)
  for (const auto& [k, ck] : c) sum += ck * GiNaC::pow(u, k);
  if (!expr::vanishes(sum - R)) return std::nullopt;
  const auto at = [&](int k) { return c.count(k) ? c.at(k) : ex(0); };
  // v' = (alpha v + beta)/P solved: mu = exp(-int alpha/P), first integral mu v - int mu beta/P.
  const auto linear = [&](const ex& alpha, const ex& beta, int power, const ex& shift) -> std::optional<FamilyForm> {
    const auto I = integrals::integrate(GiNaC::normal(-alpha / P), x);
    if (!I) return std::nullopt;
    const ex mu = GiNaC::normal(expr::exp_to_power(expr::exp_of(*I)));
    const auto J = integrals::integrate(GiNaC::normal(mu * beta / P), x);
    if (!J) return std::nullopt;
    return FamilyForm{mu, GiNaC::normal(-*J), power, shift};
  };
  std::vector<int> ks;
  for (const auto& [k, ck] : c) ks.push_back(k);
  const auto within = [&](std::initializer_list<int> allowed) {
    return std::all_of(ks.begin(), ks.end(), [&](int k) { return std::find(allowed.begin(), allowed.end(), k) != allowed.end(); });
  };
  if (within({0, 1})) return linear(at(1), at(0), 1, 0);
  if (!c.count(0) && ks.size() == 2 && c.count(1)) {  // Bernoulli
    const int n = ks.front() == 1 ? ks.back() : ks.front();
    return linear((1 - n) * at(1), (1 - n) * at(n), 1 - n, 0);
  }
  if (!c.count(0) && ks.size() == 1 && ks.front() != 1) {  // R = cn u^n: Bernoulli with c1 = 0
    const int n = ks.front();
    return linear(0, (1 - n) * at(n), 1 - n, 0);
  }
  if (within({0, 1, 2}) && c.count(2)) {  // Riccati: a known solution among R's roots
    const ex disc = GiNaC::normal(at(1) * at(1) - 4 * at(2) * at(0));
    for (int sign : {1, -1}) {
      const ex u1 = GiNaC::normal((-at(1) + sign * GiNaC::sqrt(disc)) / (2 * at(2)));
      if (!expr::vanishes(P * u1.diff(x) - (at(2) * u1 * u1 + at(1) * u1 + at(0)))) continue;
      if (auto f = linear(-(2 * at(2) * u1 + at(1)), -at(2), -1, u1)) return f;
    }
  }
  return std::nullopt;
}

namespace {

// y' = A y + b(x) with A constant (free of x and y): for each real eigenvalue lambda of A that
// factoring its characteristic polynomial gives (linear and quadratic factors) and each vector w
// of a basis of its left eigenspace (w A = lambda w), (w.y)' = lambda w.y + w.b, so
// exp(-lambda x) w.y - int exp(-lambda x) w.b dx is a first integral, linear in y. All n of them,
// or none (a Jordan block, complex eigenvalues or a failed quadrature: the general machinery).
std::vector<ex> constant_coefficient_integrals(const matching::Pde& pde, const std::vector<symbol>& y) {
  const std::size_t n = y.size();
  const symbol& x = pde.variables.front();
  GiNaC::matrix A(n, n), b(n, 1);
  GiNaC::exmap yzero;
  for (const auto& v : y) yzero[v] = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const ex F = pde.coefficients[i + 1].expand();
    for (std::size_t j = 0; j < n; ++j) {
      A(i, j) = GiNaC::normal(F.diff(y[j]));
      if (A(i, j).has(x)) return {};
      for (const auto& v : y)
        if (A(i, j).has(v)) return {};
    }
    b(i, 0) = GiNaC::normal(F.subs(yzero));
  }
  const symbol lambda("lambda");
  const auto charpoly = expr::cas_attempt([&] { return GiNaC::factor(A.charpoly(lambda)); });
  if (!charpoly) return {};
  std::vector<ex> roots;
  const ex fs = GiNaC::is_a<GiNaC::mul>(*charpoly) ? *charpoly : GiNaC::lst{*charpoly};
  for (std::size_t i = 0; i < fs.nops(); ++i) {
    const ex f = GiNaC::is_a<GiNaC::power>(fs.op(i)) ? fs.op(i).op(0) : fs.op(i);
    if (!f.has(lambda)) continue;
    const int deg = f.degree(lambda);
    const ex a2 = f.coeff(lambda, 2), a1 = f.coeff(lambda, 1), a0 = f.coeff(lambda, 0);
    if (deg == 1) {
      roots.push_back(GiNaC::normal(-a0 / a1));
    } else if (deg == 2) {
      const ex disc = GiNaC::normal(a1 * a1 - 4 * a2 * a0);
      if (GiNaC::is_a<GiNaC::numeric>(disc) && GiNaC::ex_to<GiNaC::numeric>(disc).is_negative()) return {};
      for (int sign : {1, -1}) roots.push_back(GiNaC::normal((-a1 + sign * GiNaC::sqrt(disc)) / (2 * a2)));
    } else {
      return {};
    }
  }
  // In a fixed order (by printed form, not GiNaC's): the constants' names follow it.
  std::sort(roots.begin(), roots.end(), [](const ex& a, const ex& b) { return expr::print(a) < expr::print(b); });
  roots.erase(std::unique(roots.begin(), roots.end(), [](const ex& a, const ex& b) { return expr::equal(a, b); }),
              roots.end());
  std::vector<ex> out;
  for (const ex& l : roots) {
    GiNaC::matrix shifted = A;
    for (std::size_t i = 0; i < n; ++i) shifted(i, i) = shifted(i, i) - l;
    const auto W = expr::cas_attempt([&] { return matching::left_annihilator(shifted); });
    if (!W) return {};
    const ex decay = expr::exp_of(-l * x);
    for (unsigned r = 0; r < W->rows(); ++r) {  // a basis of the left eigenspace
      ex wy = 0, wb = 0;
      for (std::size_t j = 0; j < n; ++j) wy += (*W)(r, j) * y[j], wb += (*W)(r, j) * b(j, 0);
      const auto J = integrals::integrate(GiNaC::normal(decay * wb), x);
      if (!J) return {};
      out.push_back(decay * wy - *J);
    }
  }
  if (out.size() != n) return {};  // a Jordan block: fewer eigenvectors than n
  return out;
}

struct State {
  std::vector<std::pair<std::size_t, ex>> values;  // unknown index -> value (may hold other unknowns)
  std::vector<Constant> constants;
  std::vector<std::string> free, steps;
  std::vector<Solved> pdes;
  std::size_t pe_terms = 0;  // nonzero entries of G_perp M_d M^-1 (the potential-energy PDE's)
  int integrations = 0;      // integration constants so far (C, C2, ...)
};

class Solver {
 public:
  Solver(const std::vector<Unknown>& us, const model::Model& m, expr::SymbolTable& table, const Deadline& deadline)
      : us_(us), m_(m), table_(table), deadline_(deadline) {}

  // Every unknown of the state replaced by its value (values may refer to other unknowns).
  ex apply(const State& st, const ex& e) const {
    GiNaC::exmap sub;
    for (const auto& [i, v] : st.values) {
      const GiNaC::exmap s = substitution(us_[i], v);
      sub.insert(s.begin(), s.end());
    }
    ex r = e;
    for (std::size_t k = 0; k <= us_.size() && !sub.empty(); ++k) {
      const ex next = r.subs(sub, GiNaC::subs_options::no_pattern);
      if (next.is_equal(r)) break;
      r = next;
    }
    return r;
  }

  // A condition after the substitution: its essential polynomial, or 0.
  ex reduce(const State& st, const ex& c, const ex& det) const {
    const ex e = GiNaC::normal(apply(st, c)).numer();
    if (expr::unknown_function_calls(e).empty()) return expr::vanishes(e) ? ex(0) : e;
    return essential_part(e, det);
  }

  // A constant: the spec's parameter of that name when it declares one no expression uses,
  // else a new name.
  Constant constant(const std::string& preferred, const std::string& role) {
    Constant c{table_.internal_symbol(preferred), role, std::nullopt, std::nullopt, 0};
    for (const auto& par : m_.spec.parameters)
      if (par.name == preferred && !used(par.symbol)) {
        c.symbol = par.symbol;
        c.value = par.value;
        for (const auto& t : m_.spec.tune)
          if (t.symbol.is_equal(par.symbol)) c.box = std::make_pair(t.lo, t.hi);
      }
    return c;
  }

  std::optional<State> run(State st, std::vector<ex> conds, int depth) {
    deadline_.check();
    if (depth > 32) {
      failure_ = "the kinetic-energy conditions need more than 32 steps";
      return std::nullopt;
    }
    const ex det = GiNaC::normal(apply(st, md_det_)).numer();
    std::vector<ex> live;
    for (const auto& c : conds) {
      const ex r = reduce(st, c, det);
      if (r.is_zero()) continue;
      if (expr::unknown_function_calls(r).empty()) {
        failure_ = "a kinetic-energy condition reduces to " + show(r) + " = 0";
        return std::nullopt;
      }
      live.push_back(r);
    }
    if (live.empty()) return finish(std::move(st));
    std::stable_sort(live.begin(), live.end(), [&](const ex& a, const ex& b) {
      const std::size_t na = occurring(a, us_).first.size(), nb = occurring(b, us_).first.size();
      return na != nb ? na < nb : simpler(a, b);
    });
    if (live.size() >= 2) {
      const std::string before = failure_;
      if (auto r = ode_system(st, live, depth)) return r;
      failure_ = before;
    }
    const ex c = live.front();
    const std::vector<ex> rest(live.begin() + 1, live.end());
    const std::vector<ex> factors = unknown_factors(c);
    if (factors.size() > 1) {  // a product = 0: each factor a case
      // Every case is tried; of the admissible ones the one whose potential-energy PDE keeps the
      // most derivatives of V_d (a case that removes one shapes fewer coordinates), the first
      // of those in the order tried.
      std::vector<std::string> notes;
      std::optional<State> best;
      std::size_t best_k = 0;
      for (std::size_t k = 0; k < factors.size(); ++k) {
        State s = st;
        s.steps.push_back(fmt::format("case {} of {}: {} = 0", k + 1, factors.size(), show(factors[k])));
        std::vector<ex> cs{factors[k]};
        cs.insert(cs.end(), rest.begin(), rest.end());
        auto r = run(std::move(s), cs, depth + 1);
        if (!r) {
          notes.push_back(fmt::format("case {} ({} = 0) rejected: {}", k + 1, show(factors[k]), failure_));
        } else if (!best || r->pe_terms > best->pe_terms) {
          if (best)
            notes.push_back(fmt::format("case {} admissible, not taken: its potential-energy PDE has fewer terms",
                                        best_k + 1));
          best = std::move(r);
          best_k = k;
        } else {
          notes.push_back(fmt::format("case {} admissible, not taken: its potential-energy PDE has {} terms", k + 1,
                                      r->pe_terms < best->pe_terms ? "fewer" : "no more"));
        }
      }
      if (best) {
        best->steps.insert(best->steps.begin() + static_cast<long>(st.steps.size()) + 1, notes.begin(), notes.end());
        return best;
      }
      failure_ = fmt::format("no case of {} = 0 gives an admissible M_d ({})", show(c), fmt::join(notes, "; "));
      return std::nullopt;
    }
    const auto [all, with_d] = occurring(c, us_);
    if (with_d.empty()) return algebraic(std::move(st), c, all, rest, depth);
    // Derivatives: the first unknown with one is solved for, the others in c are left free.
    const std::size_t target = with_d.front();
    State s = st;
    for (std::size_t i : all)
      if (i != target) s = make_free(std::move(s), i, fmt::format("left free by {} = 0", show(c)));
    std::vector<ex> mine{GiNaC::normal(apply(s, c)).numer()}, others;
    for (const auto& r : rest) {
      const ex e = GiNaC::normal(apply(s, r)).numer();
      const auto occ = occurring(e, us_).first;
      (occ.size() == 1 && occ.front() == target ? mine : others).push_back(e);
    }
    if (auto r = ode(std::move(s), target, mine, others, depth)) return r;
    // Else, when some unknowns of c occur without derivatives: those with derivatives left free
    // instead, and c solved algebraically for the others.
    if (with_d.size() == all.size()) return std::nullopt;
    const std::string ode_failure = failure_;
    for (std::size_t i : with_d)
      st = make_free(std::move(st), i, fmt::format("left free by {} = 0 (its ODE: {})", show(c), ode_failure));
    std::vector<ex> cs{c};
    cs.insert(cs.end(), rest.begin(), rest.end());
    if (auto r = run(std::move(st), cs, depth + 1)) return r;
    failure_ = ode_failure + "; with it left free: " + failure_;
    return std::nullopt;
  }

  std::string failure() const { return failure_; }
  void set_det(const ex& det) { md_det_ = det; }

 private:
  bool used(const symbol& p) const {
    auto in = [&](const GiNaC::matrix& M) {
      for (unsigned i = 0; i < M.rows(); ++i)
        for (unsigned j = 0; j < M.cols(); ++j)
          if (M(i, j).has(p)) return true;
      return false;
    };
    bool u = m_.V.has(p) || in(m_.M) || in(m_.G) || in(m_.M_d) || in(m_.Md_Minv) || in(m_.Kv);
    for (const auto& [x, v] : m_.equilibrium) u = u || v.has(p);
    return u;
  }

  bool known(const State& st, std::size_t i) const {
    return std::any_of(st.values.begin(), st.values.end(), [&](const auto& v) { return v.first == i; });
  }

  State make_free(State st, std::size_t i, const std::string& why) {
    if (known(st, i)) return st;
    Constant k = constant(us_[i].name + "_0", us_[i].name + " (free: " + why + ")");
    st.values.push_back({i, k.symbol});
    st.free.push_back(us_[i].name);
    st.steps.push_back(fmt::format("{} {}: taken constant, {} = {}", us_[i].name, why, us_[i].name,
                                   k.symbol.get_name()));
    st.constants.push_back(std::move(k));
    return st;
  }

  // c = 0 without derivatives: solved for the first unknown (spec order) occurring as A f^k + B.
  std::optional<State> algebraic(State st, const ex& c, const std::vector<std::size_t>& all,
                                 const std::vector<ex>& rest, int depth) {
    GiNaC::exmap repl;
    const ex P = c.to_polynomial(repl).expand();
    for (std::size_t i : all) {
      ex u;  // the symbol standing for f(args)
      for (const auto& [s, v] : repl)
        if (v.is_equal(us_[i].call)) u = s;
      if (u.is_zero() || !GiNaC::is_a<symbol>(u)) continue;
      const int k = P.degree(u);
      if (k < 1) continue;
      const ex A = P.coeff(u, k), B = P.coeff(u, 0);
      if (!(P - A * GiNaC::pow(u, k) - B).expand().is_zero()) continue;
      const ex a = A.subs(repl, GiNaC::subs_options::no_pattern), b = B.subs(repl, GiNaC::subs_options::no_pattern);
      if (expr::vanishes(a)) continue;
      const ex base = GiNaC::normal(-b / a);
      if (has_derivative(base)) continue;
      std::vector<int> signs{1};
      if (k % 2 == 0 && !base.is_zero()) signs.push_back(-1);
      std::string failed;
      for (int sign : signs) {
        const ex value = base.is_zero() ? ex(0) : GiNaC::normal(sign * GiNaC::pow(base, GiNaC::numeric(1, k)));
        State s = st;
        s.values.push_back({i, value});
        s.steps.push_back(fmt::format("{} = {} (from {} = 0)", us_[i].name, show(value), show(c)));
        if (auto r = run(std::move(s), rest, depth + 1)) return r;
        failed = failure_;
      }
      failure_ = fmt::format("{} = 0 solved for {}: {}", show(c), us_[i].name, failed);
      return std::nullopt;
    }
    failure_ = fmt::format("the algebraic condition {} = 0 is not of the form A f^k + B in any unknown f", show(c));
    return std::nullopt;
  }

  // A first-order system: the conditions with derivatives, in the unknowns S (all of one
  // argument x), as many as S has and linear in their derivatives with a nonsingular matrix,
  // are y' = F(x, y). Its characteristic PDE u_x + F . grad_y u = 0 has n first integrals
  // I_k(x, y) (the first-integral machinery); I_k = C_k replace the system, as algebraic
  // conditions solved by the steps that follow (a linear system's integrals are linear in y).
  std::optional<State> ode_system(const State& st, const std::vector<ex>& live, int depth) {
    std::vector<ex> system, others;
    std::vector<std::size_t> S;
    for (const auto& c : live) {
      const auto [all, with_d] = occurring(c, us_);
      if (with_d.empty()) {
        others.push_back(c);
        continue;
      }
      system.push_back(c);
      for (std::size_t i : all)
        if (std::find(S.begin(), S.end(), i) == S.end()) S.push_back(i);
    }
    if (system.size() < 2 || system.size() != S.size()) return std::nullopt;
    std::sort(S.begin(), S.end());
    for (const auto& c : others)
      for (std::size_t i : occurring(c, us_).first)
        if (std::find(S.begin(), S.end(), i) != S.end()) return std::nullopt;  // S also in an algebraic one
    const std::vector<symbol>& xs = us_[S.front()].args;
    if (xs.size() != 1) return std::nullopt;
    const symbol x = xs.front();
    for (std::size_t i : S)
      if (us_[i].args.size() != 1 || !us_[i].args.front().is_equal(x)) return std::nullopt;
    // f_i(x) -> y_i, f_i'(x) -> d_i.
    const std::size_t n = S.size();
    std::vector<symbol> y, d;
    GiNaC::exmap rep, calls;
    for (std::size_t k = 0; k < n; ++k) {
      y.emplace_back(us_[S[k]].name), d.emplace_back("d" + us_[S[k]].name);
      calls[us_[S[k]].call] = y.back();
    }
    GiNaC::matrix E(n, n), b(n, 1);
    for (std::size_t r = 0; r < n; ++r) {
      ex c = system[r];
      for (const ex& call : expr::unknown_function_calls(c)) {
        if (!GiNaC::is_a<GiNaC::fderivative>(call)) continue;
        const auto& fd = GiNaC::ex_to<GiNaC::fderivative>(call);
        for (std::size_t k = 0; k < n; ++k)
          if (fd.get_serial() == GiNaC::ex_to<GiNaC::function>(us_[S[k]].call).get_serial())
            rep[call] = d[k];
      }
      c = c.subs(rep, GiNaC::subs_options::no_pattern).subs(calls, GiNaC::subs_options::no_pattern);
      if (!expr::unknown_function_calls(c).empty()) return std::nullopt;
      GiNaC::exmap dzero;
      for (const auto& dk : d) dzero[dk] = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const ex a = GiNaC::normal(c.diff(d[k]));
        for (const auto& dj : d)
          if (a.has(dj)) return std::nullopt;  // not linear in the derivatives
        E(r, k) = a;
      }
      b(r, 0) = GiNaC::normal(-c.subs(dzero));
    }
    if (expr::vanishes(E.determinant())) return std::nullopt;
    GiNaC::matrix dv(n, 1);
    for (std::size_t k = 0; k < n; ++k) dv(k, 0) = d[k];
    const auto F = expr::cas_attempt([&] { return E.solve(dv, b); });
    if (!F) return std::nullopt;
    matching::Pde pde;
    pde.unknown = symbol("U");
    pde.variables = {x};
    pde.coefficients = {1};
    for (std::size_t k = 0; k < n; ++k) {
      const ex Fk = GiNaC::normal((*F)(k, 0));
      for (const auto& q : m_.coordinates)
        if (!q.is_equal(x) && Fk.has(q)) return std::nullopt;
      pde.variables.push_back(y[k]);
      pde.coefficients.push_back(Fk);
    }
    pde.rhs = 0;
    pde.origin = "kinetic-energy matching (J_2 eliminated), as a first-order system";
    std::vector<ex> integrals = constant_coefficient_integrals(pde, y);
    std::optional<Solved> ks;
    if (integrals.size() != n) {
      std::vector<pfaffian::System> none;
      ks = solve_one({&pde}, deadline_, none, m_.parameter_values);
      if (ks->timed_out) throw Timeout();
      if (ks->invariants.size() != n) return std::nullopt;
      integrals.clear();
      for (const auto& inv : ks->invariants) integrals.push_back(inv.value);
    }
    State s = st;
    std::vector<ex> conds;
    GiNaC::exmap back;
    for (std::size_t k = 0; k < n; ++k) back[y[k]] = us_[S[k]].call;
    std::vector<std::string> shown;
    for (const auto& inv : integrals) {
      Constant C = constant(s.integrations == 0 ? "C" : "C" + std::to_string(s.integrations + 1),
                            "integration constant of the system in " + names(S));
      ++s.integrations;
      conds.push_back(GiNaC::normal(inv.subs(back, GiNaC::subs_options::no_pattern) - C.symbol).numer());
      shown.push_back(fmt::format("{} = {}", show(inv), C.symbol.get_name()));
      s.constants.push_back(std::move(C));
    }
    if (ks) s.pdes.push_back(*ks);
    s.steps.push_back(fmt::format("{} from their kinetic-energy ODEs, a first-order system: first integrals {}",
                                  names(S), fmt::join(shown, ", ")));
    conds.insert(conds.end(), others.begin(), others.end());
    if (auto r = run(std::move(s), conds, depth + 1)) return r;
    failure_ = fmt::format("the system in {}: {}", names(S), failure_);
    return std::nullopt;
  }

  std::string names(const std::vector<std::size_t>& S) const {
    std::vector<std::string> v;
    for (std::size_t i : S) v.push_back(us_[i].name);
    return fmt::format("{}", fmt::join(v, ", "));
  }

  // The conditions `mine` on unknown i alone: its PDE, a one-constant family.
  std::optional<State> ode(State st, std::size_t i, const std::vector<ex>& mine, const std::vector<ex>& others,
                           int depth) {
    const Unknown& f = us_[i];
    const symbol u(f.name);
    Pdes p = one_unknown_pdes(mine, f, u, m_.coordinates);
    if (!p.reason.empty()) {
      failure_ = p.reason;
      return std::nullopt;
    }
    std::vector<const matching::Pde*> ptrs;
    for (const auto& e : p.pdes) ptrs.push_back(&e);
    std::vector<pfaffian::System> none;
    Solved ks = solve_one(ptrs, deadline_, none, m_.parameter_values);
    if (ks.timed_out) throw Timeout();
    auto form = family_form(ks, u);
    if (!form && p.pdes.size() == 1 && f.args.size() == 1) form = ode_by_substitution(p.pdes.front(), u);
    if (!form) {
      failure_ = "no first integral of the kinetic-energy PDE of " + f.name + " is of the form A " + f.name +
                 "^k + B";
      return std::nullopt;
    }
    Constant C = constant(st.integrations == 0 ? "C" : "C" + std::to_string(st.integrations + 1),
                          "integration constant of " + f.name);
    std::vector<int> signs{1};
    if (form->power % 2 == 0) signs.push_back(-1);
    std::string failed;
    for (int sign : signs) {
      const ex value = family_value(*form, C.symbol, sign);
      State s = st;
      s.values.push_back({i, value});
      s.constants.push_back(C);
      ++s.integrations;
      s.pdes.push_back(ks);
      s.steps.push_back(fmt::format("{} from its kinetic-energy {}: first integral {}, {} = {} ({} constant)", f.name,
                                    f.args.size() == 1 ? "ODE" : "PDE",
                                    ks.invariants.empty() ? show(u - value) : show(ks.invariants.front().value),
                                    f.name, show(value), C.symbol.get_name()));
      if (auto r = run(std::move(s), others, depth + 1)) return r;
      failed = failure_;
    }
    failure_ = failed;
    return std::nullopt;
  }

  // Every condition holds; the unknowns no condition reached are free. M_d must be nonsingular
  // and (x* given) positive definite at x* for some value of the constants.
  std::optional<State> finish(State st) {
    for (std::size_t i = 0; i < us_.size(); ++i)
      if (!known(st, i)) st = make_free(std::move(st), i, "in no kinetic-energy condition");
    GiNaC::matrix Md(m_.M_d.rows(), m_.M_d.cols());
    for (unsigned a = 0; a < Md.rows(); ++a)
      for (unsigned b = 0; b < Md.cols(); ++b) Md(a, b) = GiNaC::normal(apply(st, m_.M_d(a, b)));
    if (expr::vanishes(Md.determinant())) {
      failure_ = "M_d is singular";
      return std::nullopt;
    }
    if (!written(st, Md)) return std::nullopt;
    const GiNaC::matrix row = matching::left_annihilator(m_.G).mul(m_.Md_Minv);
    st.pe_terms = 0;
    for (unsigned a = 0; a < row.rows(); ++a)
      for (unsigned b = 0; b < row.cols(); ++b)
        if (!expr::vanishes(apply(st, row(a, b)))) ++st.pe_terms;
    return st;
  }

  // The first values of the free constants (the spec's where it gives them) for which M_d(q*)
  // is positive definite (nonsingular without x*): where the design search starts.
  bool written(State& st, const GiNaC::matrix& Md) {
    static const GiNaC::numeric kTry[] = {1, 2, 10, 100, GiNaC::numeric(1, 10), GiNaC::numeric(1, 100),
                                          -1, -2, -10, -100, GiNaC::numeric(-1, 10), GiNaC::numeric(-1, 100), 0};
    GiNaC::exmap point = m_.parameter_values;
    for (const auto& [x, v] : m_.equilibrium) point[x] = v.subs(m_.parameter_values);
    if (m_.equilibrium.empty())  // a fixed generic point, where only nonsingularity is asked
      for (std::size_t i = 0; i < m_.coordinates.size(); ++i)
        point[m_.coordinates[i]] = GiNaC::numeric(static_cast<int>(3 + 2 * i), 10);
    std::vector<std::size_t> open;
    for (std::size_t k = 0; k < st.constants.size(); ++k) {
      if (st.constants[k].value) point[st.constants[k].symbol] = *st.constants[k].value;
      else open.push_back(k);
    }
    std::vector<std::size_t> idx(open.size(), 0);
    const std::size_t nt = std::size(kTry);
    for (std::size_t tries = 0; tries < 4096; ++tries) {
      GiNaC::exmap at = point;
      for (std::size_t j = 0; j < open.size(); ++j) {
        const Constant& k = st.constants[open[j]];
        GiNaC::numeric v = kTry[idx[j]];
        if (k.box) v = k.box->first + (k.box->second - k.box->first) * GiNaC::numeric(static_cast<int>(idx[j]) + 1, nt + 1);
        at[k.symbol] = v;
      }
      if (admissible(Md, at)) {
        for (auto& k : st.constants) k.written = GiNaC::ex_to<GiNaC::numeric>(at[k.symbol]);
        return true;
      }
      std::size_t j = 0;  // the next combination, the first constant fastest
      while (j < idx.size() && ++idx[j] == nt) idx[j++] = 0;
      if (j == idx.size()) break;
    }
    failure_ = m_.equilibrium.empty() ? "M_d is singular for every value of the constants tried"
                                      : "M_d(q*) is not positive definite for any value of the constants tried";
    return false;
  }

  bool admissible(const GiNaC::matrix& Md, const GiNaC::exmap& at) const {
    std::vector<std::vector<double>> a(Md.rows(), std::vector<double>(Md.cols()));
    for (unsigned i = 0; i < Md.rows(); ++i)
      for (unsigned j = 0; j < Md.cols(); ++j) {
        std::optional<double> v;
        expr::cas_attempt([&] { v = expr::evaluate(Md(i, j), at); }, [&](const std::exception&) {});
        if (!v || !std::isfinite(*v)) return false;
        a[i][j] = *v;
      }
    if (m_.equilibrium.empty()) {  // nonsingular at the generic point `at`
      GiNaC::matrix A(Md.rows(), Md.cols());
      for (unsigned i = 0; i < Md.rows(); ++i)
        for (unsigned j = 0; j < Md.cols(); ++j) A(i, j) = a[i][j];
      return std::abs(GiNaC::ex_to<GiNaC::numeric>(A.determinant().evalf()).to_double()) > 1e-12;
    }
    return model::min_eigenvalue(a) > 1e-9;
  }

  const std::vector<Unknown>& us_;
  const model::Model& m_;
  expr::SymbolTable& table_;
  const Deadline& deadline_;
  ex md_det_;
  std::string failure_;
};

}  // namespace

ex essential_part(const ex& c, const ex& det) {
  GiNaC::exmap repl;
  ex P = c.to_polynomial(repl).expand();
  std::vector<symbol> values, derivatives;  // temporary symbols standing for f(...), D[k](f)(...)
  for (const auto& [s, v] : repl) {
    if (expr::unknown_function_calls(v).empty()) continue;
    (GiNaC::is_a<GiNaC::fderivative>(v) ? derivatives : values).push_back(GiNaC::ex_to<symbol>(s));
  }
  if (values.empty() && derivatives.empty()) return c;
  std::vector<symbol> unknowns = values;
  unknowns.insert(unknowns.end(), derivatives.begin(), derivatives.end());
  auto has_unknown = [&](const ex& e) {
    for (const auto& u : unknowns)
      if (e.has(u)) return true;
    return false;
  };
  // The content: the gcd of the coefficients of the monomials in the unknowns, smallest
  // first (their gcd is small quickly, and then cheap).
  auto without_content = [&](const ex& Q) {
    GiNaC::exmap coeffs;
    const ex terms = GiNaC::is_a<GiNaC::add>(Q) ? Q : GiNaC::lst{Q};
    for (std::size_t i = 0; i < terms.nops(); ++i) {
      const ex t = terms.op(i);
      ex mono = 1, rest = 1;
      const ex factors = GiNaC::is_a<GiNaC::mul>(t) ? t : GiNaC::lst{t};
      for (std::size_t j = 0; j < factors.nops(); ++j) (has_unknown(factors.op(j)) ? mono : rest) *= factors.op(j);
      coeffs[mono] += rest;
    }
    std::vector<ex> cs;
    for (const auto& [m, k] : coeffs)
      if (!k.is_zero()) cs.push_back(k);
    std::sort(cs.begin(), cs.end(), [](const ex& a, const ex& b) { return expr::tree_size(a) < expr::tree_size(b); });
    ex g = 0;
    for (const auto& k : cs) {
      g = g.is_zero() ? k : GiNaC::gcd(g, k);
      if (GiNaC::is_a<GiNaC::numeric>(g)) return Q;
    }
    ex q;
    return !g.is_zero() && GiNaC::divide(Q, g, q) ? q.expand() : Q;
  };
  // Powers of det(M_d)'s part that carries the unknowns, then the content.
  const ex D = without_content(det.to_polynomial(repl).expand());
  ex q;
  if (has_unknown(D) && GiNaC::is_a<GiNaC::add>(D))
    for (int k = 0; k < 16 && GiNaC::divide(P, D, q); ++k) P = q.expand();
  P = without_content(P);
  if (!linear_in(P, derivatives)) {
    const ex f = GiNaC::factor(P);
    ex keep = 1;
    const ex fs = GiNaC::is_a<GiNaC::mul>(f) ? f : GiNaC::lst{f};
    for (std::size_t i = 0; i < fs.nops(); ++i) {
      const ex b = GiNaC::is_a<GiNaC::power>(fs.op(i)) ? fs.op(i).op(0) : fs.op(i);
      if (has_unknown(b)) keep *= b;
    }
    P = keep;
  }
  return P.subs(repl, GiNaC::subs_options::no_pattern).expand();
}

GiNaC::exmap substitution(const Unknown& f, const ex& value) {
  GiNaC::exmap sub;
  sub[f.call] = value;
  const auto& fn = GiNaC::ex_to<GiNaC::function>(f.call);
  for (std::size_t k = 0; k < f.args.size(); ++k) {
    GiNaC::paramset ps{static_cast<unsigned>(k)};
    sub[GiNaC::fderivative(fn.get_serial(), ps, GiNaC::exvector(f.call.begin(), f.call.end()))] =
        value.diff(f.args[k]);
  }
  return sub;
}

Pdes one_unknown_pdes(const std::vector<ex>& conditions, const Unknown& f, const symbol& u,
                      const std::vector<symbol>& coordinates) {
  Pdes out;
  std::vector<symbol> d;
  for (std::size_t k = 0; k < f.args.size(); ++k) d.emplace_back("d" + std::to_string(k));
  auto fail = [&](std::string why) {
    if (out.reason.empty()) out.reason = std::move(why);
  };
  for (const auto& c : conditions) {
    auto cs = to_symbols(c, f.call, u, d);
    if (!cs) {
      fail("the kinetic-energy conditions are not first order in " + f.name);
      break;
    }
    matching::Pde p;
    p.unknown = u;
    p.variables = f.args;
    GiNaC::exmap dzero;
    for (const auto& di : d) dzero[di] = 0;
    for (const auto& di : d) {
      const ex P = GiNaC::normal(cs->diff(di));
      for (const auto& dj : d)
        if (P.has(dj)) fail("the kinetic-energy conditions are not linear in the derivatives of " + f.name);
      p.coefficients.push_back(P);
    }
    p.rhs = GiNaC::normal(-cs->subs(dzero));
    for (const auto& q : coordinates)
      if (std::find(f.args.begin(), f.args.end(), q) == f.args.end())
        for (const auto& e : p.coefficients)
          if (e.has(q) || p.rhs.has(q))
            fail("the conditions depend on " + q.get_name() + ", which " + f.name + " does not take as an argument");
    if (std::all_of(p.coefficients.begin(), p.coefficients.end(), [](const ex& e) { return e.is_zero(); }))
      fail("a kinetic-energy condition is algebraic in " + f.name);
    p.origin = "kinetic-energy matching (J_2 eliminated)";
    out.pdes.push_back(p);
  }
  if (!out.reason.empty()) out.pdes.clear();
  return out;
}

std::optional<FamilyForm> family_form(const Solved& s, const symbol& u) {
  // An invariant linear in u first (the classical case), then A u^k + B (k = 2, 3, 4).
  for (int k = 1; k <= 4; ++k)
    for (const auto& inv : s.invariants) {
      if (!inv.value.has(u)) continue;
      const ex A = GiNaC::normal(inv.value.diff(u) / (k * GiNaC::pow(u, k - 1)));
      if (A.has(u) || A.is_zero()) continue;
      const ex B = GiNaC::normal(inv.value - A * GiNaC::pow(u, k));
      if (B.has(u)) continue;
      return FamilyForm{A, B, k};
    }
  // A quadratic a u^2 + b u + c (an exact equation's integral, say): a (u + b/(2a))^2 + c -
  // b^2/(4a), the form A (u - u1)^2 + B.
  for (const auto& inv : s.invariants) {
    const ex p = GiNaC::expand(inv.value);
    if (!p.has(u) || !p.is_polynomial(u) || p.degree(u) != 2) continue;
    const ex a = GiNaC::normal(p.coeff(u, 2)), b = GiNaC::normal(p.coeff(u, 1)), c = GiNaC::normal(p.coeff(u, 0));
    if (a.has(u) || b.has(u) || c.has(u) || expr::vanishes(a)) continue;
    return FamilyForm{a, GiNaC::normal(c - b * b / (4 * a)), 2, GiNaC::normal(-b / (2 * a))};
  }
  // A linear PDE (the conditions free of f itself): f = Phi(invariants) + particular.
  if (!s.implicit && !s.multiplier && s.particular) return FamilyForm{1, -*s.particular, 1};
  return std::nullopt;
}

ex family_value(const FamilyForm& f, const ex& C, int sign) {
  const ex base = GiNaC::normal((C - f.B) / f.A);
  if (f.power == 1) return f.shift + base;
  if (f.power == -1) return f.shift + 1 / base;
  return f.shift + sign * GiNaC::pow(base, GiNaC::numeric(1, f.power));
}

System solve_system(const std::vector<ex>& conditions, const std::vector<Unknown>& unknowns, const model::Model& m,
                    expr::SymbolTable& table, const Deadline& deadline) {
  System out;
  Solver solver(unknowns, m, table, deadline);
  solver.set_det(m.M_d.determinant());
  auto st = solver.run(State{}, conditions, 0);
  if (!st) {
    out.reason = solver.failure();
    return out;
  }
  // Every value in the constants and q alone, a constant the spec fixes at its value (as a
  // one-unknown family's is), and each condition verified by substitution.
  GiNaC::exmap fixed;
  for (const auto& c : st->constants)
    if (c.value) fixed[c.symbol] = *c.value;
  for (std::size_t i = 0; i < unknowns.size(); ++i)
    for (const auto& [j, v] : st->values)
      if (j == i) {
        const ex value = GiNaC::normal(solver.apply(*st, v).subs(fixed, GiNaC::subs_options::no_pattern));
        out.values.push_back({unknowns[i].name, value});
        const GiNaC::exmap s = substitution(unknowns[i], value);
        out.substitution.insert(s.begin(), s.end());
      }
  for (const auto& c : conditions)
    if (!expr::vanishes(c.subs(out.substitution, GiNaC::subs_options::no_pattern))) {
      out.reason = "the solved M_d does not satisfy the kinetic-energy condition " + expr::print(c) + " = 0";
      return out;
    }
  out.solved = true;
  out.constants = std::move(st->constants);
  out.free = std::move(st->free);
  out.steps = std::move(st->steps);
  out.pdes = std::move(st->pdes);
  return out;
}

}  // namespace idapbc::solution::ke
