// H_d and the feedback law (see control.hpp).
#include "idapbc/control/control.hpp"

#include "idapbc/expr/algebra.hpp"
#include "idapbc/matching/matching.hpp"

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

// Phi(xi) + particular, or nullopt.
std::optional<ex> shaped(const solution::Solved& s) {
  if (s.status != "solved" || !s.verified || s.implicit || !s.particular) return std::nullopt;
  ex phi = 0;
  if (!s.invariants.empty()) {
    GiNaC::exvector args;
    for (const auto& inv : s.invariants) args.push_back(inv.value);
    phi = GiNaC::function(phi_function(static_cast<unsigned>(args.size())), args);
    if (s.multiplier) phi = *s.multiplier * phi;
  }
  return phi + *s.particular;
}

// Small expressions are simplified; large ones are left as derived.
ex tidy(const ex& e) { return expr::tree_size(e, 400) < 400 ? GiNaC::normal(e) : e; }

void verify(Controller& c, const matrix& residual, const Deadline& deadline) {
  c.closed_loop_verified = true;
  c.verified_by = "symbolic";
  for (unsigned i = 0; i < residual.rows(); ++i) {
    deadline.check();
    const ex& r = residual(i, 0);
    std::string ev = expr::tree_size(r, 2000) < 2000 ? expr::zero_evidence(r)
                                                    : (expr::numerically_zero(r) ? "numeric" : "");
    if (ev.empty()) {
      c.closed_loop_verified = false;
      c.verified_by.clear();
      return;
    }
    if (ev == "numeric") c.verified_by = "numeric";
  }
}

std::optional<Controller> pch(const solution::Solution& sol, const Deadline& deadline) {
  const model::Model& m = sol.pfaffian.matching.model;
  if (sol.solutions.empty()) return std::nullopt;
  auto Ha = shaped(sol.solutions[0]);
  if (!Ha) return std::nullopt;
  Controller c;
  c.H_d = m.H + *Ha;
  const auto& x = m.coordinates;
  matrix target = m.J_d.sub(m.R_d).mul(gradient(c.H_d, x));
  matrix open = m.J.sub(m.R).mul(gradient(m.H, x));
  matrix u = left_solve(m.g, target.sub(open));
  for (unsigned i = 0; i < u.rows(); ++i) c.u.push_back(tidy(u(i, 0)));
  matrix uu(static_cast<unsigned>(c.u.size()), 1);
  for (unsigned i = 0; i < c.u.size(); ++i) uu(i, 0) = c.u[i];
  verify(c, open.add(m.g.mul(uu)).sub(target), deadline);
  return c;
}

std::optional<Controller> mechanical(const solution::Solution& sol, const Deadline& deadline) {
  if (sol.solutions.empty()) return std::nullopt;
  if (sol.kinetic && (sol.kinetic->status != "solved" || !sol.kinetic->verified)) return std::nullopt;
  auto Vd = shaped(sol.solutions.back());
  if (!Vd) return std::nullopt;
  const model::Model& m = sol.pfaffian.matching.model;
  const auto& q = m.coordinates;
  const auto& p = m.spec.p;
  const unsigned n = static_cast<unsigned>(q.size());
  matrix Md = sol.kinetic && sol.kinetic->M_d ? *sol.kinetic->M_d : m.M_d;
  matrix J2 = sol.kinetic && sol.kinetic->J_2 ? *sol.kinetic->J_2 : matrix(n, n);
  matrix Minv = normal_matrix(m.M.inverse()), Mdinv = normal_matrix(Md.inverse());
  matrix MdMinv = normal_matrix(Md.mul(Minv));
  matrix pv(n, 1);
  for (unsigned i = 0; i < n; ++i) pv(i, 0) = p[i];
  auto quad = [&](const matrix& W) { return (pv.transpose().mul(W).mul(pv))(0, 0) / 2; };
  Controller c;
  ex H = quad(Minv) + m.V;
  c.H_d = quad(Mdinv) + *Vd;
  matrix G = m.G, Gt = m.G.transpose();
  matrix dHdp = Mdinv.mul(pv);
  matrix damping = J2.sub(G.mul(m.Kv).mul(Gt));
  matrix inner = gradient(H, q).sub(MdMinv.mul(gradient(c.H_d, q))).add(damping.mul(dHdp));
  // (G'G)^-1 G' w = the solution of G tau = w (w is in the range of G where matching holds).
  matrix tau = left_solve(G, inner);
  for (unsigned i = 0; i < tau.rows(); ++i) c.u.push_back(tidy(tau(i, 0)));
  // Closed loop p' = -grad_q H + G tau against -M_d M^-1 grad_q H_d + (J_2 - G Kv G') grad_p H_d.
  matrix tt(static_cast<unsigned>(c.u.size()), 1);
  for (unsigned i = 0; i < c.u.size(); ++i) tt(i, 0) = c.u[i];
  matrix closed = G.mul(tt).sub(gradient(H, q));
  matrix target = damping.mul(dHdp).sub(MdMinv.mul(gradient(c.H_d, q)));
  verify(c, closed.sub(target), deadline);
  return c;
}

}  // namespace

std::optional<Controller> build_controller(const solution::Solution& s, const Deadline& deadline) {
  try {
    switch (s.pfaffian.matching.model.spec.kind) {
      case spec::Kind::pch: return pch(s, deadline);
      case spec::Kind::mechanical: return mechanical(s, deadline);
      case spec::Kind::pde: return std::nullopt;
    }
  } catch (const Timeout&) {
    Controller c;
    c.reason = "time limit reached while building the controller";
    return c;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace idapbc::control
