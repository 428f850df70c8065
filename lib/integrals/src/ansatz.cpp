// Undetermined coefficients over the equation's atoms (see ansatz.hpp).
#include "idapbc/integrals/ansatz.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <tuple>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"

namespace idapbc::integrals {

namespace {

using GiNaC::ex;
using GiNaC::symbol;

constexpr std::size_t kMaxBasis = 90;

// The generators of the ansatz and the rules to differentiate them.
class AtomSpace {
 public:
  // `polynomial` says which variables are also polynomial generators.
  // `reciprocals`: polynomials F whose reciprocals 1/F are generators too (their derivative
  // -F'/F^2 closes over the generators), substituted back before the identities are read.
  AtomSpace(const std::vector<symbol>& x, const std::vector<ex>& exprs, const std::vector<bool>& polynomial,
            const std::vector<ex>& reciprocals = {})
      : x_(x) {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (polynomial[i]) gens_.push_back(x[i]);
    for (const auto& F : reciprocals) {
      symbol rs("q_" + std::to_string(gens_.size()));
      gens_.push_back(rs);
      backward_[rs] = 1 / F;
      reciprocal_[rs] = 1 / F;
      std::vector<ex> da;
      for (const auto& v : x) da.push_back(-rs * rs * F.diff(v));
      derivs_[rs] = da;
    }
    std::vector<ex> prepared;
    for (const auto& e : exprs) prepared.push_back(expr::merge_exp(expr::expand_trig(e)));
    find_exp_bases(prepared);
    for (const auto& e : prepared) collect(split_exp(e));
    finish();
  }

  bool ok() const { return ok_; }
  const std::vector<symbol>& generators() const { return gens_; }

  ex to_atoms(const ex& e) const {
    return split_exp(expr::merge_exp(expr::expand_trig(e))).subs(forward_, GiNaC::subs_options::no_pattern);
  }
  // The reciprocal generators replaced by 1/F (an expression in the other generators).
  ex unreciprocal(const ex& e) const {
    return reciprocal_.empty() ? e : e.subs(reciprocal_, GiNaC::subs_options::no_pattern);
  }
  ex from_atoms(const ex& e) const { return expr::merge_exp(e.subs(backward_, GiNaC::subs_options::no_pattern)); }

  bool supported(const ex& atomized) const {
    // No function of the variables may remain.
    bool bad = false;
    std::function<void(const ex&)> walk = [&](const ex& e) {
      if (bad) return;
      if ((GiNaC::is_a<GiNaC::function>(e) ||
           (GiNaC::is_a<GiNaC::power>(e) && !GiNaC::is_a<GiNaC::numeric>(e.op(1)))) &&
          depends(e)) {
        bad = true;
        return;
      }
      if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
          !GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer() && depends(e.op(0))) {
        bad = true;
        return;
      }
      for (std::size_t i = 0; i < e.nops(); ++i) walk(e.op(i));
    };
    walk(atomized);
    return !bad;
  }

  // Total derivative d/dx_i of an expression in the generators.
  ex diff(const ex& p, std::size_t i) const {
    ex d = p.diff(x_[i]);
    for (const auto& [a, da] : derivs_) {
      if (!p.has(a)) continue;
      const ex& dai = da[i];
      if (!dai.is_zero()) d += p.diff(GiNaC::ex_to<symbol>(a)) * dai;
    }
    return d;
  }

  // Reduction modulo the relations sin^2 + cos^2 = 1 and r^2 = h.
  // GiNaC::rem takes polynomials over the rationals: constants such as log(2) or sqrt(3)
  // are temporary symbols meanwhile.
  ex reduce(const ex& p) const {
    GiNaC::exmap repl;
    ex q = p.expand().to_rational(repl);
    for (const auto& [lead, rel] : relations_)
      q = GiNaC::rem(q, rel.to_rational(repl), GiNaC::ex_to<symbol>(lead));
    return q.subs(repl, GiNaC::subs_options::no_pattern).expand();
  }

  // Largest exponent allowed for a generator (sin-like generators: 1).
  int max_power(const symbol& g, int degree) const {
    for (const auto& [lead, rel] : relations_)
      if (lead == g) return 1;
    return degree;
  }

 private:
  bool depends(const ex& e) const {
    for (const auto& v : x_)
      if (e.has(v)) return true;
    return false;
  }

  // Exponentials of one variable with different rational rates, exp(x2) and exp(4 x2), as
  // integer powers of one atom exp(g x2) (g the rates' gcd; only when all the rates of that
  // variable have one sign, so that no negative power is needed): exp(x1/2 + 4 x2) is then
  // exp(x1/2) exp(x2)^4, and exp(x2) times exp(3 x2) meets it.
  void find_exp_bases(const std::vector<ex>& exprs) {
    std::vector<std::vector<GiNaC::numeric>> rates(x_.size());
    for (const auto& e : exprs)
      for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::function>(*it) || GiNaC::ex_to<GiNaC::function>(*it).get_name() != "exp") continue;
        const ex arg = it->op(0).expand();
        const ex terms = GiNaC::is_a<GiNaC::add>(arg) ? arg : GiNaC::lst{arg};
        for (std::size_t t = 0; t < terms.nops(); ++t)
          for (std::size_t i = 0; i < x_.size(); ++i) {
            const ex q = terms.op(t).coeff(x_[i], 1);
            if (GiNaC::is_a<GiNaC::numeric>(q) && !q.is_zero() && (terms.op(t) - q * x_[i]).is_zero())
              rates[i].push_back(GiNaC::ex_to<GiNaC::numeric>(q));
          }
      }
    for (std::size_t i = 0; i < x_.size(); ++i) {
      auto& r = rates[i];
      if (r.size() < 2) continue;
      bool pos = true, neg = true, distinct = false;
      GiNaC::numeric g = GiNaC::abs(r[0]);
      for (const auto& q : r) {
        pos = pos && q.is_positive();
        neg = neg && q.is_negative();
        distinct = distinct || q != r[0];
        const GiNaC::numeric a = GiNaC::abs(q);
        g = GiNaC::gcd(g.numer() * a.denom(), a.numer() * g.denom()) / (g.denom() * a.denom());
      }
      if (!distinct || !(pos || neg)) continue;
      // The atom's symbol stands in for exp(g x) at once (GiNaC would turn exp(g x)^k back
      // into exp(k g x)).
      const ex rate = neg ? ex(-g) : ex(g);
      symbol es("e_" + std::to_string(gens_.size()));
      add_atom(GiNaC::exp(rate * x_[i]), es);
      pending_.push_back({es, {es, rate * x_[i], 0}});
      exp_base_[x_[i]] = {rate, es};
    }
  }

  ex split_exp(const ex& e) const {
    if (exp_base_.empty()) return e;
    if (GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == "exp") {
      const ex arg = e.op(0).expand();
      const ex terms = GiNaC::is_a<GiNaC::add>(arg) ? arg : GiNaC::lst{arg};
      ex rest = 0, out = 1;
      for (std::size_t t = 0; t < terms.nops(); ++t) {
        bool taken = false;
        for (const auto& [v, base] : exp_base_) {
          const ex q = terms.op(t).coeff(v, 1);
          if (!GiNaC::is_a<GiNaC::numeric>(q) || q.is_zero() || !(terms.op(t) - q * v).is_zero()) continue;
          const ex k = q / base.first;
          if (!k.info(GiNaC::info_flags::posint)) continue;
          out *= GiNaC::pow(base.second, k);
          taken = true;
          break;
        }
        if (!taken) rest += terms.op(t);
      }
      return rest.is_zero() ? out : out * GiNaC::exp(rest);
    }
    struct Split : GiNaC::map_function {
      const AtomSpace& space;
      explicit Split(const AtomSpace& s) : space(s) {}
      ex operator()(const ex& c) override { return space.split_exp(c); }
    } split(*this);
    return e.map(split);
  }

  void add_atom(const ex& f, const symbol& s) {
    forward_[f] = s;
    backward_[s] = f;
    gens_.push_back(s);
  }

  void collect(const ex& e) {
    if (!ok_) return;
    if (GiNaC::is_a<GiNaC::function>(e) && depends(e)) {
      const std::string n = GiNaC::ex_to<GiNaC::function>(e).get_name();
      const ex g = e.op(0);
      collect(g);
      if (forward_.count(e)) return;
      if (n == "sin" || n == "cos") {
        ex s = GiNaC::sin(g), c = GiNaC::cos(g);
        if (forward_.count(s)) return;
        symbol ss("s_" + std::to_string(gens_.size())), cs("c_" + std::to_string(gens_.size()));
        add_atom(s, ss);
        add_atom(c, cs);
        pending_.push_back({ss, {cs, g, 1}});
        pending_.push_back({cs, {ss, g, -1}});
        relations_.push_back({ss, ss * ss + cs * cs - 1});
        return;
      }
      if (n == "exp") {
        symbol es("e_" + std::to_string(gens_.size()));
        add_atom(e, es);
        pending_.push_back({es, {es, g, 0}});
        return;
      }
      if (n == "log") {
        symbol ls("l_" + std::to_string(gens_.size()));
        add_atom(e, ls);
        pending_.push_back({ls, {ex(0), g, 2}});
        return;
      }
      if (n == "atan") {
        symbol as("a_" + std::to_string(gens_.size()));
        add_atom(e, as);
        pending_.push_back({as, {ex(0), g, 4}});
        return;
      }
      ok_ = false;
      return;
    }
    if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
        !GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer() && depends(e.op(0))) {
      const GiNaC::numeric& k = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
      collect(e.op(0));
      if (k.denom() != 2) {
        ok_ = false;
        return;
      }
      ex root = GiNaC::sqrt(e.op(0));
      if (!forward_.count(root)) {
        symbol rs("r_" + std::to_string(gens_.size()));
        add_atom(root, rs);
        pending_.push_back({rs, {rs, e.op(0), 3}});
        relations_.push_back({rs, rs * rs - e.op(0)});
      }
      // e = root^(2k) becomes a power of the root symbol
      forward_[e] = GiNaC::pow(forward_.at(root), k * 2);
      return;
    }
    for (std::size_t i = 0; i < e.nops(); ++i) collect(e.op(i));
  }

  // Derivatives of the atoms, once all are known.
  void finish() {
    for (auto& [a, rule] : pending_) {
      auto& [other, g, kind] = rule;
      std::vector<ex> da(x_.size());
      for (std::size_t i = 0; i < x_.size(); ++i) {
        ex gi = g.diff(x_[i]).subs(forward_, GiNaC::subs_options::no_pattern);
        switch (kind) {
          case 1: da[i] = other * gi; break;        // d sin = cos dg
          case -1: da[i] = -other * gi; break;      // d cos = -sin dg
          case 0: da[i] = other * gi; break;        // d exp = exp dg
          case 2: da[i] = gi / g.subs(forward_, GiNaC::subs_options::no_pattern); break;  // d log
          case 3: da[i] = gi / (2 * other); break;  // d sqrt
          case 4: da[i] = gi / (1 + GiNaC::pow(g.subs(forward_, GiNaC::subs_options::no_pattern), 2)); break;  // d atan
        }
      }
      derivs_[a] = da;
    }
    pending_.clear();
  }

  std::vector<symbol> x_;
  std::vector<symbol> gens_;
  GiNaC::exmap forward_, backward_;
  std::vector<std::pair<ex, std::tuple<ex, ex, int>>> pending_;
  std::map<ex, std::vector<ex>, GiNaC::ex_is_less> derivs_;
  std::vector<std::pair<ex, ex>> relations_;  // (leading symbol, relation)
  std::map<ex, std::pair<ex, symbol>, GiNaC::ex_is_less> exp_base_;
  GiNaC::exmap reciprocal_;  // generator -> 1/F  // x -> (g, the atom of exp(g x))
  bool ok_ = true;
};

// The number of monomials of total degree <= d in the generators (each within its
// max_power), counted before any is built: C(n + d, d) when no generator is capped.
std::size_t basis_size(const AtomSpace& space, int d) {
  std::vector<std::size_t> ways(static_cast<std::size_t>(d) + 1, 0);  // ways[t]: total degree t
  ways[0] = 1;
  for (const auto& g : space.generators()) {
    const int maxp = space.max_power(g, d);
    std::vector<std::size_t> next(ways.size(), 0);
    for (int t = 0; t <= d; ++t)
      for (int p = 0; p <= maxp && t + p <= d; ++p) next[t + p] = std::min<std::size_t>(next[t + p] + ways[t], 1u << 30);
    ways = std::move(next);
  }
  std::size_t total = 0;
  for (std::size_t w : ways) total = std::min<std::size_t>(total + w, 1u << 30);
  return total;
}

// Monomials of total degree <= d in the generators, as exponent vectors first: in the order
// of the generators' nested powers, then stably by total degree.
std::vector<ex> monomials(const AtomSpace& space, int d) {
  const auto& gens = space.generators();
  std::vector<std::vector<int>> out = {std::vector<int>(gens.size(), 0)};
  std::vector<int> totals = {0};
  for (std::size_t g = 0; g < gens.size(); ++g) {
    const int maxp = space.max_power(gens[g], d);
    std::vector<std::vector<int>> next;
    std::vector<int> next_totals;
    for (std::size_t m = 0; m < out.size(); ++m)
      for (int p = 0; p <= maxp && totals[m] + p <= d; ++p) {
        next.push_back(out[m]);
        next.back()[g] = p;
        next_totals.push_back(totals[m] + p);
      }
    out = std::move(next);
    totals = std::move(next_totals);
  }
  std::vector<std::size_t> order(out.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return totals[a] < totals[b]; });
  std::vector<ex> basis;
  basis.reserve(out.size());
  for (std::size_t i : order) {
    ex m = 1;
    for (std::size_t g = 0; g < gens.size(); ++g)
      if (out[i][g]) m *= GiNaC::pow(gens[g], out[i][g]);
    basis.push_back(m);
  }
  return basis;
}

// Coefficients of the monomials in the generators: monomial -> coefficient.
void collect_monomials(const ex& p, const std::vector<symbol>& gens,
                       std::map<ex, ex, GiNaC::ex_is_less>& out, const ex& weight) {
  ex e = p.expand();
  auto one = [&](const ex& t) {
    ex mono = 1, coeff = 1;
    if (GiNaC::is_a<GiNaC::mul>(t)) {
      for (std::size_t i = 0; i < t.nops(); ++i) {
        bool g = false;
        for (const auto& s : gens)
          if (t.op(i).has(s)) g = true;
        (g ? mono : coeff) *= t.op(i);
      }
    } else {
      bool g = false;
      for (const auto& s : gens)
        if (t.has(s)) g = true;
      (g ? mono : coeff) *= t;
    }
    out[mono] += coeff * weight;
  };
  if (GiNaC::is_a<GiNaC::add>(e))
    for (std::size_t i = 0; i < e.nops(); ++i) one(e.op(i));
  else if (!e.is_zero())
    one(e);
}

// Solves sum_k c_k L_a b_k = f_a; returns u with free c's (or nullopt if inconsistent).
// True if v occurs in e, and only inside the arguments of sin/cos/tan.
bool only_angle(const ex& e, const symbol& v) {
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string n = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (n == "sin" || n == "cos" || n == "tan") return true;
  }
  if (e == v) return false;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (e.op(i).has(v) && !only_angle(e.op(i), v)) return false;
  return true;
}

std::optional<std::pair<ex, GiNaC::lst>> solve(const std::vector<Operator>& ops,
                                              const std::vector<ex>& rhs,
                                              const std::vector<symbol>& x, int degree,
                                              const Deadline& deadline, bool homogeneous,
                                              bool angles_polynomial, const std::vector<ex>& extra = {},
                                              const std::vector<ex>& reciprocals = {}) {
  std::vector<ex> all;
  for (const auto& op : ops)
    for (const auto& c : op.coefficients) all.push_back(c);
  for (const auto& r : rhs) all.push_back(r);
  for (const auto& e : extra) all.push_back(e);
  std::vector<bool> polynomial(x.size(), true);
  if (!angles_polynomial)
    for (std::size_t i = 0; i < x.size(); ++i) {
      bool angle = true, occurs = false;
      for (const auto& e : all)
        if (e.has(x[i])) {
          occurs = true;
          angle = angle && only_angle(e, x[i]);
        }
      polynomial[i] = !(occurs && angle);
    }
  if (!angles_polynomial && std::find(polynomial.begin(), polynomial.end(), false) == polynomial.end())
    return std::nullopt;  // no angles: the same as the full basis
  AtomSpace space(x, all, polynomial, reciprocals);
  if (!space.ok()) return std::nullopt;
  std::vector<std::vector<ex>> P(ops.size());
  std::vector<ex> F(ops.size());
  for (std::size_t a = 0; a < ops.size(); ++a) {
    for (const auto& c : ops[a].coefficients) {
      ex t = space.to_atoms(c);
      if (!space.supported(t)) return std::nullopt;
      P[a].push_back(t);
    }
    F[a] = homogeneous ? ex(0) : space.to_atoms(rhs[a]);
    if (!space.supported(F[a])) return std::nullopt;
  }
  if (basis_size(space, degree) > kMaxBasis) return std::nullopt;
  std::vector<ex> basis = monomials(space, degree);
  GiNaC::lst cs;
  std::vector<symbol> csyms;
  for (std::size_t k = 0; k < basis.size(); ++k) {
    symbol c("c_" + std::to_string(k));
    cs.append(c);
    csyms.push_back(c);
  }
  GiNaC::lst eqs;
  for (std::size_t a = 0; a < ops.size(); ++a) {
    deadline.check();
    // L b_k for every k, over a common denominator.
    std::vector<ex> num(basis.size()), den(basis.size());
    ex l = 1;
    for (std::size_t k = 0; k < basis.size(); ++k) {
      ex Lb = 0;
      for (std::size_t i = 0; i < x.size(); ++i)
        if (!P[a][i].is_zero()) Lb += P[a][i] * space.diff(basis[k], i);
      ex nd = GiNaC::normal(space.unreciprocal(Lb)).numer_denom();
      num[k] = nd.op(0);
      den[k] = nd.op(1);
      if (!num[k].is_zero()) l = GiNaC::lcm(l, den[k]);
    }
    ex fnd = GiNaC::normal(F[a]).numer_denom();
    if (!fnd.op(0).is_zero()) l = GiNaC::lcm(l, fnd.op(1));
    std::map<ex, ex, GiNaC::ex_is_less> rows;
    for (std::size_t k = 0; k < basis.size(); ++k) {
      if (num[k].is_zero()) continue;
      ex q;
      ex scaled = GiNaC::divide(l, den[k], q) ? num[k] * q : GiNaC::normal(num[k] * l / den[k]);
      collect_monomials(space.reduce(scaled), space.generators(), rows, csyms[k]);
    }
    if (!fnd.op(0).is_zero()) {
      ex q;
      ex scaled = GiNaC::divide(l, fnd.op(1), q) ? fnd.op(0) * q : GiNaC::normal(fnd.op(0) * l / fnd.op(1));
      collect_monomials(space.reduce(scaled), space.generators(), rows, -1);
    }
    for (const auto& [m, c] : rows) {
      ex cc = c.expand();
      if (!cc.is_zero()) eqs.append(cc == 0);
    }
  }
  deadline.check();
  ex sol;
  if (eqs.nops() == 0) {
    sol = GiNaC::lst{};
  } else {
    const auto solved = expr::cas_attempt([&] { return GiNaC::lsolve(eqs, cs); });
    if (!solved || solved->nops() == 0) return std::nullopt;  // given up, or inconsistent
    sol = *solved;
  }
  ex u = 0;
  for (std::size_t k = 0; k < basis.size(); ++k) u += csyms[k] * basis[k];
  u = u.subs(sol, GiNaC::subs_options::no_pattern);
  GiNaC::lst free;
  for (const auto& c : csyms)
    if (u.has(c)) free.append(c);
  return std::make_pair(space.from_atoms(u), free);
}

}  // namespace

std::vector<GiNaC::ex> ansatz_invariants(const std::vector<Operator>& ops,
                                         const std::vector<GiNaC::symbol>& x, int degree,
                                         const Deadline& deadline) {
  std::vector<ex> out;
  auto r = solve(ops, std::vector<ex>(ops.size(), 0), x, degree, deadline, true, true);
  if (!r) return out;
  const auto& [u, free] = *r;
  for (const auto& c : free) {
    GiNaC::exmap zero;
    for (const auto& d : free) zero[d] = d == c ? 1 : 0;
    ex phi = GiNaC::normal(u.subs(zero, GiNaC::subs_options::no_pattern));
    bool depends = false;
    for (const auto& v : x)
      if (phi.has(v)) depends = true;
    if (depends) out.push_back(phi);
  }
  return out;
}

std::optional<GiNaC::ex> ansatz_particular(const std::vector<Operator>& ops,
                                           const std::vector<GiNaC::ex>& rhs,
                                           const std::vector<GiNaC::symbol>& x, int degree,
                                           const Deadline& deadline, bool angles_polynomial,
                                           const std::vector<GiNaC::ex>& extra_atoms,
                                           const std::vector<GiNaC::ex>& reciprocals) {
  auto r = solve(ops, rhs, x, degree, deadline, false, angles_polynomial, extra_atoms, reciprocals);
  if (!r) return std::nullopt;
  GiNaC::exmap zero;
  for (const auto& c : r->second) zero[c] = 0;
  return GiNaC::normal(r->first.subs(zero, GiNaC::subs_options::no_pattern));
}

std::vector<GiNaC::ex> log_atoms(const std::vector<Operator>& ops, const std::vector<GiNaC::ex>& rhs,
                                 const std::vector<GiNaC::symbol>& x, std::size_t limit) {
  std::vector<ex> out;
  auto depends = [&](const ex& e) {
    for (const auto& v : x)
      if (e.has(v)) return true;
    return false;
  };
  auto add = [&](const ex& f) {
    if (!depends(f) || GiNaC::is_a<GiNaC::symbol>(f)) return;  // log(x_i): the equation's own
    ex g = f;
    if (GiNaC::is_a<GiNaC::mul>(g) || GiNaC::is_a<GiNaC::numeric>(g)) return;
    if (expr::sign_is_negative(g)) g = -g;
    const ex l = GiNaC::log(g);
    for (const auto& o : out)
      if (o.is_equal(l)) return;
    if (out.size() < limit) out.push_back(l);
  };
  for (std::size_t a = 0; a < ops.size() && a < rhs.size(); ++a)
    for (const auto& P : ops[a].coefficients) {
      if (P.is_zero()) continue;
      expr::cas_attempt([&] {
        GiNaC::exmap repl;
        const ex den = GiNaC::normal(rhs[a] / P).denom();
        const ex f = GiNaC::factor(den.to_polynomial(repl)).subs(repl, GiNaC::subs_options::no_pattern);
        const ex fs = GiNaC::is_a<GiNaC::mul>(f) ? f : GiNaC::lst{f};
        for (std::size_t i = 0; i < fs.nops(); ++i)
          add(GiNaC::is_a<GiNaC::power>(fs.op(i)) && GiNaC::is_a<GiNaC::numeric>(fs.op(i).op(1)) ? fs.op(i).op(0)
                                                                                                 : fs.op(i));
      });
    }
  return out;
}

std::vector<GiNaC::ex> denominator_factors(const std::vector<Operator>& ops, const std::vector<GiNaC::ex>& rhs,
                                           const std::vector<GiNaC::symbol>& x, std::size_t limit) {
  std::vector<std::pair<ex, int>> counted;  // factor, in how many denominators
  for (std::size_t a = 0; a < ops.size() && a < rhs.size(); ++a)
    for (const auto& P : ops[a].coefficients) {
      if (P.is_zero() || rhs[a].is_zero()) continue;
      // GiNaC may give up on a denominator (a heuristic gcd): no candidate from it.
      expr::cas_attempt([&] {
        const ex den = GiNaC::normal(rhs[a] / P).denom();
        if (!expr::depends_on(den, x)) return;
        bool polynomial = true;
        for (const auto& v : x) polynomial = polynomial && den.is_polynomial(v);
        if (!polynomial) return;
        const ex fac = GiNaC::factor(den);
        const ex fs = GiNaC::is_a<GiNaC::mul>(fac) ? fac : GiNaC::lst{fac};
        for (std::size_t i = 0; i < fs.nops(); ++i) {
          const ex b = GiNaC::is_a<GiNaC::power>(fs.op(i)) ? fs.op(i).op(0) : fs.op(i);
          if (!expr::depends_on(b, x)) continue;
          bool seen = false;
          for (auto& [o, n] : counted)
            if (!expr::depends_on(GiNaC::normal(o / b), x)) {
              ++n;
              seen = true;
              break;
            }
          if (!seen) counted.push_back({b, 1});
        }
      });
    }
  std::stable_sort(counted.begin(), counted.end(), [](const auto& p, const auto& q) { return p.second > q.second; });
  std::vector<ex> out;
  for (const auto& [b, n] : counted)
    if (out.size() < limit) out.push_back(b);
  return out;
}

}  // namespace idapbc::integrals
