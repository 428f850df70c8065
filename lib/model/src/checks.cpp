// Numeric helpers of the model checks: eigenvalues of small symmetric
// matrices (cyclic Jacobi rotations; Golub & Van Loan, sec. 8.5).
#include <algorithm>
#include <cmath>

#include "idapbc/model/model.hpp"

namespace idapbc::model {

std::vector<double> eigenvalues(const std::vector<std::vector<double>>& in) {
  std::vector<std::vector<double>> a = in;
  const std::size_t n = a.size();
  if (n == 0) return {};
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) off += a[i][j] * a[i][j];
    if (off < 1e-30) break;
    for (std::size_t p = 0; p < n; ++p) {
      for (std::size_t q = p + 1; q < n; ++q) {
        if (std::abs(a[p][q]) < 1e-300) continue;
        double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        double t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (std::size_t k = 0; k < n; ++k) {
          double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (std::size_t k = 0; k < n; ++k) {
          double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
    }
  }
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = a[i][i];
  std::sort(d.begin(), d.end());
  return d;
}

double min_eigenvalue(const std::vector<std::vector<double>>& a) {
  auto d = eigenvalues(a);
  return d.empty() ? 0 : d.front();
}

}  // namespace idapbc::model
