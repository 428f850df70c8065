// Darboux polynomials, their products and logarithms (see darboux.hpp).
#include "idapbc/integrals/darboux.hpp"

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/integrals/first_integrals.hpp"

namespace idapbc::integrals {

namespace {

using GiNaC::ex;
using GiNaC::symbol;

constexpr std::size_t kMaxCandidates = 24;

bool rational_in(const ex& e, const std::vector<symbol>& x) {
  const ex nd = GiNaC::normal(e).numer_denom();
  for (const auto& v : x)
    if (!nd.op(0).is_polynomial(v) || !nd.op(1).is_polynomial(v)) return false;
  return true;
}

// The irreducible factors of p's numerator that depend on x.
void factors_of(const ex& p, const std::vector<symbol>& x, std::vector<ex>& out) {
  const ex n = GiNaC::normal(p).numer();
  if (!expr::depends_on(n, x)) return;
  const ex f = GiNaC::factor(n);
  const ex fs = GiNaC::is_a<GiNaC::mul>(f) ? f : GiNaC::lst{f};
  for (std::size_t i = 0; i < fs.nops(); ++i) {
    const ex b = GiNaC::is_a<GiNaC::power>(fs.op(i)) ? fs.op(i).op(0) : fs.op(i);
    if (expr::depends_on(b, x)) out.push_back(expr::leading_minus(b) ? ex(-b) : b);
  }
}

// Linear equations (as expressions = 0) in the unknowns for sum_k u_k lambda_{k,a} = f_a.
GiNaC::lst conditions(const std::vector<DarbouxPolynomial>& ds, const std::vector<ex>& rhs,
                      const std::vector<symbol>& u, const std::vector<symbol>& x) {
  GiNaC::lst eqs;
  for (std::size_t a = 0; a < rhs.size(); ++a) {
    ex e = -rhs[a];
    for (std::size_t k = 0; k < ds.size(); ++k) e += u[k] * ds[k].cofactors[a];
    for (const auto& c : expr::coefficients_in(e, x)) eqs.append(c == 0);
  }
  return eqs;
}

}  // namespace

std::vector<DarbouxPolynomial> darboux_polynomials(const std::vector<Operator>& ops,
                                                   const std::vector<symbol>& x,
                                                   const Deadline& deadline) {
  std::vector<DarbouxPolynomial> out;
  ex den = 1;  // the coefficients' common denominator
  for (const auto& op : ops)
    for (const auto& c : op.coefficients) {
      if (!rational_in(c, x)) return out;
      den = GiNaC::lcm(den, GiNaC::normal(c).denom());
    }
  std::vector<ex> cands;
  for (const auto& op : ops)
    for (const auto& c : op.coefficients) factors_of(c, x, cands);
  for (std::size_t a = 0; a < ops.size(); ++a)
    for (std::size_t b = a + 1; b < ops.size(); ++b)
      for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = i + 1; j < x.size(); ++j) {
          deadline.check();
          factors_of(ops[a].coefficients[i] * ops[b].coefficients[j] -
                         ops[a].coefficients[j] * ops[b].coefficients[i],
                     x, cands);
        }
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) cands.push_back(x[i] - x[j]);
  std::vector<ex> seen;
  for (const auto& F : cands) {
    if (out.size() >= kMaxCandidates) break;
    deadline.check();
    bool dup = false;
    for (const auto& s : seen) dup = dup || !expr::depends_on(GiNaC::normal(F / s), x);
    if (dup) continue;
    seen.push_back(F);
    // GiNaC may give up on a candidate (a heuristic gcd): it is not used.
    expr::cas_attempt([&] {
      DarbouxPolynomial d{F, {}};
      bool ok = true;
      for (const auto& op : ops) {
        const ex lambda = GiNaC::normal(apply(op, F, x) / F);
        ex q;
        const ex ld = lambda.denom();
        if (expr::depends_on(ld, x) && !GiNaC::divide(den, ld, q)) {
          ok = false;
          break;
        }
        d.cofactors.push_back(lambda);
      }
      if (ok) out.push_back(d);
    });
  }
  return out;
}

std::vector<ex> darboux_invariants(const std::vector<DarbouxPolynomial>& ds, const std::vector<symbol>& x) {
  std::vector<ex> out;
  if (ds.size() < 2) return out;
  std::vector<symbol> m;
  GiNaC::lst ms;
  for (std::size_t k = 0; k < ds.size(); ++k) {
    m.emplace_back("m_" + std::to_string(k));
    ms.append(m.back());
  }
  const std::size_t ops = ds[0].cofactors.size();
  const GiNaC::lst eqs = conditions(ds, std::vector<ex>(ops, 0), m, x);
  GiNaC::exmap sol;
  if (eqs.nops() > 0) {
    const ex s = GiNaC::lsolve(eqs, ms);
    for (std::size_t i = 0; i < s.nops(); ++i) sol[s.op(i).lhs()] = s.op(i).rhs();
  }
  for (const auto& f : m) {
    if (sol.count(f) && !sol.at(f).is_equal(f)) continue;  // not free
    GiNaC::exmap pick;
    for (const auto& g : m)
      if (!sol.count(g) || sol.at(g).is_equal(g)) pick[g] = g == f ? 1 : 0;
    std::vector<ex> e;
    GiNaC::numeric l = 1;
    bool numeric = true;
    for (const auto& g : m) {
      ex v = sol.count(g) ? sol.at(g) : ex(g);
      v = GiNaC::normal(v.subs(pick, GiNaC::subs_options::no_pattern));
      if (GiNaC::is_a<GiNaC::numeric>(v))
        l = GiNaC::lcm(l, GiNaC::ex_to<GiNaC::numeric>(v).denom());
      else
        numeric = false;
      e.push_back(v);
    }
    ex phi = 1;
    for (std::size_t k = 0; k < ds.size(); ++k) phi *= GiNaC::pow(ds[k].F, numeric ? e[k] * l : e[k]);
    if (expr::depends_on(phi, x)) out.push_back(phi);
  }
  return out;
}

std::optional<ex> darboux_particular(const std::vector<DarbouxPolynomial>& ds, const std::vector<ex>& rhs,
                                     const std::vector<symbol>& x) {
  if (ds.empty()) return std::nullopt;
  std::vector<symbol> c;
  GiNaC::lst cs;
  for (std::size_t k = 0; k < ds.size(); ++k) {
    c.emplace_back("c_" + std::to_string(k));
    cs.append(c.back());
  }
  const GiNaC::lst eqs = conditions(ds, rhs, c, x);
  if (eqs.nops() == 0) return std::nullopt;
  const ex s = GiNaC::lsolve(eqs, cs);
  if (s.nops() == 0) return std::nullopt;  // inconsistent
  GiNaC::exmap sol, zero;
  for (std::size_t i = 0; i < s.nops(); ++i) sol[s.op(i).lhs()] = s.op(i).rhs();
  for (const auto& g : c) zero[g] = 0;
  ex u = 0;
  for (std::size_t k = 0; k < ds.size(); ++k) {
    const ex v = GiNaC::normal((sol.count(c[k]) ? sol.at(c[k]) : ex(c[k])).subs(zero, GiNaC::subs_options::no_pattern));
    if (!v.is_zero()) u += v * GiNaC::log(ds[k].F);
  }
  if (u.is_zero()) return std::nullopt;
  return u;
}

}  // namespace idapbc::integrals
