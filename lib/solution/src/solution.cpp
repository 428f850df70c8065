// Solving and verifying the PDEs of one unknown (see solution.hpp).
#include "idapbc/solution/solution.hpp"

#include <chrono>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/integrals/darboux.hpp"
#include "idapbc/integrals/quadrature.hpp"
#include "idapbc/integrals/time_functions.hpp"
#include "solve_one.hpp"

namespace idapbc::solution {

namespace {

using GiNaC::ex;
using GiNaC::symbol;
using integrals::Operator;

constexpr std::size_t kMaxClosure = 12;

Operator bracket(const Operator& X, const Operator& Y, const std::vector<symbol>& x) {
  Operator B;
  for (std::size_t k = 0; k < x.size(); ++k)
    B.coefficients.push_back(GiNaC::normal(integrals::apply(X, Y.coefficients[k], x) -
                                           integrals::apply(Y, X.coefficients[k], x)));
  return B;
}

bool is_zero_field(const Operator& X) {
  for (const auto& c : X.coefficients)
    if (!expr::vanishes(c)) return false;
  return true;
}

// c with sum_k c_k L_k = B, if B is in the span of the L_k.
std::optional<std::vector<ex>> in_span(const std::vector<Operator>& L, const Operator& B) {
  GiNaC::lst cs, eqs;
  std::vector<symbol> c;
  for (std::size_t k = 0; k < L.size(); ++k) {
    c.emplace_back("k_" + std::to_string(k));
    cs.append(c.back());
  }
  for (std::size_t i = 0; i < B.coefficients.size(); ++i) {
    ex e = -B.coefficients[i];
    for (std::size_t k = 0; k < L.size(); ++k) e += c[k] * L[k].coefficients[i];
    eqs.append(e == 0);
  }
  const auto sol = expr::cas_attempt([&] { return GiNaC::lsolve(eqs, cs); });
  if (!sol || sol->nops() == 0) return std::nullopt;
  std::vector<ex> out;
  for (std::size_t k = 0; k < L.size(); ++k) {
    GiNaC::exmap zero;
    for (const auto& s : c) zero[s] = 0;
    out.push_back(GiNaC::normal(ex(c[k]).subs(*sol).subs(zero)));
  }
  return out;
}

// X_a u = linear_a u + rhs_a for every a (linear_a = 0 unless linear in u).
struct Checker {
  std::vector<Operator> ops;
  std::vector<ex> rhs;
  std::vector<symbol> x;
  std::vector<ex> linear;
  GiNaC::exmap values;  // the parameters' values, for the methods that depend on a sign
  Evidence evidence = Evidence::symbolic;

  bool holds(const ex& u, bool homogeneous) {
    for (std::size_t a = 0; a < ops.size(); ++a) {
      ex r = integrals::apply(ops[a], u, x);
      if (!homogeneous) r -= rhs[a] + (linear.empty() ? ex(0) : linear[a] * u);
      const auto ev = expr::zero_evidence(r);
      if (!ev) return false;
      evidence = weakest(evidence, *ev);
    }
    return true;
  }
};

// Every right-hand side is 0 (each one tested).
bool all_vanish(const std::vector<ex>& rhs) {
  bool all = true;
  for (const auto& r : rhs)
    if (!expr::vanishes(r)) all = false;
  return all;
}

bool has_unknown_functions(const matching::Pde& p) {
  for (const auto& c : p.coefficients)
    if (!expr::unknown_function_calls(c).empty()) return true;
  return !expr::unknown_function_calls(p.rhs).empty();
}

// u_p = int f_a/P_a[i] dx_i when that integrand is constant along X_a except in x_i.
std::optional<std::pair<ex, std::string>> direct_particular(Checker& chk) {
  for (std::size_t a = 0; a < chk.ops.size(); ++a) {
    const auto& P = chk.ops[a].coefficients;
    for (std::size_t i = 0; i < chk.x.size(); ++i) {
      if (P[i].is_zero()) continue;
      ex q = GiNaC::normal(chk.rhs[a] / P[i]);
      bool closed = true;
      for (std::size_t k = 0; k < chk.x.size(); ++k)
        if (k != i && !P[k].is_zero() && q.has(chk.x[k])) closed = false;
      if (!closed) continue;
      auto u = integrals::integrate(q, chk.x[i]);
      if (u && chk.holds(*u, false))
        return std::make_pair(*u, "direct integration of d" + chk.x[i].get_name() + "/P = du/R");
    }
  }
  return std::nullopt;
}

// An invariant in a tidy form: denominators and constant factors removed,
// common factors collected, no leading minus.
ex tidy_impl(const ex& phi, const std::vector<symbol>& x) {
  auto has_var = [&](const ex& e) {
    for (const auto& v : x)
      if (e.has(v)) return true;
    return false;
  };
  ex n = GiNaC::normal(phi);
  // A sum of multiples of logarithms: exp of it is an invariant too, and algebraic.
  {
    ex e = n.expand();
    bool logs = true;
    ex prod = 1;
    auto term = [&](const ex& t) {
      if (GiNaC::is_a<GiNaC::function>(t) && GiNaC::ex_to<GiNaC::function>(t).get_name() == "log") {
        prod *= t.op(0);
      } else if (GiNaC::is_a<GiNaC::mul>(t) && t.nops() == 2 && GiNaC::is_a<GiNaC::numeric>(t.op(1)) &&
                 GiNaC::is_a<GiNaC::function>(t.op(0)) &&
                 GiNaC::ex_to<GiNaC::function>(t.op(0)).get_name() == "log" &&
                 GiNaC::ex_to<GiNaC::numeric>(t.op(1)).is_integer()) {
        prod *= GiNaC::pow(t.op(0).op(0), t.op(1));
      } else if (!has_var(t)) {
        // additive constant: drop
      } else {
        logs = false;
      }
    };
    if (GiNaC::is_a<GiNaC::add>(e))
      for (std::size_t i = 0; i < e.nops(); ++i) term(e.op(i));
    else
      term(e);
    if (logs && has_var(prod)) n = GiNaC::normal(prod);
  }
  ex nd = n.numer_denom();
  if (has_var(nd.op(1))) return n;
  ex p = nd.op(0).expand();
  ex g = 0;
  auto coeff_of = [&](const ex& t) {
    ex c = 1;
    if (GiNaC::is_a<GiNaC::mul>(t)) {
      for (std::size_t i = 0; i < t.nops(); ++i)
        if (!has_var(t.op(i))) c *= t.op(i);
    } else if (!has_var(t)) {
      c = t;
    }
    return c;
  };
  if (GiNaC::is_a<GiNaC::add>(p)) {
    // GiNaC::gcd takes polynomials over the rationals only (not sqrt(44), log(2), ...)
    for (std::size_t i = 0; i < p.nops(); ++i) {
      ex c = coeff_of(p.op(i));
      if (!c.info(GiNaC::info_flags::rational_polynomial)) {
        g = 0;
        break;
      }
      g = g.is_zero() ? c : GiNaC::gcd(g, c);
    }
  } else {
    g = coeff_of(p);
  }
  if (!g.is_zero() && !has_var(g)) p = GiNaC::normal(p / g);
  // GiNaC's collect_common_factors recurses without end (a stack overflow, not an exception)
  // on some powers with symbolic exponents, such as a^(-k2/k1) next to exp(-k2 log(a)/k1).
  bool symbolic_exponent = false;
  for (GiNaC::const_preorder_iterator it = p.preorder_begin(); it != p.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::power>(*it) && !GiNaC::is_a<GiNaC::numeric>(it->op(1))) symbolic_exponent = true;
  if (!symbolic_exponent) p = GiNaC::collect_common_factors(p);
  if (expr::leading_minus(p)) p = -p;
  return p;
}


// A denominator that depends only on variables which are invariants themselves (zero
// coefficients: psi in (x cos psi + y sin psi)/sin psi) is a function of invariants: the
// numerator alone is an invariant as well, and one without the singularity. Checked again
// with everything else.
void drop_invariant_denominators(std::vector<integrals::Invariant>& invs, const std::vector<symbol>& x) {
  std::vector<symbol> others;
  for (const auto& v : x) {
    bool invariant = false;
    for (const auto& inv : invs) invariant = invariant || inv.value.is_equal(v);
    if (!invariant) others.push_back(v);
  }
  if (others.size() == x.size()) return;
  for (auto& inv : invs) {
    // A cosmetic step: when GiNaC gives up, the invariant stays as it is.
    expr::cas_attempt([&] {
      const ex nd = GiNaC::normal(inv.value).numer_denom();
      if (expr::depends_on(nd.op(1), x) && !expr::depends_on(nd.op(1), others) &&
          expr::depends_on(nd.op(0), others))
        inv.value = tidy(nd.op(0), x);
    });
  }
}

// u_p = int R/P_i dx_i along the characteristics, the other variables
// eliminated on the level sets of invariants linear in them (Sneddon's
// reduction): x_k = (c - B)/A from psi = A x_k + B = c, then c = psi.
std::optional<std::pair<ex, std::string>> reduced_particular(Checker& chk,
                                                             const std::vector<integrals::Invariant>& inv) {
  if (chk.ops.size() != 1 || inv.empty()) return std::nullopt;
  const auto& P = chk.ops[0].coefficients;
  const auto& x = chk.x;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (P[i].is_zero()) continue;
    ex q = GiNaC::normal(chk.rhs[0] / P[i]);
    GiNaC::exmap back;
    std::vector<symbol> levels;
    bool ok = true;
    for (std::size_t k = 0; k < x.size() && ok; ++k) {
      if (k == i || P[k].is_zero() || !q.has(x[k])) continue;
      bool done = false;
      for (const auto& iv : inv) {
        const ex& psi = iv.value;
        if (!psi.has(x[k])) continue;
        ex A = GiNaC::normal(psi.diff(x[k]));
        if (A.has(x[k]) || A.is_zero()) continue;
        ex B = GiNaC::normal(psi - A * x[k]);
        if (B.has(x[k])) continue;
        levels.emplace_back("c_" + x[k].get_name());
        q = GiNaC::normal(q.subs(x[k] == (levels.back() - B) / A));
        back[levels.back()] = psi;
        done = true;
        break;
      }
      ok = done;
    }
    if (!ok || levels.empty()) continue;
    bool closed = true;
    for (std::size_t k = 0; k < x.size(); ++k)
      if (k != i && !P[k].is_zero() && q.has(x[k])) closed = false;
    if (!closed) continue;
    auto u = integrals::integrate(expr::expand_trig(q), x[i]);
    if (!u) continue;
    ex up = GiNaC::normal(expr::expand_trig(u->subs(back, GiNaC::subs_options::no_pattern)));
    if (chk.holds(up, false))
      return std::make_pair(up, "integration along the characteristics in " + x[i].get_name() +
                                    ", with the other variables on invariants' level sets");
  }
  return std::nullopt;
}

// A particular solution: direct integration, then undetermined coefficients.
std::optional<std::pair<ex, std::string>> particular_of(Checker& chk, const Deadline& deadline,
                                                        const std::vector<integrals::Invariant>& inv = {}) {
  if (all_vanish(chk.rhs)) return std::make_pair(ex(0), std::string("homogeneous equations"));
  using Found = std::optional<std::pair<ex, std::string>>;
  // A method that GiNaC gives up inside (it throws on some inputs, such as a heuristic gcd
  // on a term order that depends on the run) has found nothing; the next one is tried
  // (expr::cas_attempt).
  // Undetermined coefficients at degrees 1..max_degree, each degree in the given angle modes
  // (sin/cos only, or polynomial terms too), with extra atoms and reciprocals; checked.
  auto ansatz = [&](int max_degree, std::initializer_list<bool> modes, const std::vector<ex>& atoms,
                    const std::vector<ex>& recips, const std::string& label) -> Found {
    for (int deg = 1; deg <= max_degree; ++deg) {
      deadline.check();
      auto u = expr::cas_attempt([&]() -> Found {
        for (bool angles_polynomial : modes) {
          auto v = integrals::ansatz_particular(chk.ops, chk.rhs, chk.x, deg, deadline, angles_polynomial,
                                                atoms, recips);
          if (v && chk.holds(*v, false)) return std::make_pair(*v, label + "degree " + std::to_string(deg));
        }
        return std::nullopt;
      });
      if (u) return u;
    }
    return std::nullopt;
  };
  if (auto d = expr::cas_attempt([&] { return direct_particular(chk); })) return d;
  // Angles through sin/cos only first (a smaller basis), then with polynomial terms too.
  for (bool angles_polynomial : {false, true})
    if (auto u = ansatz(4, {angles_polynomial}, {}, {}, "undetermined coefficients, ")) return u;
  if (auto d = expr::cas_attempt([&] { return reduced_particular(chk, inv); })) return d;
  // Rational solutions: the reciprocals of the right sides' denominators' factors as
  // generators too (u = 2 x1 + 2 x1/x3).
  const auto recips = integrals::denominator_factors(chk.ops, chk.rhs, chk.x);
  if (!recips.empty())
    if (auto u = ansatz(3, {true}, {}, recips,
                        "undetermined coefficients with the reciprocals of the factors of the "
                        "denominators of R/P, "))
      return u;
  // R an invariant and tau a time function (X tau = 1): u = R tau.
  if (chk.ops.size() == 1)
    if (auto d = expr::cas_attempt([&]() -> Found {
          const auto& op = chk.ops[0];
          if (!expr::vanishes(integrals::apply(op, chk.rhs[0], chk.x))) return std::nullopt;
          for (const auto& t : integrals::time_functions(op, chk.x, deadline, chk.values)) {
            ex up = GiNaC::normal(chk.rhs[0] * t.tau());
            if (chk.holds(up, false))
              return std::make_pair(up, "the right side is an invariant: its product with the time "
                                        "function from " + t.origin);
          }
          return std::nullopt;
        }))
      return d;
  // A sum of logarithms of Darboux polynomials (X_a F = lambda_a F): sum c_k lambda_{k,a} = f_a.
  if (auto d = expr::cas_attempt([&]() -> Found {
        auto u = integrals::darboux_particular(integrals::darboux_polynomials(chk.ops, chk.x, deadline),
                                               chk.rhs, chk.x);
        if (u && chk.holds(*u, false))
          return std::make_pair(*u, std::string("a sum of logarithms of Darboux polynomials"));
        return std::nullopt;
      }))
    return d;
  // Logarithms of the factors of the integrands' denominators (log(cos q) for a tan q,
  // log(L0 + L1 q) for a 1/(L0 + L1 q)), and the angles and radii of rotations, at low degree.
  const auto logs = integrals::log_atoms(chk.ops, chk.rhs, chk.x);
  std::vector<ex> with_angles = logs;
  expr::cas_attempt([&] {
    for (const auto& a : integrals::time_atoms(chk.ops, chk.x, deadline, chk.values)) with_angles.push_back(a);
  });
  for (int pass = 0; pass < 2; ++pass) {
    const auto& atoms = pass == 0 ? logs : with_angles;
    if (atoms.empty() || (pass == 1 && with_angles.size() == logs.size())) continue;
    const std::string which = pass == 0 ? "the integrands' denominators, "
                                        : "the integrands' denominators and of rotations, and angles, ";
    if (auto u = ansatz(2, {false, true}, atoms, {}, "undetermined coefficients with logarithms of " + which))
      return u;
  }
  return std::nullopt;
}

// The steps of solve_one, in the order it calls them. Each fills in its part of the answer;
// a step that decides the answer early says so by its return value.

// Step 1. The unknown, and whether the equations are quasi-linear (P or R depends on u: the
// solution is then implicit, in (x, u)). True, with the answer unsolved, when the coefficients
// contain unknown functions (those of M_d, before the kinetic-energy matching is solved).
bool unknown_functions_left(const std::vector<const matching::Pde*>& pdes, Solved& s) {
  const matching::Pde& first = *pdes[0];
  s.unknown = first.unknown;
  for (const auto* p : pdes) {
    if (has_unknown_functions(*p)) {
      s.status = Status::unsolved;
      s.reason = "the coefficients contain unknown functions; solve for them first "
                 "(kinetic-energy matching)";
      s.variables = first.variables;
      return true;
    }
    for (const auto& c : p->coefficients)
      if (c.has(s.unknown)) s.implicit = true;
    if (p->rhs.has(s.unknown)) s.implicit = true;
  }
  return false;
}

// Step 2a. A quasi-linear equation that is linear in u: R = a u + b, P free of u. With
// X mu = a mu (mu = exp(w), X w = a), u = mu (Phi(invariants) + v), X v = b/mu (METHOD.md,
// "Quasi-linear and linear-in-u equations"). When that works, the answer is explicit again,
// with its multiplier and particular solution, and the equations to check are X u = a u + b.
std::optional<Checker> linear_in_u(const std::vector<const matching::Pde*>& pdes, Solved& s,
                                   const Deadline& deadline, const GiNaC::exmap& values) {
  const std::vector<symbol>& x = pdes[0]->variables;
  bool linear = true;
  std::vector<ex> A, Bv;
  std::vector<Operator> P;
  for (const auto* p : pdes) {
    for (const auto& c : p->coefficients)
      if (c.has(s.unknown)) linear = false;
    ex a = GiNaC::normal(p->rhs.diff(s.unknown));
    ex b = GiNaC::normal(p->rhs - a * s.unknown);
    if (a.has(s.unknown) || b.has(s.unknown)) linear = false;
    A.push_back(a);
    Bv.push_back(b);
    P.push_back(Operator{p->coefficients});
  }
  // Systems: the compatibility conditions change; they are solved in (x, u).
  if (!linear || pdes.size() != 1) return std::nullopt;
  Checker wchk{P, A, x, {}, values};
  auto w = particular_of(wchk, deadline);
  if (!w) return std::nullopt;
  ex mu = expr::exp_of(w->first);
  std::vector<ex> bmu;
  for (const auto& b : Bv) bmu.push_back(expr::merge_exp(GiNaC::normal(b / mu)));
  Checker vchk{P, bmu, x, {}, values};
  bool mu_ok = true;
  for (std::size_t a = 0; a < P.size(); ++a)
    mu_ok = mu_ok && expr::vanishes(integrals::apply(P[a], mu, x) - A[a] * mu);
  if (!mu_ok) return std::nullopt;
  // The invariants of X, for integration along the characteristics on their level sets.
  auto vinv =
      integrals::first_integrals(P, x, x.size() - integrals::field_rank(P, x), deadline, values);
  for (auto& inv : vinv) inv.value = tidy(inv.value, x);
  auto v = particular_of(vchk, deadline, vinv);
  if (!v) return std::nullopt;
  s.implicit = false;
  s.multiplier = mu;
  s.particular = expr::exp_to_power(expr::merge_exp(GiNaC::normal(mu * v->first)));
  if (auto n = expr::cas_attempt([&] { return GiNaC::normal(*s.particular); })) s.particular = *n;
  s.particular_method = "linear in " + s.unknown.get_name() + ": integrating factor " +
                        expr::print(mu) + ", then " + v->second;
  return Checker{P, Bv, x, A, values};
}

// Step 2b. The equations as given: X_a u = f_a in x or, quasi-linear, the characteristic
// fields (P, R) in (x, u) with right-hand sides 0 (METHOD.md, "Quasi-linear and linear-in-u
// equations").
Checker equations_of(const std::vector<const matching::Pde*>& pdes, const Solved& s,
                     const GiNaC::exmap& values) {
  Checker chk;
  chk.x = pdes[0]->variables;
  if (s.implicit) {
    chk.x.push_back(s.unknown);
    for (const auto* p : pdes) {
      Operator op{p->coefficients};
      op.coefficients.push_back(p->rhs);
      chk.ops.push_back(op);
      chk.rhs.push_back(0);
    }
  } else {
    for (const auto* p : pdes) {
      chk.ops.push_back(Operator{p->coefficients});
      chk.rhs.push_back(p->rhs);
    }
  }
  chk.values = values;
  return chk;
}

// Step 3. A row X_a = 0 with f_a != 0 reads 0 = f_a: true, with the answer incompatible and
// f_a the obstruction.
bool zero_row_incompatible(const Checker& chk, Solved& s) {
  for (std::size_t a = 0; a < chk.ops.size(); ++a)
    if (is_zero_field(chk.ops[a]) && !expr::vanishes(chk.rhs[a])) {
      s.status = Status::incompatible;
      s.obstruction = GiNaC::normal(chk.rhs[a]);
      s.reason = "a matching equation reduces to 0 = obstruction";
      return true;
    }
  return false;
}

// Step 4. The Lie closure of the X_a (brackets added until the span stops growing, at most
// kMaxClosure fields) with each bracket's right-hand side X_i f_j - X_j f_i, checked for
// compatibility (METHOD.md, "Several equations in one unknown"). Sets the closure's rank and
// the n - rank invariants expected, and returns the closure's fields; nothing, with the answer
// incompatible and its obstruction, when a bracket in the span has the wrong right-hand side.
std::optional<std::vector<Operator>> lie_closure(const Checker& chk, Solved& s,
                                                 const Deadline& deadline) {
  const std::vector<symbol>& x = chk.x;
  std::vector<Operator> L = chk.ops;
  std::vector<ex> f = chk.rhs;
  for (std::size_t i = 0; i < L.size(); ++i) {
    for (std::size_t j = i + 1; j < L.size(); ++j) {
      deadline.check();
      Operator B = bracket(L[i], L[j], x);
      ex g = s.implicit ? ex(0)
                        : GiNaC::normal(integrals::apply(L[i], f[j], x) - integrals::apply(L[j], f[i], x));
      if (is_zero_field(B)) {
        if (!expr::vanishes(g)) {
          s.status = Status::incompatible;
          s.obstruction = g;
          s.reason = "the operators commute but X_i f_j - X_j f_i is not 0";
          return std::nullopt;
        }
        continue;
      }
      auto c = in_span(L, B);
      if (c) {
        ex obs = g;
        for (std::size_t k = 0; k < L.size(); ++k) obs -= (*c)[k] * f[k];
        obs = GiNaC::normal(obs);
        if (!expr::vanishes(obs)) {
          s.status = Status::incompatible;
          s.obstruction = obs;
          s.reason = "[X_i, X_j] = sum c_k X_k but X_i f_j - X_j f_i - sum c_k f_k is not 0";
          return std::nullopt;
        }
      } else if (L.size() < kMaxClosure) {
        L.push_back(B);
        f.push_back(g);
      }
    }
  }
  s.closure_rank = integrals::field_rank(L, x);
  s.expected_invariants = x.size() - s.closure_rank;
  return L;
}

// Step 5. The common invariants (first integrals) of the X_a, tidied (METHOD.md, "One linear
// equation"). A time limit keeps what was found (verified later) and reports the rest as
// missing.
void find_invariants(const Checker& chk, Solved& s, const Deadline& deadline) {
  try {
    s.invariants =
        integrals::first_integrals(chk.ops, chk.x, s.expected_invariants, deadline, chk.values);
  } catch (const integrals::InvariantsTimedOut& t) {
    s.invariants = t.found;
    s.timed_out = true;
  } catch (const Timeout&) {
    s.timed_out = true;
  }
  for (auto& inv : s.invariants) inv.value = tidy(inv.value, chk.x);
  drop_invariant_denominators(s.invariants, chk.x);
}

// Step 6. A particular solution u_p (X_a u_p = f_a, METHOD.md, "One linear equation"), unless
// the answer is implicit, already has one (linear in u) or the time limit was reached.
void find_particular(Checker& chk, Solved& s, const Deadline& deadline) {
  if (s.implicit || s.multiplier || s.timed_out) return;
  try {
    if (auto pp = particular_of(chk, deadline, s.invariants)) {
      s.particular = pp->first;
      s.particular_method = pp->second;
    }
  } catch (const Timeout&) {
    s.timed_out = true;
  }
}

// Step 7. Every invariant and the particular solution substituted back into every equation
// (METHOD.md, "Verifying an answer"); the weakest evidence obtained is kept.
void verify(Checker& chk, Solved& s) {
  bool all = true;
  for (const auto& inv : s.invariants) all = all && chk.holds(inv.value, true);
  if (s.particular) all = all && chk.holds(*s.particular, false);
  s.verified = all;
  s.verified_by = chk.evidence;
}

// All the invariants expected, and the particular solution unless the answer is implicit.
bool complete(const Solved& s) {
  return s.invariants.size() == s.expected_invariants && (s.implicit || s.particular);
}

// The determinant of n independent fields of the closure L in (x, u), if it has them: nonzero
// where the closure has full rank.
std::optional<ex> closure_determinant(const std::vector<Operator>& L,
                                      const std::vector<symbol>& x) {
  GiNaC::matrix M(static_cast<unsigned>(x.size()), static_cast<unsigned>(x.size()));
  std::vector<Operator> indep;
  for (const auto& op : L) {
    indep.push_back(op);
    if (integrals::field_rank(indep, x) < indep.size()) indep.pop_back();
    if (indep.size() == x.size()) break;
  }
  if (indep.size() != x.size()) return std::nullopt;
  for (unsigned i = 0; i < x.size(); ++i)
    for (unsigned j = 0; j < x.size(); ++j) M(i, j) = indep[i].coefficients[j];
  return GiNaC::normal(M.determinant());
}

// Step 8. Implicit, verified and complete, but no first integral involves u: no integral
// surface u(x) exists (METHOD.md, "Quasi-linear and linear-in-u equations"). True, with the
// answer incompatible, no invariants and, when the closure has full rank, the determinant of
// its fields as the obstruction.
bool no_integral_surface(Solved& s, const std::vector<Operator>& L, const std::vector<symbol>& x) {
  if (!(s.implicit && s.verified && complete(s))) return false;
  bool has_u = false;
  for (const auto& inv : s.invariants) has_u = has_u || inv.value.has(s.unknown);
  if (has_u) return false;
  s.status = Status::incompatible;
  s.reason = s.expected_invariants == 0
                 ? "the Lie closure of the characteristic fields in (x, u) has full rank: no "
                   "integral surface u(x) exists"
                 : "no first integral involves the unknown: no integral surface u(x) exists";
  if (s.closure_rank == x.size())
    if (auto det = closure_determinant(L, x)) s.obstruction = *det;
  s.invariants.clear();
  return true;
}

// Step 9. The status and its reason: unsolved when the verification failed (nothing is
// returned then), solved when complete, partial when something was found, else unsolved.
void decide_status(Solved& s, bool homogeneous) {
  if (!s.verified) {
    s.status = Status::unsolved;
    s.reason = "verification failed";
    s.invariants.clear();
    s.particular.reset();
  } else if (complete(s) && !s.timed_out) {
    s.status = Status::solved;
  } else if (!s.invariants.empty() || (s.particular && !homogeneous)) {
    s.status = Status::partial;
    s.reason = s.particular || s.implicit ? "not all invariants were found" : "no particular solution was found";
    if (s.invariants.size() < s.expected_invariants && !(s.particular || s.implicit))
      s.reason = "not all invariants and no particular solution were found";
  } else {
    s.status = Status::unsolved;
    // Nothing found: with a time limit, that says nothing about whether an integral exists.
    s.reason = s.timed_out ? "the time limit was reached before any first integral or particular solution"
                           : "no first integral or particular solution was found";
    return;
  }
  if (s.timed_out) s.reason = "time limit reached; " + s.reason;
}

// The curl test of a combination's multipliers in (x, u) (METHOD.md, "One linear equation":
// the form is exact when it is 0); defined for three variables only, 0 otherwise.
ex curl_in_x_u(const std::vector<ex>& multipliers, const matching::Pde& first) {
  if (multipliers.size() != 3) return GiNaC::ex();
  std::vector<symbol> v = first.variables;
  v.push_back(first.unknown);
  return pfaffian::curl_test(multipliers, v);
}

// Step 10. The Pfaffian combinations used, recorded in the first characteristic system: one per
// invariant (its multipliers) and one for a particular solution of inhomogeneous equations
// (du_p - du).
void record_combinations(const Solved& s, const matching::Pde& first, bool homogeneous,
                         std::vector<pfaffian::System>& systems) {
  if (systems.empty()) return;
  for (const auto& inv : s.invariants) {
    pfaffian::Combination c;
    c.multipliers = inv.multipliers;
    if (!s.implicit) c.multipliers.push_back(0);
    c.use = "invariant " + expr::print(inv.value) + " (" + inv.method + ")";
    c.curl_test = curl_in_x_u(c.multipliers, first);
    systems[0].combinations.push_back(c);
  }
  if (s.particular && !homogeneous) {
    pfaffian::Combination c;
    for (const auto& v : first.variables)
      c.multipliers.push_back(GiNaC::normal(s.particular->diff(v)));
    c.multipliers.push_back(-1);
    c.use = "particular (" + s.particular_method + ")";
    c.curl_test = curl_in_x_u(c.multipliers, first);
    systems[0].combinations.push_back(c);
  }
}

}  // namespace

// The solution of one unknown's PDEs X_a u = f_a as a straight list of steps (the models are
// lib/pipeline and Halide's Lower.cpp); each step is documented above.
Solved solve_one(const std::vector<const matching::Pde*>& pdes, const Deadline& deadline,
                 std::vector<pfaffian::System>& systems, const GiNaC::exmap& values) {
  Solved s;
  // 1. The unknown; quasi-linear equations make the answer implicit. Unknown functions in the
  //    coefficients: unsolved.
  if (unknown_functions_left(pdes, s)) return s;
  // 2. The equations to solve and check answers against: linear in u, solved through an
  //    integrating factor; otherwise as given, in x or, quasi-linear, in (x, u).
  std::optional<Checker> linear =
      s.implicit ? linear_in_u(pdes, s, deadline, values) : std::nullopt;
  Checker chk = linear ? std::move(*linear) : equations_of(pdes, s, values);
  s.variables = chk.x;
  // 3. A row 0 = f_a with f_a != 0: incompatible.
  if (zero_row_incompatible(chk, s)) return s;
  // 4. Lie closure and compatibility of the right-hand sides: incompatible, with the
  //    obstruction, or the number of invariants expected.
  const std::optional<std::vector<Operator>> closure = lie_closure(chk, s, deadline);
  if (!closure) return s;
  // 5. The invariants (first integrals).
  find_invariants(chk, s, deadline);
  // 6. The particular solution.
  const bool homogeneous = all_vanish(chk.rhs);
  find_particular(chk, s, deadline);
  // 7. Verification of everything returned.
  verify(chk, s);
  // 8. Implicit: no first integral involves u, so no integral surface exists (incompatible).
  if (no_integral_surface(s, *closure, chk.x)) {
    s.verified = false;  // nothing is returned as a solution
    return s;
  }
  // 9. The status: solved, partial or unsolved, with the reason. `verified` is a claim about
  //    what is returned: none when nothing is (unsolved).
  decide_status(s, homogeneous);
  s.verified = s.verified && (s.status == Status::solved || s.status == Status::partial);
  // 10. The Pfaffian combinations used.
  record_combinations(s, *pdes[0], homogeneous, systems);
  return s;
}

bool Solution::timed_out() const {
  if (kinetic && kinetic->timed_out) return true;
  for (const auto& s : solutions)
    if (s.timed_out) return true;
  return false;
}

Status Solution::status() const {
  if (kinetic && kinetic->status != Status::solved) return kinetic->status;
  for (Status st : {Status::incompatible, Status::unsolved, Status::partial})
    for (const auto& s : solutions)
      if (s.status == st) return st;
  return Status::solved;
}

namespace {

// The reason shown when the computer algebra gave up outside the methods (which then find
// nothing): in the closure or the compatibility test. GiNaC's polynomial gcd does so on some
// inputs and term orders ("heur_gcd: not an integer polynomial"); the honest answer is
// "unsolved", not an internal error.
}  // namespace

// A cosmetic step: when GiNaC gives up inside it (its heuristic gcd throws on some term
// orders), the invariant stays as found.
ex tidy(const ex& phi, const std::vector<symbol>& x) {
  return expr::cas_attempt([&] { return tidy_impl(phi, x); }).value_or(phi);
}

std::string gave_up_reason(const std::exception& e) {
  return std::string("the computer algebra gave up (GiNaC: ") + e.what() + ")";
}

Solution solve(const pfaffian::Pfaffian& p, const Deadline& deadline) {
  if (p.matching.model.spec.kind == spec::Kind::mechanical && p.matching.model.kinetic_shaping)
    return solve_potential(solve_kinetic(p, deadline), deadline);
  auto t0 = std::chrono::steady_clock::now();
  Solution out{p, {}, std::nullopt, 0};
  std::vector<const matching::Pde*> pdes;
  for (const auto& e : p.matching.pdes) pdes.push_back(&e);
  if (!pdes.empty()) {
    auto failed = [&](const std::string& reason, bool timed_out) {
      Solved s;
      s.unknown = pdes[0]->unknown;
      s.variables = pdes[0]->variables;
      s.status = Status::unsolved;
      s.reason = reason;
      s.timed_out = timed_out;
      out.solutions.push_back(s);
    };
    try {
      expr::cas_attempt([&] { out.solutions.push_back(solve_one(pdes, deadline, out.pfaffian.systems,
                                                                p.matching.model.parameter_values)); },
                        [&](const std::exception& e) { failed(gave_up_reason(e), false); });
    } catch (const Timeout&) {
      failed("time limit reached", true);
    }
  }
  out.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::string general_solution(const Solved& s, expr::Style style) {
  std::string args;
  for (const auto& inv : s.invariants) args += (args.empty() ? "" : ", ") + expr::print(inv.value, style);
  std::string phi = style == expr::Style::latex ? "\\Phi\\left(" + args + "\\right)" : "Phi(" + args + ")";
  if (s.multiplier && *s.multiplier != 1)
    phi = (style == expr::Style::latex ? expr::print(*s.multiplier, style) + " " : expr::print(*s.multiplier, style) + "*") + phi;
  if (s.implicit) return phi + " = 0";
  if (!s.particular) return phi + " + ?";
  const ex& p = *s.particular;
  if (s.invariants.empty()) return expr::print(p, style) + " + C";
  if (p.is_zero()) return phi;
  if (expr::leading_minus(p)) {
    std::string q = expr::print(-p, style);
    if (GiNaC::is_a<GiNaC::add>(-p)) q = style == expr::Style::latex ? "\\left(" + q + "\\right)" : "(" + q + ")";
    return phi + " - " + q;
  }
  return phi + " + " + expr::print(p, style);
}

}  // namespace idapbc::solution
