// Closed-loop simulation (see simulate.hpp).
#include "idapbc/simulate/simulate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "idapbc/core/errors.hpp"
#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/compile.hpp"

namespace idapbc::simulate {

namespace {

using GiNaC::ex;
using GiNaC::matrix;
using State = std::vector<double>;

struct Stop {
  std::string status, reason;
};

matrix gradient(const ex& f, const std::vector<GiNaC::symbol>& x) {
  matrix g(static_cast<unsigned>(x.size()), 1);
  for (unsigned i = 0; i < x.size(); ++i) g(i, 0) = f.diff(x[i]);
  return g;
}

// The plant's vector field with u(x) substituted: one expression per state.
std::vector<ex> closed_loop(const model::Model& m, const control::Law& law) {
  matrix u(static_cast<unsigned>(law.u.size()), 1);
  for (unsigned i = 0; i < law.u.size(); ++i) u(i, 0) = law.u[i];
  std::vector<ex> f;
  if (m.spec.kind == spec::Kind::mechanical) {
    const auto& q = m.coordinates;
    const unsigned n = static_cast<unsigned>(q.size());
    matrix p(n, 1);
    for (unsigned i = 0; i < n; ++i) p(i, 0) = m.spec.p[i];
    matrix Minv = m.M.inverse();
    ex H = (p.transpose().mul(Minv).mul(p))(0, 0) / 2 + m.V;
    matrix dq = Minv.mul(p), dp = m.G.mul(u).sub(gradient(H, q));
    for (unsigned i = 0; i < n; ++i) f.push_back(dq(i, 0));
    for (unsigned i = 0; i < n; ++i) f.push_back(dp(i, 0));
  } else {
    matrix dx = m.J.sub(m.R).mul(gradient(m.H, m.coordinates)).add(m.g.mul(u));
    for (unsigned i = 0; i < dx.rows(); ++i) f.push_back(dx(i, 0));
  }
  return f;
}

double distance(const State& a, const State& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

}  // namespace

Simulation simulate(const solution::Solution& sol, const control::Controller& c, const Options& o,
                    const Deadline& deadline) {
  IDAPBC_CHECK(c.chosen, "simulate needs a chosen Phi");
  const model::Model& m = sol.pfaffian.matching.model;
  for (const auto& p : m.spec.parameters)
    if (!p.value) throw errors::no_value(p.where, p.name);
  const auto& eq = c.equilibrium;
  const std::vector<GiNaC::symbol>& x = eq.coordinates;  // states, or q then p
  const std::size_t n = x.size();
  auto values = [&](const ex& e) { return e.subs(m.parameter_values, GiNaC::subs_options::no_pattern); };

  std::vector<ex> f = closed_loop(m, *c.chosen);
  for (ex& e : f) e = values(e);
  std::vector<ex> extra{values(c.chosen->H_d)};
  for (const ex& u : c.chosen->u) extra.push_back(values(u));
  expr::Compiled field(f, x), observed(extra, x);

  Simulation s;
  s.t_end = o.t_end;
  for (const auto& xi : x) {
    auto v = expr::evaluate(values(eq.point.at(xi)), {});
    if (!v) throw std::invalid_argument("the equilibrium has no numeric value");
    s.x_star.push_back(*v);
  }
  s.x0 = o.x0;
  s.start = o.x0.empty() ? Start::perturbation : o.start;
  if (s.x0.empty()) {
    // x* + delta_i, delta_i = 0.05 max(|x*_i|, 1) / sqrt(max(1, d2 H_d/dx_i^2)): a few per
    // cent of each coordinate, less along the stiff directions of H_d.
    std::vector<double> out(extra.size());
    auto Hd = [&](State y) {
      observed(y.data(), out.data());
      return out[0];
    };
    s.x0 = s.x_star;
    for (std::size_t i = 0; i < n; ++i) {
      double scale = std::max(std::abs(s.x_star[i]), 1.0), h = 1e-4 * scale;
      State a = s.x_star, b = s.x_star;
      a[i] += h;
      b[i] -= h;
      double curv = (Hd(a) - 2 * Hd(s.x_star) + Hd(b)) / (h * h);
      s.x0[i] += 0.05 * scale / std::sqrt(std::max(1.0, std::isfinite(curv) ? curv : 1.0));
    }
  }
  if (s.x0.size() != n) throw std::invalid_argument(fmt::format("x0 needs {} values, one per state", n));

  s.columns.push_back("t");
  for (const auto& xi : x) s.columns.push_back(xi.get_name());
  s.columns.push_back("H_d");
  for (std::size_t i = 0; i < c.chosen->u.size(); ++i) s.columns.push_back(fmt::format("u{}", i + 1));

  struct NonFinite {};
  auto rhs = [&](const State& y, State& dy, double /*t*/) {
    ++s.evaluations;
    field(y.data(), dy.data());
    for (double v : dy)
      if (!std::isfinite(v)) throw NonFinite{};
  };
  std::vector<double> out(extra.size());
  auto observe = [&](const State& y, double t) {
    std::vector<double> row{t};
    row.insert(row.end(), y.begin(), y.end());
    observed(y.data(), out.data());
    row.insert(row.end(), out.begin(), out.end());
    s.rows.push_back(std::move(row));
    s.t_reached = t;
  };
  // Adaptive steps of the controlled Dormand-Prince stepper; a step whose trial points leave
  // the domain (a non-finite value) is retried with half the step, like a rejected one.
  // Rows are the accepted steps nearest after each of `samples` equally spaced times.
  namespace ode = boost::numeric::odeint;
  auto stepper = ode::make_controlled(o.abs_tol, o.rel_tol, ode::runge_kutta_dopri5<State>());
  State y = s.x0, next(n);
  double t = 0, dt = 1e-6 * std::max(o.t_end, 1.0);
  const double every = o.t_end / static_cast<double>(o.samples);
  double sample = every;
  s.status = "completed";
  observe(y, 0);
  while (t < o.t_end) {
    deadline.check();
    if (s.evaluations > o.max_evaluations) {
      s.status = "too_many_steps";
      s.reason = fmt::format("more than {} evaluations of the closed loop (stiff?)", o.max_evaluations);
      break;
    }
    dt = std::min(dt, o.t_end - t);
    ode::controlled_step_result r;
    next = y;
    try {
      r = stepper.try_step(rhs, next, t, dt);
    } catch (const NonFinite&) {
      r = ode::fail;
      dt /= 2;
      stepper.reset();  // its stored derivative may be from the failed trial
    }
    if (r == ode::success) {
      y.swap(next);
      if (t >= sample || t >= o.t_end) {
        observe(y, t);
        while (sample <= t) sample += every;
      }
    } else if (dt < 1e-12 * std::max(1.0, std::abs(t))) {
      s.status = "diverged";
      s.reason = fmt::format("the closed loop left its domain or blew up at t = {:.6g}", t);
      if (s.rows.back()[0] != t) observe(y, t);
      break;
    }
  }
  const auto& first = s.rows.front();
  const auto& last = s.rows.back();
  State xl(last.begin() + 1, last.begin() + 1 + static_cast<long>(n));
  s.initial_distance = distance(s.x0, s.x_star);
  s.final_distance = distance(xl, s.x_star);
  s.H_d_initial = first[n + 1];
  s.H_d_final = last[n + 1];
  s.H_d_decreasing = true;
  const double tol = 1e-9 * std::max(1.0, std::abs(s.H_d_initial));
  for (std::size_t k = 1; k < s.rows.size(); ++k)
    if (s.rows[k][n + 1] > s.rows[k - 1][n + 1] + tol) s.H_d_decreasing = false;
  s.converged = s.status == "completed" && s.final_distance < 1e-2 * s.initial_distance;
  return s;
}

std::string csv(const Simulation& s) {
  std::ostringstream os;
  for (std::size_t i = 0; i < s.columns.size(); ++i) os << (i ? "," : "") << s.columns[i];
  os << "\n";
  for (const auto& r : s.rows) {
    for (std::size_t i = 0; i < r.size(); ++i) os << (i ? "," : "") << fmt::format("{:.10g}", r[i]);
    os << "\n";
  }
  return os.str();
}

}  // namespace idapbc::simulate
