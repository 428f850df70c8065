// Time functions of a vector field (see time_functions.hpp).
#include "idapbc/integrals/time_functions.hpp"

#include <random>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/integrals/first_integrals.hpp"
#include "idapbc/integrals/quadrature.hpp"

namespace idapbc::integrals {

namespace {

using GiNaC::ex;
using GiNaC::symbol;

constexpr std::size_t kMaxTimeFunctions = 12;
constexpr std::size_t kMaxAtoms = 6;

bool is_log(const ex& e) {
  using namespace GiNaC;
  return is_ex_the_function(e, log);
}

// The sign of an expression in the parameters alone: at the parameters' values when they
// make it a number, else at random positive values of them (physical constants); -1 or +1
// when it is the same at every point, 0 otherwise.
int sign_of(const ex& e, const GiNaC::exmap& values) {
  if (!values.empty()) {
    const ex v = e.subs(values, GiNaC::subs_options::no_pattern).evalf();
    if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real() && !v.is_zero())
      return GiNaC::ex_to<GiNaC::numeric>(v).is_negative() ? -1 : 1;
  }
  GiNaC::exset syms;
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) syms.insert(*it);
  std::mt19937 rng(977);
  std::uniform_real_distribution<double> pick(0.05, 20.0);
  int sign = 0;
  for (int k = 0; k < 8; ++k) {
    GiNaC::exmap point;
    for (const auto& s : syms) point[s] = GiNaC::numeric(pick(rng));
    auto v = expr::evaluate(e, point);
    if (!v || *v == 0) return 0;
    const int s = *v < 0 ? -1 : 1;
    if (sign != 0 && s != sign) return 0;
    sign = s;
  }
  return sign;
}

// A square root of e: the even powers of its factors halved, sqrt of the rest.
ex square_root(const ex& e) {
  const ex f = GiNaC::factor(GiNaC::normal(e));
  ex inside = 1, outside = 1;
  auto take = [&](const ex& t) {
    if (GiNaC::is_a<GiNaC::power>(t) && t.op(1).info(GiNaC::info_flags::even)) {
      outside *= GiNaC::pow(t.op(0), t.op(1) / 2);
    } else if (GiNaC::is_a<GiNaC::numeric>(t)) {
      // A negative number's sign stays inside (with a factor that is negative too).
      const auto& n = GiNaC::ex_to<GiNaC::numeric>(t);
      outside *= GiNaC::sqrt(GiNaC::abs(n));
      if (n.is_negative()) inside *= -1;
    } else {
      inside *= t;
    }
  };
  if (GiNaC::is_a<GiNaC::mul>(f))
    for (std::size_t k = 0; k < f.nops(); ++k) take(f.op(k));
  else
    take(f);
  return inside.is_equal(1) ? outside : outside * GiNaC::sqrt(inside);
}

// (P_i, P_j) = A (x_i, x_j) + (e, f) with A, e, f free of the variables.
struct Affine {
  ex a, b, c, d, e, f;
};

std::optional<Affine> affine_pair(const ex& Pi, const ex& Pj, const symbol& xi, const symbol& xj,
                                  const std::vector<symbol>& x) {
  Affine r;
  auto split = [&](const ex& P, ex& ci, ex& cj, ex& c0) {
    const ex E = P.expand();
    if (!E.is_polynomial(xi) || !E.is_polynomial(xj) || E.degree(xi) > 1 || E.degree(xj) > 1) return false;
    ci = E.coeff(xi, 1);
    cj = E.coeff(xj, 1);
    if (ci.has(xj)) return false;  // an x_i x_j term
    c0 = E.coeff(xi, 0).coeff(xj, 0);
    return !expr::depends_on(ci, x) && !expr::depends_on(cj, x) && !expr::depends_on(c0, x);
  };
  if (!split(Pi, r.a, r.b, r.e) || !split(Pj, r.c, r.d, r.f)) return std::nullopt;
  return r;
}

class Candidates {
 public:
  Candidates(const Operator& op, const std::vector<symbol>& x) : op_(op), x_(x) {}

  void offer(ex psi, const std::string& origin) {
    if (out_.size() >= kMaxTimeFunctions || !expr::depends_on(psi, x_)) return;
    // GiNaC may give up on a candidate (a heuristic gcd): it is not offered.
    expr::cas_attempt([&] {
      // psi = k log F (k free of x): log F, with the rate divided by k.
      ex k = 1;
      if (GiNaC::is_a<GiNaC::mul>(psi)) {
        ex lg, rest = 1;
        int logs = 0;
        for (std::size_t i = 0; i < psi.nops(); ++i) {
          if (is_log(psi.op(i))) {
            lg = psi.op(i);
            ++logs;
          } else {
            rest *= psi.op(i);
          }
        }
        if (logs == 1 && !expr::depends_on(rest, x_)) {
          psi = lg;
          k = rest;
        }
      }
      const ex g = GiNaC::normal(apply(op_, psi, x_) / k);
      if (expr::vanishes(g) || !expr::vanishes(apply(op_, g, x_))) return;
      out_.push_back({psi, g, origin});
    });
  }

  std::vector<TimeFunction> take() { return std::move(out_); }

 private:
  const Operator& op_;
  const std::vector<symbol>& x_;
  std::vector<TimeFunction> out_;
};

// The angles, logarithms and linear forms of an affine pair, each with its origin.
std::vector<std::pair<ex, std::string>> pair_atoms(const Affine& A, const symbol& xi, const symbol& xj,
                                                   const GiNaC::exmap& values) {
  std::vector<std::pair<ex, std::string>> out;
  const ex det = GiNaC::normal(A.a * A.d - A.b * A.c);
  if (det.is_zero()) return out;
  const ex s0 = GiNaC::normal((A.b * A.f - A.d * A.e) / det);
  const ex t0 = GiNaC::normal((A.c * A.e - A.a * A.f) / det);
  const ex s = xi - s0, t = xj - t0;
  const ex alpha = GiNaC::normal((A.a + A.d) / 2);
  const ex disc = GiNaC::normal(GiNaC::pow(A.a - A.d, 2) + 4 * A.b * A.c);
  const std::string where = "(" + xi.get_name() + ", " + xj.get_name() + ")";
  const int sign = disc.is_zero() ? 0 : sign_of(disc, values);
  if (sign < 0 && !A.b.is_zero()) {
    // A [b, 0; alpha - a, beta] = [b, 0; alpha - a, beta] [alpha, beta; -beta, alpha].
    const ex beta = square_root(-disc / 4);
    const ex w1 = beta * s, w2 = A.b * t - (alpha - A.a) * s;
    out.push_back({GiNaC::atan(GiNaC::normal(w2 / w1)), "the angle of the rotation in " + where});
    out.push_back({GiNaC::log(GiNaC::expand(w1 * w1 + w2 * w2)), "the radius of the rotation in " + where});
  } else if (sign > 0 || disc.is_zero()) {
    const ex root = disc.is_zero() ? ex(0) : square_root(disc);
    for (int pm : {1, -1}) {
      const ex lambda = GiNaC::normal(alpha + pm * root / 2);
      if (lambda.is_zero()) continue;
      ex w1, w2;
      if (!A.c.is_zero()) {
        w1 = A.c;
        w2 = lambda - A.a;
      } else {
        w1 = GiNaC::normal(lambda - A.d);
        w2 = A.b;
        if (w1.is_zero() && w2.is_zero()) w2 = 1;
      }
      out.push_back({GiNaC::log(GiNaC::normal(w1 * s + w2 * t)), "an eigen-direction in " + where});
      if (disc.is_zero()) break;
    }
  }
  return out;
}

template <class F>
void for_each_affine_pair(const Operator& op, const std::vector<symbol>& x, const Deadline& deadline, F&& f) {
  const auto& P = op.coefficients;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      if (P[i].is_zero() && P[j].is_zero()) continue;
      deadline.check();
      bool closed = true;
      for (std::size_t k = 0; k < x.size(); ++k)
        if (k != i && k != j && (P[i].has(x[k]) || P[j].has(x[k]))) closed = false;
      if (!closed) continue;
      if (auto A = affine_pair(P[i], P[j], x[i], x[j], x)) f(*A, x[i], x[j]);
    }
}

}  // namespace

std::vector<TimeFunction> time_functions(const Operator& op, const std::vector<symbol>& x,
                                         const Deadline& deadline, const GiNaC::exmap& values) {
  Candidates c(op, x);
  const auto& P = op.coefficients;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (P[i].is_zero()) continue;
    deadline.check();
    c.offer(x[i], "the variable " + x[i].get_name());
    bool alone = P[i].has(x[i]);
    for (std::size_t k = 0; k < x.size(); ++k)
      if (k != i && P[i].has(x[k])) alone = false;
    if (alone)
      if (auto I = integrate(GiNaC::normal(1 / P[i]), x[i]))
        c.offer(*I, "the integral of d" + x[i].get_name() + "/P_" + x[i].get_name());
  }
  for_each_affine_pair(op, x, deadline, [&](const Affine& A, const symbol& xi, const symbol& xj) {
    for (const auto& [psi, origin] : pair_atoms(A, xi, xj, values)) c.offer(psi, origin);
  });
  return c.take();
}

std::vector<ex> time_atoms(const std::vector<Operator>& ops, const std::vector<symbol>& x,
                           const Deadline& deadline, const GiNaC::exmap& values) {
  std::vector<ex> out;
  for (const auto& op : ops)
    for_each_affine_pair(op, x, deadline, [&](const Affine& A, const symbol& xi, const symbol& xj) {
      for (const auto& atom : pair_atoms(A, xi, xj, values)) {
        if (out.size() >= kMaxAtoms) return;
        bool seen = false;
        for (const auto& o : out) seen = seen || o.is_equal(atom.first);
        if (!seen) out.push_back(atom.first);
      }
    });
  return out;
}

std::vector<TimeInvariant> time_invariants(const std::vector<TimeFunction>& ts) {
  std::vector<TimeInvariant> out;
  for (std::size_t a = 0; a < ts.size(); ++a)
    for (std::size_t b = 0; b < ts.size(); ++b) {
      if (a == b) continue;
      const bool log_a = is_log(ts[a].psi);
      const bool log_b = is_log(ts[b].psi);
      // Each unordered pair once, the logarithm (if any) in front, to be exponentiated.
      if (log_a == log_b ? b < a : !log_a) continue;
      expr::cas_attempt([&] {
        const ex ratio = GiNaC::normal(ts[a].rate / ts[b].rate);
        const ex value = log_a ? ts[a].psi.op(0) * expr::exp_of(-ratio * ts[b].psi)
                               : ts[a].psi - ratio * ts[b].psi;
        out.push_back({value, ts[a].origin + " and " + ts[b].origin});
      });
    }
  return out;
}

}  // namespace idapbc::integrals
