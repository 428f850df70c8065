// H_d and the feedback law (see control.hpp).
#include "idapbc/control/control.hpp"

#include "definite.hpp"
#include "equilibrium.hpp"

#include <fmt/format.h>

#include "idapbc/expr/algebra.hpp"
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

void verify(Law& c, const matrix& residual, const Deadline& deadline) {
  c.closed_loop_verified = true;
  c.verified_by = Evidence::symbolic;
  for (unsigned i = 0; i < residual.rows(); ++i) {
    deadline.check();
    const ex& r = residual(i, 0);
    std::optional<Evidence> ev;
    if (expr::tree_size(r, 2000) < 2000)
      ev = expr::zero_evidence(r);
    else if (expr::numerically_zero(r))
      ev = Evidence::numeric;
    if (!ev) {
      c.closed_loop_verified = false;
      c.verified_by = Evidence::none;
      return;
    }
    if (*ev == Evidence::numeric) c.verified_by = Evidence::numeric;
  }
}

matrix column(const std::vector<ex>& v) {
  matrix m(static_cast<unsigned>(v.size()), 1);
  for (unsigned i = 0; i < v.size(); ++i) m(i, 0) = v[i];
  return m;
}

// PCH: H_d = H + H_a, u from the matching identity, the closed loop checked.
Law pch_law(const model::Model& m, const ex& H_a, const Deadline& deadline) {
  Law c;
  c.H_d = m.H + H_a;
  const auto& x = m.coordinates;
  matrix target = m.J_d.sub(m.R_d).mul(gradient(c.H_d, x));
  matrix open = m.J.sub(m.R).mul(gradient(m.H, x));
  matrix u = left_solve(m.g, target.sub(open));
  for (unsigned i = 0; i < u.rows(); ++i) c.u.push_back(tidy(u(i, 0)));
  verify(c, open.add(m.g.mul(column(c.u))).sub(target), deadline);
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
  k.Minv = normal_matrix(m.M.inverse());
  k.Mdinv = normal_matrix(k.Md.inverse());
  k.MdMinv = normal_matrix(k.Md.mul(k.Minv));
  k.pv = matrix(n, 1);
  for (unsigned i = 0; i < n; ++i) k.pv(i, 0) = m.spec.p[i];
  k.H = (k.pv.transpose().mul(k.Minv).mul(k.pv))(0, 0) / 2 + m.V;
  return k;
}

// Mechanical: H_d = p' M_d^-1 p / 2 + V_d and tau of eq. (3a), the closed loop checked.
Law mechanical_law(const model::Model& m, const Mechanics& k, const ex& V_d, const Deadline& deadline) {
  const auto& q = m.coordinates;
  Law c;
  c.H_d = (k.pv.transpose().mul(k.Mdinv).mul(k.pv))(0, 0) / 2 + V_d;
  matrix G = m.G, Gt = m.G.transpose();
  matrix dHdp = k.Mdinv.mul(k.pv);
  matrix damping = k.J2.sub(G.mul(m.Kv).mul(Gt));
  matrix inner = gradient(k.H, q).sub(k.MdMinv.mul(gradient(c.H_d, q))).add(damping.mul(dHdp));
  // (G'G)^-1 G' w = the solution of G tau = w (w is in the range of G where matching holds).
  matrix tau = left_solve(G, inner);
  for (unsigned i = 0; i < tau.rows(); ++i) c.u.push_back(tidy(tau(i, 0)));
  // Closed loop p' = -grad_q H + G tau against -M_d M^-1 grad_q H_d + (J_2 - G Kv G') grad_p H_d.
  matrix closed = G.mul(column(c.u)).sub(gradient(k.H, q));
  matrix target = damping.mul(dHdp).sub(k.MdMinv.mul(gradient(c.H_d, q)));
  verify(c, closed.sub(target), deadline);
  return c;
}

// M_d(q*) positive definite at the parameter values, proved (definite.hpp).
bool kinetic_positive(const matrix& Md, const model::Model& m) {
  std::vector<std::vector<ex>> a(Md.rows(), std::vector<ex>(Md.cols()));
  for (unsigned i = 0; i < Md.rows(); ++i)
    for (unsigned j = 0; j < Md.cols(); ++j) a[i][j] = Md(i, j).subs(m.equilibrium, GiNaC::subs_options::no_pattern);
  return detail::positive_definite(a, m.parameter_values).verdict == detail::Definite::positive;
}

std::optional<Controller> build(const solution::Solution& sol, const Deadline& deadline) {
  const model::Model& m = sol.pfaffian.matching.model;
  const bool mech = m.spec.kind == spec::Kind::mechanical;
  if (sol.solutions.empty()) return std::nullopt;
  if (mech && sol.kinetic && (sol.kinetic->status != Status::solved || !sol.kinetic->verified)) return std::nullopt;
  const solution::Solved& s = mech ? sol.solutions.back() : sol.solutions[0];
  if (!complete(s)) return std::nullopt;

  std::optional<Mechanics> k;
  if (mech) k = mechanics(sol);
  auto law = [&](const ex& phi) {
    return mech ? mechanical_law(m, *k, phi + *s.particular, deadline) : pch_law(m, phi + *s.particular, deadline);
  };
  Controller c;
  c.general = law(symbolic_phi(s));

  detail::Shaping shaping{m.coordinates, mech ? *s.particular : m.H + *s.particular, invariants_of(s),
                          m.equilibrium, m.parameter_values};
  c.equilibrium = detail::choose_phi(shaping, m.spec, deadline);
  Equilibrium& eq = c.equilibrium;
  // Mechanical: the Hessian of H_d in p at (q*, 0) is M_d(q*)^-1, which no Phi shapes.
  if (mech && eq.given && !kinetic_positive(k->Md, m)) {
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
  if (!eq.assignable) return c;
  Law chosen = law(detail::phi_of_x(eq, shaping.invariants));
  detail::check_minimum(eq, chosen.H_d, eq.coordinates, eq.point, m.parameter_values, deadline);
  if (eq.assignable && !chosen.closed_loop_verified) {
    eq.assignable = false;
    eq.reason = "the closed loop with the chosen Phi did not verify";
  }
  // The certificate: grad H_d(x*) = 0, the Hessian positive definite (proved), the closed loop
  // matched. Only then is there a law to emit.
  if (eq.assignable) c.chosen = std::move(chosen);
  if (c.chosen) eq.region = detail::estimate_region(sol, *c.chosen, eq, deadline);
  if (eq.assignable && eq.ill_conditioned)
    c.warnings.push_back({"ill_conditioned", m.spec.equilibrium_where,
                          fmt::format("x* is a strict minimum of H_d, but an ill-conditioned one: the "
                                      "smallest/largest Hessian eigenvalue is {:.3g} (below {:g}); the "
                                      "closed loop converges slowly along some direction",
                                      eq.eigenvalues.front() / eq.eigenvalues.back(), kIllConditioned)});
  return c;
}

std::string values_text(const std::vector<int>& vs) { return fmt::format("{}", fmt::join(vs, ", ")); }

// M_d's free family constant C: the admissible values in their order, each on an instance of
// the solution; the first for which x* is assigned, else the first that gives a controller.
std::optional<Controller> choose_constant(const solution::Solution& s, const Deadline& deadline) {
  const std::string C = s.kinetic->constant->get_name();
  const std::string all = values_text(s.kinetic->candidates);
  const bool with_equilibrium = !s.pfaffian.matching.model.equilibrium.empty();
  std::optional<Controller> first;
  std::vector<int> tried;  // values with a controller but x* not assigned
  for (int value : s.kinetic->candidates) {
    deadline.check();
    auto instance = solution::instantiate(s, value);
    if (!instance) continue;  // degenerate at this value
    auto c = build(*instance, deadline);
    if (!c) continue;
    c->solution = std::move(instance);
    std::string& choice = c->solution->kinetic->choice;
    if (!with_equilibrium) {
      choice = fmt::format("{} = {}: the first admissible constant ({}); no equilibrium given", C, value, all);
      return c;
    }
    if (c->chosen) {
      choice = fmt::format("{} = {}: the first admissible constant ({}) for which x* is a strict minimum of H_d{}",
                           C, value, all, tried.empty() ? "" : " (not so with " + C + " = " + values_text(tried) + ")");
      return c;
    }
    tried.push_back(value);
    if (!first) first = std::move(c);
  }
  if (first)
    first->solution->kinetic->choice =
        fmt::format("{} = {}: the first admissible constant ({}); x* is a strict minimum of H_d with none of {}", C,
                    tried.front(), all, values_text(tried));
  return first;
}

}  // namespace

std::optional<Controller> build_controller(const solution::Solution& s, const Deadline& deadline) {
  try {
    if (s.pfaffian.matching.model.spec.kind == spec::Kind::pde) return std::nullopt;
    if (s.kinetic && s.kinetic->constant) return choose_constant(s, deadline);
    return build(s, deadline);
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
