// The region-of-attraction estimate (see region.hpp for what is sampled and the rule).
#include "region.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <system_error>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/compile.hpp"
#include "idapbc/expr/gave_up.hpp"

namespace idapbc::control::detail {

namespace {

using GiNaC::ex;

// A function that must keep at every point of the region the sign it has at x*, and a part of
// its size there (floor = RegionOptions::floor |f(x*)|).
struct Validity {
  RegionLimit kind;
  ex f;
};

// What the sampling needs of a validity function (plain numbers: it runs on a thread of its own,
// which must touch no GiNaC object).
struct Check {
  RegionLimit kind;
  double sign = 1;
  double floor = 0;
};

void add(std::vector<Validity>& out, RegionLimit kind, const ex& f) {
  for (const auto& v : out)
    if (v.f.is_equal(f)) return;
  out.push_back({kind, f});
}

// Denominators (negative powers), bases of non-integer powers, logarithms' arguments and tan's
// cosines, wherever they depend on the coordinates.
void collect(const ex& e, const std::vector<GiNaC::symbol>& x, std::vector<Validity>& out) {
  if (GiNaC::is_a<GiNaC::power>(e) && expr::depends_on(e.op(0), x)) {
    const ex& k = e.op(1);
    if (!GiNaC::is_a<GiNaC::numeric>(k) || !GiNaC::ex_to<GiNaC::numeric>(k).is_integer())
      add(out, RegionLimit::root, e.op(0));
    else if (GiNaC::ex_to<GiNaC::numeric>(k).is_negative())
      add(out, RegionLimit::denominator, e.op(0));
  } else if (GiNaC::is_a<GiNaC::function>(e) && expr::depends_on(e, x)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (name == "log") add(out, RegionLimit::logarithm, e.op(0));
    if (name == "tan") add(out, RegionLimit::denominator, GiNaC::cos(e.op(0)));
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect(e.op(i), x, out);
}

bool contains(const std::vector<GiNaC::symbol>& v, const GiNaC::symbol& s) {
  return std::any_of(v.begin(), v.end(), [&](const GiNaC::symbol& t) { return t.is_equal(s); });
}

// The radical inverse of i in `base` (the Halton sequence's coordinate).
double radical_inverse(std::size_t i, unsigned base) {
  double f = 1, r = 0;
  while (i > 0) {
    f /= base;
    r += f * static_cast<double>(i % base);
    i /= base;
  }
  return r;
}

std::vector<unsigned> primes(std::size_t count) {
  std::vector<unsigned> p;
  for (unsigned k = 2; p.size() < count; ++k)
    if (std::none_of(p.begin(), p.end(), [&](unsigned q) { return k % q == 0; })) p.push_back(k);
  return p;
}

using Vector = std::vector<double>;
using Matrix = std::vector<Vector>;  // rows

Vector times(const Matrix& W, const Vector& u) {
  Vector v(u.size(), 0.0);
  for (std::size_t i = 0; i < u.size(); ++i)
    for (std::size_t j = 0; j < u.size(); ++j) v[i] += W[i][j] * u[j];
  return v;
}

Vector unit(Vector v) {
  double norm = 0;
  for (double x : v) norm += x * x;
  norm = std::sqrt(norm);
  for (double& x : v) x /= norm;
  return v;
}

// The unit directions of the rays, in scaled coordinates: the axes, then, mapped by the
// whitening W (so that they crowd into the directions where H_d is soft, the valleys that
// lead to other minima), the whitened axes, the whitened diagonals (n <= 5) and Halton points of
// [-1, 1]^n.
Matrix directions(std::size_t n, std::size_t count, const Matrix& W) {
  Matrix d;
  auto both = [&](const Vector& v) {
    Vector m(v);
    for (double& x : m) x = -x;
    d.push_back(unit(v));
    d.push_back(unit(m));
  };
  for (std::size_t i = 0; i < n; ++i) {
    Vector v(n, 0.0);
    v[i] = 1;
    both(v);
  }
  if (n == 1) return d;
  for (std::size_t i = 0; i < n; ++i) {
    Vector v(n, 0.0);
    v[i] = 1;
    both(times(W, v));
  }
  if (n <= 5)
    for (std::size_t mask = 0; mask < (std::size_t{1} << n) && d.size() < count; ++mask) {
      Vector v(n);
      for (std::size_t i = 0; i < n; ++i) v[i] = (mask >> i) & 1 ? -1.0 : 1.0;
      d.push_back(unit(times(W, v)));
    }
  const auto base = primes(n);
  for (std::size_t k = 1; d.size() < count && k < 100 * count; ++k) {
    Vector v(n);
    double norm = 0;
    for (std::size_t i = 0; i < n; ++i) {
      v[i] = 2 * radical_inverse(k, base[i]) - 1;
      norm += v[i] * v[i];
    }
    if (std::sqrt(norm) < 0.1) continue;
    d.push_back(unit(times(W, v)));
  }
  return d;
}

// Lower-triangular L with L L' = a (Cholesky), or nothing when a is not positive definite.
std::optional<Matrix> cholesky(const Matrix& a) {
  const std::size_t n = a.size();
  Matrix L(n, Vector(n, 0.0));
  for (std::size_t j = 0; j < n; ++j) {
    double d = a[j][j];
    for (std::size_t k = 0; k < j; ++k) d -= L[j][k] * L[j][k];
    if (!(d > 0)) return std::nullopt;
    L[j][j] = std::sqrt(d);
    for (std::size_t i = j + 1; i < n; ++i) {
      double v = a[i][j];
      for (std::size_t k = 0; k < j; ++k) v -= L[i][k] * L[j][k];
      L[i][j] = v / L[j][j];
    }
  }
  return L;
}

// One evaluation along a ray.
struct Sample {
  bool good = true;
  RegionLimit why = RegionLimit::sampling_box;
  int which = -1;        // the validity function that failed
  double H = 0;          // H_d - H_d(x*)
  double slope = 0;      // dH_d/dt along the ray
  double grad_norm = 0;  // |S grad H_d|
};

class Ray {
 public:
  Ray(const expr::Compiled& f, const std::vector<double>& x_star, const std::vector<double>& scale,
      const std::vector<Check>& checks, std::size_t md_size, double H_star, std::size_t& samples)
      : f_(f),
        x_star_(x_star),
        scale_(scale),
        checks_(checks),
        md_(md_size),
        H_star_(H_star),
        samples_(samples),
        x_(x_star.size()),
        out_(f.size()) {}

  std::vector<double> point(const std::vector<double>& d, double t) const {
    std::vector<double> x(x_star_.size());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = x_star_[i] + t * scale_[i] * d[i];
    return x;
  }

  Sample at(const std::vector<double>& d, double t) {
    ++samples_;
    x_ = point(d, t);
    f_(x_.data(), out_.data());
    const std::size_t n = x_.size();
    Sample s;
    s.H = out_[0] - H_star_;
    for (std::size_t k = 0; k < checks_.size(); ++k) {
      double v = out_[1 + n + k];
      if (checks_[k].sign != 0 && !(v * checks_[k].sign > checks_[k].floor))
        return bad(s, checks_[k].kind, static_cast<int>(k));
    }
    if (md_ > 0) {
      auto d = pivots(&out_[1 + n + checks_.size()]);
      for (std::size_t j = 0; j < md_; ++j)
        if (!(d[j] > md_floor_[j])) return bad(s, RegionLimit::M_d, -1);
    }
    double slope = 0, norm = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double g = out_[1 + i] * scale_[i];
      slope += g * d[i];
      norm += g * g;
    }
    s.slope = slope;
    s.grad_norm = std::sqrt(norm);
    if (!std::isfinite(s.H) || !std::isfinite(slope)) return bad(s, RegionLimit::non_finite, -1);
    if (!(slope > 0)) return bad(s, RegionLimit::not_increasing, -1);
    return s;
  }

 private:
  static Sample bad(Sample s, RegionLimit why, int which) {
    s.good = false;
    s.why = why;
    s.which = which;
    return s;
  }

 public:
  // The pivots of a Cholesky factorisation of M_d (its row-major upper triangle): all positive
  // iff M_d is positive definite; after the first that is not, the rest are left 0.
  std::vector<double> pivots(const double* upper) const {
    const std::size_t m = md_;
    std::vector<double> a(m * m), d(m, 0.0);
    for (std::size_t i = 0, k = 0; i < m; ++i)
      for (std::size_t j = i; j < m; ++j, ++k) a[i * m + j] = a[j * m + i] = upper[k];
    for (std::size_t j = 0; j < m; ++j) {
      d[j] = a[j * m + j];
      for (std::size_t k = 0; k < j; ++k) d[j] -= a[j * m + k] * a[j * m + k];
      if (!(d[j] > 0)) return d;
      double r = std::sqrt(d[j]);
      a[j * m + j] = r;
      for (std::size_t i = j + 1; i < m; ++i) {
        double v = a[i * m + j];
        for (std::size_t k = 0; k < j; ++k) v -= a[i * m + k] * a[j * m + k];
        a[i * m + j] = v / r;
      }
    }
    return d;
  }
  void set_md_floor(std::vector<double> floor) { md_floor_ = std::move(floor); }

 private:
  const expr::Compiled& f_;
  const std::vector<double>& x_star_;
  const std::vector<double>& scale_;
  const std::vector<Check>& checks_;
  std::size_t md_;
  double H_star_;
  std::size_t& samples_;
  std::vector<double> x_, out_;
  std::vector<double> md_floor_;
};

// A level below the best so far by more than rounding: of rays that tie (a symmetric H_d), the
// first in their fixed order sets the limit, whatever the rounding of H_d's printed form.
bool lower(double level, double best) {
  return std::isinf(best) || level < best - 1e-9 * std::abs(best);
}

Region not_estimated(std::string why) {
  Region r;
  r.reason = std::move(why);
  return r;
}

// The sampling's whole input: the compiled H_d, gradient, validity functions and M_d's upper
// triangle (outputs in that order), x* and the scales, the values at x*. No GiNaC object.
struct Sampling {
  expr::Compiled f;
  std::vector<double> x_star, scale, at_star;
  std::vector<Check> checks;
  std::size_t md = 0;
  RegionOptions o;
  Deadline deadline;
};

// The region as sampled, the limiting expression left to the thread that finishes it (`which`:
// the validity function that set the limit, if one did).
struct Sampled {
  Region region;
  int which = -1;
  bool timed_out = false;
};

Sampled sample(const Sampling& job);

}  // namespace
}  // namespace idapbc::control::detail

namespace idapbc::control {

using detail::Sampled;
using detail::not_estimated;

struct PendingRegion::State {
  std::optional<Region> region;   // once finished
  std::future<Sampled> sampling;  // until then
  std::vector<GiNaC::ex> limits;  // the validity functions, for the limiting expression
};

PendingRegion::PendingRegion(Region r) : state_(std::make_shared<State>()) { state_->region = std::move(r); }

const Region& PendingRegion::operator*() const {
  State& s = *state_;
  if (!s.region) {
    Sampled out = s.sampling.get();
    if (out.timed_out) {
      s.region = not_estimated("the time limit was reached");
    } else {
      if (out.which >= 0) out.region.limit_expression = s.limits[static_cast<std::size_t>(out.which)];
      s.region = std::move(out.region);
    }
    s.limits.clear();
  }
  return *s.region;
}

}  // namespace idapbc::control

namespace idapbc::control::detail {

Region estimate_region(const RegionProblem& p, const Deadline& deadline, const RegionOptions& o) {
  return *start_region(p, deadline, o);
}

PendingRegion start_region(const RegionProblem& p, const Deadline& deadline, const RegionOptions& o) {
  const auto& x = p.coordinates;
  const std::size_t n = x.size();
  auto values = [&](const ex& e) { return e.subs(p.parameters, GiNaC::subs_options::no_pattern); };
  const ex H = values(p.H_d);

  std::vector<double> x_star, scale;
  for (const auto& xi : x) {
    auto it = p.point.find(xi);
    auto v = it == p.point.end() ? std::nullopt : expr::evaluate(values(it->second), {});
    if (!v || !std::isfinite(*v)) return not_estimated("x* has no numeric value");
    x_star.push_back(*v);
    scale.push_back(std::max(std::abs(*v), 1.0));
  }

  // The validity functions: the spec's assume on the states first, then what H_d, u and the
  // plant divide by or take logarithms and roots of.
  std::vector<Validity> checks;
  for (const auto& s : p.positive)
    if (contains(x, s)) add(checks, RegionLimit::assume, s);
  for (const auto& s : p.nonzero)
    if (contains(x, s)) add(checks, RegionLimit::assume, s);
  collect(H, x, checks);
  for (const auto& e : p.scanned) collect(values(e), x, checks);
  std::vector<ex> outputs{H};
  for (const auto& xi : x) outputs.push_back(H.diff(xi));
  std::size_t md = 0;
  if (p.M_d) md = p.M_d->rows();

  std::string failure;
  auto compiled = expr::cas_attempt(
      [&]() -> std::optional<expr::Compiled> {
        std::vector<ex> all = outputs;
        for (const auto& c : checks) all.push_back(c.f);
        for (std::size_t i = 0; i < md; ++i)
          for (std::size_t j = i; j < md; ++j)
            all.push_back(values((*p.M_d)(static_cast<unsigned>(i), static_cast<unsigned>(j))));
        return expr::Compiled(all, x);
      },
      [&](const std::exception& e) -> std::optional<expr::Compiled> {
        failure = e.what();
        return std::nullopt;
      });
  if (!compiled)
    return not_estimated("H_d and the validity functions cannot be evaluated numerically: " +
                         failure);

  // The signs at x*; a function that vanishes there (sqrt(q^2) at q* = 0) tells nothing and is
  // left out (sign 0).
  std::vector<double> out(compiled->size());
  (*compiled)(x_star.data(), out.data());
  if (!std::isfinite(out[0])) return not_estimated("H_d(x*) is not finite at the parameter values");
  auto job = std::make_shared<Sampling>(Sampling{std::move(*compiled), std::move(x_star), std::move(scale), out,
                                                 {}, md, o, deadline});
  auto state = std::make_shared<PendingRegion::State>();
  for (const auto& c : checks) {
    double v = out[1 + n + job->checks.size()];
    job->checks.push_back({c.kind, !std::isfinite(v) || v == 0 ? 0.0 : v > 0 ? 1.0 : -1.0, o.floor * std::abs(v)});
    state->limits.push_back(c.f);
  }
  // On a thread of its own when one can be started (the answer is the same either way).
  auto run = [job] { return sample(*job); };
  try {
    state->sampling = std::async(std::launch::async, run);
  } catch (const std::system_error&) {
    state->sampling = std::async(std::launch::deferred, run);
  }
  return PendingRegion(std::move(state));
}

namespace {

Sampled sample(const Sampling& job) try {
  const std::vector<double>& x_star = job.x_star;
  const std::vector<double>& scale = job.scale;
  const std::vector<double>& out = job.at_star;
  const std::vector<Check>& checks = job.checks;
  const expr::Compiled* compiled = &job.f;
  const RegionOptions& o = job.o;
  const Deadline& deadline = job.deadline;
  const std::size_t n = x_star.size(), md = job.md;
  const double H_star = out[0];

  Region r;
  r.radius = o.radius;
  Ray ray(*compiled, x_star, scale, checks, md, H_star, r.samples);
  if (md > 0) {
    auto d = ray.pivots(&out[1 + n + checks.size()]);
    for (double& v : d) v *= o.floor;
    ray.set_md_floor(std::move(d));
  }

  // The whitening W = L^-T of the Hessian of H_d at x* in scaled coordinates (central
  // differences of the gradient), floored at 1e-4 of its trace so that no direction takes all
  // the rays; the identity if that fails. Lt = L' maps a direction back (W^-1).
  Matrix W(n, Vector(n, 0.0)), Lt(n, Vector(n, 0.0));
  for (std::size_t i = 0; i < n; ++i) W[i][i] = Lt[i][i] = 1;
  {
    Matrix hess(n, Vector(n, 0.0));
    const double h = 1e-4;
    double trace = 0;
    for (std::size_t j = 0; j < n; ++j) {
      Vector a = x_star, b = x_star, ga(out.size()), gb(out.size());
      a[j] += h * scale[j];
      b[j] -= h * scale[j];
      (*compiled)(a.data(), ga.data());
      (*compiled)(b.data(), gb.data());
      for (std::size_t i = 0; i < n; ++i) hess[i][j] = (ga[1 + i] - gb[1 + i]) * scale[i] / (2 * h);
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < i; ++j) hess[i][j] = hess[j][i] = (hess[i][j] + hess[j][i]) / 2;
      trace += hess[i][i];
    }
    for (std::size_t i = 0; i < n; ++i) hess[i][i] += 1e-4 * trace;
    if (auto L = std::isfinite(trace) && trace > 0 ? cholesky(hess) : std::nullopt) {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) Lt[i][j] = (*L)[j][i];
      // W = L^-T: column k solves L' w = e_k (back substitution).
      for (std::size_t k = 0; k < n; ++k)
        for (std::size_t i = n; i-- > 0;) {
          double v = i == k ? 1.0 : 0.0;
          for (std::size_t j = i + 1; j < n; ++j) v -= Lt[i][j] * W[j][k];
          W[i][k] = v / Lt[i][i];
        }
    }
  }

  // A ray walked out to its first bad point, or until H_d exceeds the smallest level found so
  // far (that ray cannot lower it, and H_d increases up to there).
  const double inf = std::numeric_limits<double>::infinity();
  double best = inf;
  Vector best_dir;
  int which = -1;  // the validity function that set the limit, if one did
  Matrix dirs;
  std::vector<double> t_end;
  auto walk = [&](const Vector& d) {
    deadline.check();
    double t_prev = 0, gmax = 0, end = 0;
    Sample prev;  // x* itself
    for (double t = o.first_step;; t = std::min(t * o.growth, o.radius)) {
      Sample s = ray.at(d, t);
      if (!s.good) {
        double lo = t_prev, hi = t;
        Sample good = prev, bad = s;
        for (int i = 0; i < o.bisections; ++i) {
          double mid = (lo + hi) / 2;
          Sample m = ray.at(d, mid);
          if (m.good)
            lo = mid, good = m;
          else
            hi = mid, bad = m;
        }
        end = lo;
        if (lower(good.H, best)) {
          best = good.H;
          best_dir = d;
          r.limited_by = bad.why;
          // dH_d/dt changes sign where the gradient (nearly) vanishes: another critical point.
          if (bad.why == RegionLimit::not_increasing &&
              bad.grad_norm < 1e-3 * std::max(gmax, good.grad_norm))
            r.limited_by = RegionLimit::critical_point;
          which = bad.which;
        }
        break;
      }
      gmax = std::max(gmax, s.grad_norm);
      if (s.H >= best) {
        end = t;
        break;
      }
      if (t >= o.radius) {
        end = t;
        if (!lower(s.H, best)) break;
        best = s.H;
        best_dir = d;
        r.limited_by = RegionLimit::sampling_box;
        which = -1;
        break;
      }
      t_prev = t;
      prev = s;
    }
    dirs.push_back(d);
    t_end.push_back(end);
  };
  for (const auto& d : directions(n, o.rays, W)) walk(d);

  // Refinement: a compass search over the directions around the one that set the limit (in
  // whitened coordinates, steps 0.25 down to 0.01), a limit between the rays approached.
  if (n > 1 && !best_dir.empty()) {
    Vector u = unit(times(Lt, best_dir));
    std::size_t budget = o.refinements;
    for (double step = 0.25; step >= 0.01 && budget > 0; step /= 2) {
      bool moved = true;
      while (moved && budget > 0) {
        moved = false;
        for (std::size_t i = 0; i < n && !moved && budget > 0; ++i)
          for (double sign : {1.0, -1.0}) {
            if (budget == 0) break;
            Vector v = u;
            v[i] += sign * step;
            v = unit(v);
            const double before = best;
            --budget;
            walk(unit(times(W, v)));
            if (best < before) {
              u = v;
              moved = true;
              break;
            }
          }
      }
    }
  }
  r.rays = dirs.size();

  r.estimated = true;
  r.limit_level = best;
  r.level = o.margin * best;
  // Where each ray crosses the level c: H_d increases on [0, t_end] and exceeds c at t_end.
  r.lo = r.hi = x_star;
  r.boundary_point = x_star;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    if (r.level <= 0) break;
    deadline.check();
    double lo = 0, hi = t_end[k];
    for (int i = 0; i < 20; ++i) {
      double mid = (lo + hi) / 2;
      (ray.at(dirs[k], mid).H < r.level ? lo : hi) = mid;
    }
    auto y = ray.point(dirs[k], lo);
    for (std::size_t i = 0; i < n; ++i) {
      r.lo[i] = std::min(r.lo[i], y[i]);
      r.hi[i] = std::max(r.hi[i], y[i]);
    }
    if (dirs[k] == best_dir) r.boundary_point = y;
  }
  return {std::move(r), which, false};
} catch (const Timeout&) {
  return {Region(), -1, true};
}

}  // namespace

PendingRegion start_region(const solution::Solution& s, const Law& law, const Equilibrium& e,
                           const Deadline& deadline) {
  const model::Model& m = s.pfaffian.matching.model;
  RegionProblem p;
  p.H_d = law.H_d;
  p.scanned = law.u;
  if (m.spec.kind == spec::Kind::pch) p.scanned.push_back(m.H);
  if (m.spec.kind == spec::Kind::mechanical) {
    p.M_d = s.kinetic && s.kinetic->M_d ? *s.kinetic->M_d : m.M_d;
    const GiNaC::matrix Minv = m.M.inverse();
    for (unsigned i = 0; i < Minv.rows(); ++i)
      for (unsigned j = 0; j < Minv.cols(); ++j) p.scanned.push_back(Minv(i, j));
  }
  p.coordinates = e.coordinates;
  p.point = e.point;
  p.parameters = m.parameter_values;
  p.positive = m.spec.positive;
  p.nonzero = m.spec.nonzero;
  return start_region(p, deadline);
}

}  // namespace idapbc::control::detail
