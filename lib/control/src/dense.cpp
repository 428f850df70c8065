// Small dense matrices of doubles (see dense.hpp).
#include "dense.hpp"

#include <algorithm>
#include <cmath>

#include "idapbc/expr/algebra.hpp"

namespace idapbc::control::detail {

namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

double scale_of(const Dense& m) {
  double s = 1;
  for (const auto& r : m)
    for (double v : r) s = std::max(s, std::abs(v));
  return s;
}

Dense kernel(const Dense& rows, std::size_t n) {
  Dense range, ker;
  const double tol = 1e-9 * scale_of(rows);
  auto reduce = [](std::vector<double> v, const Dense& basis) {
    for (const auto& b : basis) {
      double c = dot(v, b);
      for (std::size_t i = 0; i < v.size(); ++i) v[i] -= c * b[i];
    }
    return v;
  };
  auto add = [](std::vector<double> v, Dense& to, double tol) {
    double norm = std::sqrt(dot(v, v));
    if (norm <= tol) return false;
    for (double& x : v) x /= norm;
    to.push_back(std::move(v));
    return true;
  };
  for (const auto& r : rows) add(reduce(r, range), range, tol);
  for (std::size_t i = 0; i < n && range.size() + ker.size() < n; ++i) {
    std::vector<double> e(n, 0.0);
    e[i] = 1;
    add(reduce(reduce(e, range), ker), ker, 1e-9);
  }
  return ker;
}

Dense restrict_to(const Dense& B, const Dense& Z) {
  const std::size_t n = B.size();
  Dense R(Z.size(), std::vector<double>(Z.size()));
  for (std::size_t p = 0; p < Z.size(); ++p)
    for (std::size_t q = 0; q < Z.size(); ++q) {
      double v = 0;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) v += Z[p][i] * B[i][j] * Z[q][j];
      R[p][q] = v;
    }
  return R;
}

std::optional<Dense> numeric(const std::vector<std::vector<GiNaC::ex>>& m, const GiNaC::exmap& values) {
  Dense d(m.size());
  for (std::size_t i = 0; i < m.size(); ++i)
    for (const GiNaC::ex& e : m[i]) {
      auto v = expr::evaluate(e, values);
      if (!v || !std::isfinite(*v)) return std::nullopt;
      d[i].push_back(*v);
    }
  return d;
}

GiNaC::numeric decimal(double v, int digits) {
  if (v == 0) return 0;
  const int e = static_cast<int>(std::floor(std::log10(std::abs(v)))) - digits + 1;
  const GiNaC::numeric m(static_cast<long>(std::llround(v / std::pow(10.0, e))));
  return e >= 0 ? m * GiNaC::numeric(10).power(e) : m / GiNaC::numeric(10).power(-e);
}

GiNaC::numeric exact(const GiNaC::numeric& v) { return v.is_rational() ? v : decimal(v.to_double(), 15); }

std::vector<std::vector<GiNaC::ex>> hessian(const GiNaC::ex& f, const std::vector<GiNaC::symbol>& x) {
  std::vector<std::vector<GiNaC::ex>> h(x.size(), std::vector<GiNaC::ex>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    GiNaC::ex fi = f.diff(x[i]);
    for (std::size_t j = i; j < x.size(); ++j) h[i][j] = h[j][i] = fi.diff(x[j]);
  }
  return h;
}

}  // namespace idapbc::control::detail
