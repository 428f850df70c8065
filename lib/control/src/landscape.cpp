// The design landscape (see landscape.hpp).
#include "landscape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "idapbc/model/model.hpp"

namespace idapbc::control::detail {

namespace {

using GiNaC::ex;

// e at the point with the values; where the plain substitution meets 0/0, its normal form.
ex at(const ex& e, const GiNaC::exmap& point, const GiNaC::exmap& values) {
  try {
    return e.subs(point, GiNaC::subs_options::no_pattern).subs(values, GiNaC::subs_options::no_pattern);
  } catch (const GiNaC::pole_error&) {
    return GiNaC::normal(e.subs(point, GiNaC::subs_options::no_pattern)).subs(values, GiNaC::subs_options::no_pattern);
  }
}

// The point with the values substituted in its coordinates' values (x* may depend on parameters).
GiNaC::exmap point_at(const GiNaC::exmap& point, const GiNaC::exmap& values) {
  GiNaC::exmap p;
  for (const auto& [x, v] : point) p[x] = v.subs(values, GiNaC::subs_options::no_pattern);
  return p;
}

// Solves the small system A a = b by Gauss-Jordan elimination with partial pivoting; an
// unknown without a pivot (A singular) is free and taken 0.
std::vector<double> solve(Dense A, std::vector<double> b) {
  const std::size_t k = b.size();
  const double tol = 1e-12 * scale_of(A);
  std::vector<bool> used(k, false);
  std::vector<std::pair<std::size_t, std::size_t>> pivots;  // (row, column)
  for (std::size_t c = 0; c < k; ++c) {
    std::size_t best = k;
    for (std::size_t r = 0; r < k; ++r)
      if (!used[r] && std::abs(A[r][c]) > tol && (best == k || std::abs(A[r][c]) > std::abs(A[best][c]))) best = r;
    if (best == k) continue;
    used[best] = true;
    pivots.emplace_back(best, c);
    for (std::size_t r = 0; r < k; ++r) {
      if (r == best) continue;
      const double f = A[r][c] / A[best][c];
      for (std::size_t j = 0; j < k; ++j) A[r][j] -= f * A[best][j];
      b[r] -= f * b[best];
    }
  }
  std::vector<double> a(k, 0.0);
  for (const auto& [r, c] : pivots) a[c] = b[r] / A[r][c];
  return a;
}

}  // namespace

Pieces pieces(const Shaping& s, const GiNaC::matrix* Md, const GiNaC::exmap& values, const Deadline& deadline) {
  const std::size_t n = s.coordinates.size(), k = s.invariants.size();
  const GiNaC::exmap point = point_at(s.point, values);
  Pieces p;
  p.g0.resize(n);
  p.Jx.assign(k, std::vector<ex>(n));
  p.HE.assign(n, std::vector<ex>(n));
  p.Hxi.assign(k, std::vector<std::vector<ex>>(n, std::vector<ex>(n)));
  for (std::size_t i = 0; i < n; ++i) {
    deadline.check();
    const ex Ei = s.E.diff(s.coordinates[i]);
    p.g0[i] = at(Ei, point, values);
    for (std::size_t j = i; j < n; ++j) p.HE[i][j] = p.HE[j][i] = at(Ei.diff(s.coordinates[j]), point, values);
    for (std::size_t l = 0; l < k; ++l) {
      const ex xi = s.invariants[l].diff(s.coordinates[i]);
      p.Jx[l][i] = at(xi, point, values);
      for (std::size_t j = i; j < n; ++j)
        p.Hxi[l][i][j] = p.Hxi[l][j][i] = at(xi.diff(s.coordinates[j]), point, values);
    }
  }
  if (Md) {
    p.Md.assign(Md->rows(), std::vector<ex>(Md->cols()));
    for (unsigned i = 0; i < Md->rows(); ++i)
      for (unsigned j = 0; j < Md->cols(); ++j) p.Md[i][j] = at((*Md)(i, j), point, values);
  }
  return p;
}

Landscape::Landscape(const Shaping& s, const GiNaC::matrix* Md, const std::vector<GiNaC::symbol>& free,
                     const Deadline& deadline)
    : free_(free), n_(s.coordinates.size()), k_(s.invariants.size()), m_(Md ? Md->rows() : 0) {
  GiNaC::exmap values = s.parameters;
  for (const auto& t : free_) values.erase(t);
  const Pieces p = pieces(s, Md, values, deadline);
  std::vector<ex> all(p.g0);
  for (const auto& r : p.Jx) all.insert(all.end(), r.begin(), r.end());
  for (const auto& r : p.HE) all.insert(all.end(), r.begin(), r.end());
  for (const auto& h : p.Hxi)
    for (const auto& r : h) all.insert(all.end(), r.begin(), r.end());
  for (const auto& r : p.Md) all.insert(all.end(), r.begin(), r.end());
  for (ex& e : all) e = e.evalf();
  program_.emplace(all, free_);
  out_.resize(all.size());
}

Landscape::Score Landscape::score(const std::vector<double>& t) const {
  Score sc;
  (*program_)(t.data(), out_.data());
  for (double v : out_)
    if (!std::isfinite(v)) return sc;
  sc.defined = true;
  const double* v = out_.data();
  std::vector<double> g0(v, v + n_);
  v += n_;
  Dense Jx(k_, std::vector<double>(n_));
  for (auto& r : Jx)
    for (double& x : r) x = *v++;
  Dense B(n_, std::vector<double>(n_));
  for (auto& r : B)
    for (double& x : r) x = *v++;
  std::vector<Dense> Hxi(k_, Dense(n_, std::vector<double>(n_)));
  for (auto& h : Hxi)
    for (auto& r : h)
      for (double& x : r) x = *v++;
  Dense Md(m_, std::vector<double>(m_));
  for (auto& r : Md)
    for (double& x : r) x = *v++;
  // a from the normal equations (Jx Jx') a = -Jx g0; the residual must vanish.
  Dense JJ(k_, std::vector<double>(k_));
  std::vector<double> rhs(k_);
  for (std::size_t i = 0; i < k_; ++i) {
    for (std::size_t j = 0; j < k_; ++j)
      for (std::size_t l = 0; l < n_; ++l) JJ[i][j] += Jx[i][l] * Jx[j][l];
    for (std::size_t l = 0; l < n_; ++l) rhs[i] -= Jx[i][l] * g0[l];
  }
  const std::vector<double> a = solve(JJ, rhs);
  double residual = 0, size = 1;
  for (std::size_t l = 0; l < n_; ++l) {
    double r = g0[l];
    for (std::size_t j = 0; j < k_; ++j) r += Jx[j][l] * a[j];
    residual = std::max(residual, std::abs(r));
    size = std::max(size, std::abs(g0[l]));
  }
  sc.gradient = residual <= 1e-8 * size;
  for (std::size_t j = 0; j < k_; ++j)
    for (std::size_t r = 0; r < n_; ++r)
      for (std::size_t c = 0; c < n_; ++c) B[r][c] += a[j] * Hxi[j][r][c];
  double scale = scale_of(B);
  double low = std::numeric_limits<double>::infinity();
  const Dense Z = kernel(Jx, n_);
  if (!Z.empty()) low = model::eigenvalues(restrict_to(B, Z)).front();
  if (m_ > 0) {
    const auto mu = model::eigenvalues(Md);
    if (mu.front() <= 1e-12 * scale_of(Md)) {
      sc.margin = mu.front() / scale_of(Md) - 1;  // not positive definite: below any margin
      return sc;
    }
    scale = std::max(scale, 1 / mu.front());
    low = std::min(low, 1 / mu.back());
  }
  sc.margin = std::isfinite(low) ? low / scale : 1;
  return sc;
}

}  // namespace idapbc::control::detail
