// H_d and the feedback law (see control.hpp).
#include "idapbc/control/control.hpp"

#include "conditions.hpp"
#include "definite.hpp"
#include "dense.hpp"
#include "equilibrium.hpp"
#include "tune.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/linear.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/expr/zero_rows.hpp"
#include "idapbc/matching/matching.hpp"
#include "region.hpp"

namespace idapbc::control {

namespace {

using GiNaC::ex;
using GiNaC::matrix;

unsigned phi_function(unsigned arity) {
  static std::map<unsigned, unsigned> cache;  // GiNaC's function registry is process-wide
  if (auto it = cache.find(arity); it != cache.end()) return it->second;
  GiNaC::function_options opts("Phi", arity);
  opts.latex_name("\\Phi");
  unsigned serial = GiNaC::function::register_new(opts);
  cache[arity] = serial;
  return serial;
}

matrix gradient(const ex& f, const std::vector<GiNaC::symbol>& x) {
  matrix g(static_cast<unsigned>(x.size()), 1);
  for (unsigned i = 0; i < x.size(); ++i) g(i, 0) = f.diff(x[i]);
  return g;
}

matrix normal_matrix(const matrix& m) {
  matrix r(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) r(i, j) = GiNaC::normal(m(i, j));
  return r;
}

// (g'g)^-1 g' w, computed as the solution of g_S u = w_S on m rows S of g
// whose minor is nonzero (equal when w is in the range of g).
matrix left_solve(const matrix& g, const matrix& w) {
  const unsigned n = g.rows(), m = g.cols();
  std::vector<unsigned> rows;
  for (unsigned i = 0; i < n && rows.size() < m; ++i) {
    std::vector<unsigned> t = rows;
    t.push_back(i);
    matrix s(static_cast<unsigned>(t.size()), m);
    for (unsigned a = 0; a < t.size(); ++a)
      for (unsigned b = 0; b < m; ++b) s(a, b) = g(t[a], b);
    if (expr::rank(s) == t.size()) rows = t;
  }
  if (rows.size() < m) {
    matrix gt = g.transpose();
    return gt.mul(g).inverse().mul(gt).mul(w);
  }
  matrix gs(m, m), ws(m, 1);
  for (unsigned a = 0; a < m; ++a) {
    for (unsigned b = 0; b < m; ++b) gs(a, b) = g(rows[a], b);
    ws(a, 0) = w(rows[a], 0);
  }
  return gs.inverse().mul(ws);
}

bool complete(const solution::Solved& s) {
  return s.status == Status::solved && s.verified && !s.implicit && s.particular && !s.multiplier;
}

// Phi(xi) with Phi an undetermined function.
ex symbolic_phi(const solution::Solved& s) {
  if (s.invariants.empty()) return 0;
  GiNaC::exvector args;
  for (const auto& inv : s.invariants) args.push_back(inv.value);
  return GiNaC::function(phi_function(static_cast<unsigned>(args.size())), args);
}

std::vector<ex> invariants_of(const solution::Solved& s) {
  std::vector<ex> v;
  for (const auto& inv : s.invariants) v.push_back(inv.value);
  return v;
}

// Small expressions are simplified; large ones are left as derived.
ex tidy(const ex& e) { return expr::tree_size(e, 400) < 400 ? GiNaC::normal(e) : e; }

// The closed loop checked row by row with the evidence of expr::zero_evidence (rows of fewer
// than 2000 nodes: the normal form, else 20 random points in 50 digits) or of
// expr::numerically_zero (larger rows), the weakest kept; expr::rows_zero_evidence does the
// same with less work (one point rejects first, the rows compiled once for the points).
// Residual rows of at least this many nodes get no normal form (the numeric test only).
constexpr std::size_t kSymbolicNodes = 2000;

// `general`: the verified law with Phi free, of which this one is an instance (Phi chosen).
// Its residual vanishes identically in Phi and its derivatives (taken as independent), so it
// vanishes for any Phi: with symbolic evidence there is nothing left to check; with numeric
// evidence only the normal form is tried here (it may give symbolic evidence, as a check of
// its own would), else the general law's numeric evidence stands. The certificate is as strong
// as one check of its own, at less cost.
// `split`: symbols the residual is a quadratic polynomial in (the momenta): each row small
// enough for a normal form is tested through its Taylor coefficients in them
// (expr::taylor_pieces), which vanish iff the row does and are free of them, so that each
// normal form is smaller (a row's costs far more).
void verify(Law& c, const matrix& residual, const Deadline& deadline, const Law* general,
            const std::vector<GiNaC::symbol>& split) {
  std::vector<ex> rows;
  for (unsigned i = 0; i < residual.rows(); ++i) {
    const ex r = residual(i, 0);
    // A row too large for a normal form stays whole (the numeric test only, as rows_zero_evidence
    // decides by size): its pieces' normal forms would cost far more than that test.
    auto pieces = split.empty() || expr::tree_size(r, kSymbolicNodes) >= kSymbolicNodes
                      ? std::nullopt
                      : expr::taylor_pieces(r, split, 2);
    if (!pieces) {
      rows.push_back(r);
      continue;
    }
    rows.insert(rows.end(), pieces->begin(), pieces->end());
  }
  deadline.check();
  if (general && general->closed_loop_verified) {
    c.closed_loop_verified = true;
    c.verified_by = Evidence::symbolic;
    if (general->verified_by == Evidence::symbolic) return;
    for (const auto& r : rows) {
      deadline.check();
      if (!r.is_zero() && (expr::tree_size(r, kSymbolicNodes) >= kSymbolicNodes || !expr::symbolically_zero(r))) {
        c.verified_by = general->verified_by;
        return;
      }
    }
    return;
  }
  const auto ev = expr::rows_zero_evidence(rows, kSymbolicNodes, true, [&] { deadline.check(); });
  c.closed_loop_verified = true;
  c.verified_by = Evidence::symbolic;
  for (const auto& e : ev) {
    if (!e) {
      c.closed_loop_verified = false;
      c.verified_by = Evidence::none;
      return;
    }
    if (*e == Evidence::numeric) c.verified_by = Evidence::numeric;
  }
}

matrix column(const std::vector<ex>& v) {
  matrix m(static_cast<unsigned>(v.size()), 1);
  for (unsigned i = 0; i < v.size(); ++i) m(i, 0) = v[i];
  return m;
}

// PCH: H_d = H + H_a, u from the matching identity, the closed loop checked.
Law pch_law(const model::Model& m, const ex& H_a, const Deadline& deadline, const Law* general = nullptr) {
  Law c;
  c.H_d = m.H + H_a;
  const auto& x = m.coordinates;
  matrix target = m.J_d.sub(m.R_d).mul(gradient(c.H_d, x));
  matrix open = m.J.sub(m.R).mul(gradient(m.H, x));
  matrix u = left_solve(m.g, target.sub(open));
  for (unsigned i = 0; i < u.rows(); ++i) c.u.push_back(tidy(u(i, 0)));
  verify(c, open.add(m.g.mul(column(c.u))).sub(target), deadline, general, {});
  return c;
}

struct Mechanics {
  matrix Md, J2, Minv, Mdinv, MdMinv, pv;
  ex H;  // p' M^-1 p / 2 + V
};

Mechanics mechanics(const solution::Solution& sol) {
  const model::Model& m = sol.pfaffian.matching.model;
  const unsigned n = static_cast<unsigned>(m.coordinates.size());
  Mechanics k;
  k.Md = sol.kinetic && sol.kinetic->M_d ? *sol.kinetic->M_d : m.M_d;
  k.J2 = sol.kinetic && sol.kinetic->J_2 ? *sol.kinetic->J_2 : matrix(n, n);
  k.Minv = normal_matrix(expr::inverse(m.M));
  k.Mdinv = normal_matrix(expr::inverse(k.Md));
  k.MdMinv = normal_matrix(k.Md.mul(k.Minv));
  k.pv = matrix(n, 1);
  for (unsigned i = 0; i < n; ++i) k.pv(i, 0) = m.spec.p[i];
  k.H = (k.pv.transpose().mul(k.Minv).mul(k.pv))(0, 0) / 2 + m.V;
  return k;
}

// Mechanical: H_d = p' M_d^-1 p / 2 + V_d and tau of eq. (3a), the closed loop checked.
Law mechanical_law(const model::Model& m, const Mechanics& k, const ex& V_d, const Deadline& deadline,
                   const Law* general = nullptr) {
  const auto& q = m.coordinates;
  Law c;
  c.H_d = (k.pv.transpose().mul(k.Mdinv).mul(k.pv))(0, 0) / 2 + V_d;
  matrix G = m.G, Gt = m.G.transpose();
  matrix dHdp = k.Mdinv.mul(k.pv);
  matrix damping = k.J2.sub(G.mul(m.Kv).mul(Gt));
  const matrix dHdq = gradient(k.H, q), dHddq = gradient(c.H_d, q);  // each used twice
  matrix inner = dHdq.sub(k.MdMinv.mul(dHddq)).add(damping.mul(dHdp));
  // (G'G)^-1 G' w = the solution of G tau = w (w is in the range of G where matching holds).
  matrix tau = left_solve(G, inner);
  for (unsigned i = 0; i < tau.rows(); ++i) c.u.push_back(tidy(tau(i, 0)));
  // Closed loop p' = -grad_q H + G tau against -M_d M^-1 grad_q H_d + (J_2 - G Kv G') grad_p H_d.
  matrix closed = G.mul(column(c.u)).sub(dHdq);
  matrix target = damping.mul(dHdp).sub(k.MdMinv.mul(dHddq));
  verify(c, closed.sub(target), deadline, general, m.spec.p);
  return c;
}

// M_d(q*) positive definite at the parameter values, proved (definite.hpp).
bool kinetic_positive(const matrix& Md, const model::Model& m) {
  std::vector<std::vector<ex>> a(Md.rows(), std::vector<ex>(Md.cols()));
  for (unsigned i = 0; i < Md.rows(); ++i)
    for (unsigned j = 0; j < Md.cols(); ++j) a[i][j] = Md(i, j).subs(m.equilibrium, GiNaC::subs_options::no_pattern);
  return detail::positive_definite(a, m.parameter_values).verdict == detail::Definite::positive;
}

// What the controller of a complete solution is built from.
struct Setup {
  const model::Model& m;
  bool mech;
  const solution::Solved& s;
  std::optional<Mechanics> k;
  detail::Shaping shaping;
  const GiNaC::matrix* Md() const { return k ? &k->Md : nullptr; }
};

std::optional<Setup> setup(const solution::Solution& sol) {
  const model::Model& m = sol.pfaffian.matching.model;
  const bool mech = m.spec.kind == spec::Kind::mechanical;
  if (sol.solutions.empty()) return std::nullopt;
  if (mech && sol.kinetic && (sol.kinetic->status != Status::solved || !sol.kinetic->verified)) return std::nullopt;
  const solution::Solved& s = mech ? sol.solutions.back() : sol.solutions[0];
  if (!complete(s)) return std::nullopt;
  std::optional<Mechanics> k;
  if (mech) k = mechanics(sol);
  detail::Shaping shaping{m.coordinates, mech ? *s.particular : m.H + *s.particular, invariants_of(s),
                          m.equilibrium, m.parameter_values};
  return Setup{m, mech, s, std::move(k), std::move(shaping)};
}

bool has_symbol(const matrix& M, const ex& p) {
  for (unsigned i = 0; i < M.rows(); ++i)
    for (unsigned j = 0; j < M.cols(); ++j)
      if (M(i, j).has(p)) return true;
  return false;
}

// The constants of the design, in the spec's order: the parameters of J_d and R_d (PCH), M_d
// and M_d M^-1 (mechanical) or x* that the plant (H, J, R, g or M, V, G) does not use, and
// `also` (the tuned ones, the family constant). The conditions of assignability are stated in
// them, every other parameter at its value; when the design has none, in every parameter.
std::vector<GiNaC::symbol> design_constants(const Setup& u, const std::vector<GiNaC::symbol>& also) {
  std::vector<GiNaC::symbol> out;
  auto listed = [&](const GiNaC::symbol& p) {
    for (const auto& a : also)
      if (a.is_equal(p)) return true;
    return false;
  };
  for (const auto& par : u.m.spec.parameters) {
    const GiNaC::symbol& p = par.symbol;
    bool in = listed(p);
    if (u.mech) in = in || has_symbol(u.k->Md, p) || has_symbol(u.m.Md_Minv, p);
    else in = in || has_symbol(u.m.J_d, p) || has_symbol(u.m.R_d, p);
    for (const auto& [x, v] : u.m.equilibrium) in = in || v.has(p);
    const bool plant = u.mech ? u.m.V.has(p) || has_symbol(u.m.M, p) || has_symbol(u.m.G, p)
                              : u.m.H.has(p) || has_symbol(u.m.J, p) || has_symbol(u.m.R, p) || has_symbol(u.m.g, p);
    if (listed(p) || (in && !plant)) out.push_back(p);
  }
  for (const auto& a : also)  // a family constant is not a spec parameter
    if (std::none_of(out.begin(), out.end(), [&](const GiNaC::symbol& p) { return p.is_equal(a); })) out.push_back(a);
  if (out.empty())
    for (const auto& par : u.m.spec.parameters) out.push_back(par.symbol);
  return out;
}

// When x* is not assignable: the conditions on the design's constants ("what to change").
void explain(Equilibrium& eq, const Setup& u, const std::vector<GiNaC::symbol>& also, const Deadline& deadline) {
  if (eq.assignable || !eq.given || eq.user_Phi) return;
  auto a = detail::analyse(u.shaping, u.Md(), design_constants(u, also), u.m.spec.positive, deadline);
  eq.conditions = std::move(a.conditions);
  if (!a.proof.empty()) {
    eq.proved = true;
    eq.proof = std::move(a.proof);
    eq.reason += "; proved: " + eq.proof;
  }
}

std::optional<Controller> build(const solution::Solution& sol, const Deadline& deadline,
                                const std::vector<GiNaC::symbol>& also = {}) {
  auto ready = setup(sol);
  if (!ready) return std::nullopt;
  const Setup& u = *ready;
  const model::Model& m = u.m;
  const bool mech = u.mech;
  const solution::Solved& s = u.s;
  auto law = [&](const ex& phi, const Law* general) {
    return mech ? mechanical_law(m, *u.k, phi + *s.particular, deadline, general)
                : pch_law(m, phi + *s.particular, deadline, general);
  };
  Controller c;
  c.general = law(symbolic_phi(s), nullptr);

  const detail::Shaping& shaping = u.shaping;
  c.equilibrium = detail::choose_phi(shaping, m.spec, deadline);
  Equilibrium& eq = c.equilibrium;
  // Mechanical: the Hessian of H_d in p at (q*, 0) is M_d(q*)^-1, which no Phi shapes.
  if (mech && eq.given && !kinetic_positive(u.k->Md, m)) {
    eq.assignable = false;
    eq.reason = "M_d(q*) is not positive definite: the kinetic energy p' M_d^-1 p / 2 has no minimum "
                "at p = 0, and no Phi can change that";
  }
  // The whole H_d, in (x) or (q, p), at x* (and p = 0).
  eq.coordinates = m.coordinates;
  eq.point = m.equilibrium;
  if (mech && eq.given)
    for (const auto& p : m.spec.p) {
      eq.coordinates.push_back(p);
      eq.point[p] = 0;
    }
  if (!eq.assignable) {
    explain(eq, u, also, deadline);
    return c;
  }
  Law chosen = law(detail::phi_of_x(eq, shaping.invariants), &c.general);  // an instance of the general law
  detail::check_minimum(eq, chosen.H_d, eq.coordinates, eq.point, m.parameter_values, deadline);
  if (eq.assignable && !chosen.closed_loop_verified) {
    eq.assignable = false;
    eq.reason = "the closed loop with the chosen Phi did not verify";
  }
  // The certificate: grad H_d(x*) = 0, the Hessian positive definite (proved), the closed loop
  // matched. Only then is there a law to emit.
  if (eq.assignable) c.chosen = std::move(chosen);
  if (c.chosen) eq.region = detail::start_region(sol, *c.chosen, eq, deadline);
  if (eq.assignable && eq.ill_conditioned)
    c.warnings.push_back({"ill_conditioned", m.spec.equilibrium_where,
                          fmt::format("x* is a strict minimum of H_d, but an ill-conditioned one: the "
                                      "smallest/largest Hessian eigenvalue is {:.3g} (below {:g}); the "
                                      "closed loop converges slowly along some direction",
                                      eq.eigenvalues.front() / eq.eigenvalues.back(), kIllConditioned)});
  return c;
}

using Values = std::vector<std::pair<GiNaC::symbol, GiNaC::numeric>>;

// The solution with the design's constants at `values`: M_d's family constant substituted in
// every expression (solution::instantiate), every value recorded as the parameter's (the checks,
// the generated code and the simulation use them; the symbolic results keep the names).
std::optional<solution::Solution> with_values(const solution::Solution& s, const Values& values) {
  std::optional<solution::Solution> out = s;
  for (const auto& [sym, v] : values)
    if (s.kinetic && s.kinetic->constant && s.kinetic->constant->is_equal(sym)) {
      out = solution::instantiate(s, v);
      if (!out) return std::nullopt;
    }
  model::Model& m = out->pfaffian.matching.model;
  for (const auto& [sym, v] : values) {
    for (auto& par : m.spec.parameters)
      if (par.symbol.is_equal(sym)) {
        par.value = v;
        m.parameter_values[sym] = v;
      }
  }
  // What the kinetic stage said of M_d(q*) at the written values, said again at these.
  if (out->kinetic && out->kinetic->M_d && !m.equilibrium.empty())
    out->kinetic->M_d_positive = kinetic_positive(*out->kinetic->M_d, m);
  return out;
}

// The controller of the solution with the constants at `values`, reporting that solution.
std::optional<Controller> build_at(const solution::Solution& s, const Values& values, const Deadline& deadline,
                                   const std::vector<GiNaC::symbol>& free) {
  auto instance = with_values(s, values);
  if (!instance) return std::nullopt;
  auto c = build(*instance, deadline, free);
  if (c) c->solution = std::move(instance);
  return c;
}

std::string range_text(const detail::Range& r) {
  return r.lo == r.hi ? fmt::format("{} = {:g}", r.symbol.get_name(), r.lo)
                      : fmt::format("{} in [{:g}, {:g}]", r.symbol.get_name(), r.lo, r.hi);
}

// The design search: the parameters under design.tune in their boxes and M_d's family constant
// (its admissible values in turn, or its box when it is tuned), the best-conditioned choice for
// which some Phi makes x* a strict minimum (landscape.hpp, tune.hpp); that choice is then
// certified like any spec (build). When none is found, x* is reported at the written values
// (the family constant at its first admissible value), with a proof that none exists where the
// symbolic conditions give one.
std::optional<Controller> design(const solution::Solution& s, const Deadline& deadline) {
  const model::Model& m = s.pfaffian.matching.model;
  const std::optional<GiNaC::symbol> C = s.kinetic ? s.kinetic->constant : std::nullopt;
  std::vector<detail::Range> ranges;
  std::vector<GiNaC::symbol> free;
  bool C_tuned = false;
  for (const auto& t : m.spec.tune) {
    detail::Range r{t.symbol, t.lo.to_double(), t.hi.to_double(), std::nullopt};
    if (auto it = m.parameter_values.find(t.symbol); it != m.parameter_values.end())
      if (auto v = expr::evaluate(it->second, {}); v && r.lo <= *v && *v <= r.hi) r.start = *v;
    if (C && C->is_equal(t.symbol)) C_tuned = true;
    ranges.push_back(r);
    free.push_back(t.symbol);
  }
  std::vector<GiNaC::numeric> discrete;  // the family constant's admissible values
  if (C && !C_tuned) {
    discrete = s.kinetic->candidates;
    free.push_back(*C);
  }
  if (free.empty()) return build(s, deadline);
  // One admissible value and nothing tuned: nothing to choose.
  if (ranges.empty() && discrete.size() == 1) {
    auto c = build_at(s, {{*C, discrete.front()}}, deadline, free);
    if (c && c->solution && c->solution->kinetic) {
      const bool given = std::any_of(m.spec.parameters.begin(), m.spec.parameters.end(),
                                     [&](const spec::Parameter& p) { return p.symbol.is_equal(*C) && p.value; });
      c->solution->kinetic->choice = fmt::format("{} = {}: {}", C->get_name(), expr::print(discrete.front()),
                                                 given ? "the spec's value" : "the only admissible constant");
    }
    return c;
  }
  // The written values (a tuned parameter without one: its box's midpoint), the family constant
  // at its first admissible value: where x* is reported when nothing better is found.
  Values written;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    auto it = m.parameter_values.find(ranges[i].symbol);
    const bool has = it != m.parameter_values.end() && GiNaC::is_a<GiNaC::numeric>(it->second);
    written.push_back({ranges[i].symbol, has ? GiNaC::ex_to<GiNaC::numeric>(it->second)
                                             : detail::decimal((ranges[i].lo + ranges[i].hi) / 2, 6)});
  }
  if (!discrete.empty()) written.push_back({*C, discrete.front()});
  auto at = [&](const Values& values) { return build_at(s, values, deadline, free); };
  auto ready = setup(s);
  if (m.equilibrium.empty() || !ready) return at(written);  // nothing to search for

  std::optional<detail::Landscape> landscape;
  try {
    landscape.emplace(ready->shaping, ready->Md(), free, deadline);
  } catch (const std::invalid_argument&) {  // a parameter without a value: no numbers to search
    return at(written);
  }
  detail::Search best;
  std::size_t evaluations = 0;
  std::string searched;
  const std::size_t runs = discrete.empty() ? 1 : discrete.size();
  for (std::size_t i = 0; i < runs; ++i) {
    std::vector<detail::Range> box = ranges;
    if (!discrete.empty()) {
      const double v = discrete[i].to_double();
      box.push_back({*C, v, v, v});
    }
    detail::Search r = detail::search(*landscape, box, deadline);
    evaluations += r.evaluations;
    if (r.found && !discrete.empty()) r.values.back() = discrete[i];  // exactly the admissible value
    if (r.found && (!best.found || r.margin > best.margin)) best = r;
    if (i == 0) {
      std::vector<std::string> parts;
      for (const auto& b : ranges) parts.push_back(range_text(b));
      if (!discrete.empty()) parts.push_back(fmt::format("{} in {{{}}}", C->get_name(), expr::print_numbers(discrete)));
      searched = fmt::format("{}", fmt::join(parts, ", "));
    }
  }
  const std::string method_base = fmt::format(
      "{}: a grid ({} points per run, {} run{}), compass refinement from the best 4, values rounded to the fewest "
      "digits keeping 90% of the margin; {} evaluations of the restricted Hessian",
      searched, best.grid ? best.grid : 0, runs, runs == 1 ? "" : "s", evaluations);
  if (best.found) {
    Values chosen;
    for (std::size_t i = 0; i < free.size(); ++i) chosen.push_back({free[i], best.values[i]});
    auto c = at(chosen);
    if (c) {
      c->design_choice = DesignChoice{chosen, best.margin, method_base};
      c->equilibrium.margin = best.margin;
      if (C && c->solution && c->solution->kinetic)
        c->solution->kinetic->choice = fmt::format(
            "{} = {}: chosen by the design search with the largest margin ({:.4g}) for which x* is a strict minimum of H_d",
            C->get_name(), expr::print(chosen.back().second), best.margin);
      if (!c->chosen) c->equilibrium.reason = "the design search's choice did not certify: " + c->equilibrium.reason;
      return c;
    }
  }
  // None found: report x* at the written values, with the proof that none exists if there is one.
  auto c = at(written);
  if (!c || c->chosen) return c;  // certified at the written values after all
  Equilibrium& eq = c->equilibrium;
  // The reason at the written values, without the proof explain() appended to it.
  const std::string why = eq.proof.empty() ? eq.reason : eq.reason.substr(0, eq.reason.size() - eq.proof.size() - 10);
  // A proof in the design's constants (explain, in build) holds for the searched ones too;
  // else one in the searched constants alone, M_d's family constant symbolic.
  std::string proof = eq.proof;
  if (proof.empty()) proof = detail::analyse(ready->shaping, ready->Md(), free, m.spec.positive, deadline).proof;
  eq.proof = proof;
  if (!proof.empty()) {
    eq.proved = true;
    eq.reason = fmt::format("no value of {} makes x* a strict minimum of H_d, proved: {}", searched, proof);
  } else {
    eq.proved = false;
    eq.reason = fmt::format("no value of {} found that makes x* a strict minimum of H_d (searched, not proved: {} "
                            "evaluations{}); at the written values: {}",
                            searched, evaluations,
                            best.best ? fmt::format(", best margin {:.4g}{}", best.best_margin,
                                                    best.best_gradient ? "" : ", grad H_d(x*) not zero there")
                                      : "",
                            why);
  }
  if (C && c->solution && c->solution->kinetic)
    c->solution->kinetic->choice = fmt::format("{} = {}: the first admissible constant; with no value searched is x* "
                                               "a strict minimum of H_d",
                                               C->get_name(), expr::print(written.back().second));
  return c;
}

}  // namespace

std::optional<Controller> build_controller(const solution::Solution& s, const Deadline& deadline) {
  try {
    if (s.pfaffian.matching.model.spec.kind == spec::Kind::pde) return std::nullopt;
    return design(s, deadline);
  } catch (const UserError&) {
    throw;
  } catch (const Timeout&) {
    Controller c;
    c.timed_out = true;
    c.reason = "time limit reached while building the controller";
    return c;
  } catch (const InternalError&) {
    throw;
  } catch (const std::runtime_error& e) {  // the computer algebra gave up (and pole errors)
    Controller c;
    c.reason = std::string("the controller could not be built: ") + e.what();
    return c;
  } catch (const std::logic_error& e) {
    Controller c;
    c.reason = std::string("the controller could not be built: ") + e.what();
    return c;
  }
}

}  // namespace idapbc::control
