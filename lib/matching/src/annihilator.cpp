// Symbolic left annihilator of a full-column-rank matrix (see matching.hpp).
#include <algorithm>
#include "idapbc/expr/algebra.hpp"
#include "idapbc/matching/matching.hpp"

namespace idapbc::matching {

GiNaC::matrix left_annihilator(const GiNaC::matrix& g) {
  const unsigned n = g.rows(), m = g.cols();
  // Rows of g^T; its null space is the left null space of g.
  std::vector<std::vector<GiNaC::ex>> a(m, std::vector<GiNaC::ex>(n));
  for (unsigned i = 0; i < m; ++i)
    for (unsigned j = 0; j < n; ++j) a[i][j] = GiNaC::normal(g(j, i));
  std::vector<unsigned> pivots;
  unsigned r = 0;
  for (unsigned c = 0; c < n && r < m; ++c) {
    int best = -1;
    for (unsigned k = r; k < m; ++k) {
      if (expr::vanishes(a[k][c])) continue;
      if (best < 0 || (GiNaC::is_a<GiNaC::numeric>(a[k][c]) &&
                       !GiNaC::is_a<GiNaC::numeric>(a[best][c])))
        best = static_cast<int>(k);
    }
    if (best < 0) continue;
    std::swap(a[r], a[best]);
    const GiNaC::ex piv = a[r][c];
    for (unsigned j = 0; j < n; ++j) a[r][j] = GiNaC::normal(a[r][j] / piv);
    for (unsigned k = 0; k < m; ++k) {
      if (k == r) continue;
      const GiNaC::ex f = a[k][c];
      if (f.is_zero()) continue;
      for (unsigned j = 0; j < n; ++j) a[k][j] = GiNaC::normal(a[k][j] - f * a[r][j]);
    }
    pivots.push_back(c);
    ++r;
  }
  std::vector<std::vector<GiNaC::ex>> rows;
  for (unsigned f = 0; f < n; ++f) {
    if (std::find(pivots.begin(), pivots.end(), f) != pivots.end()) continue;
    std::vector<GiNaC::ex> v(n, 0);
    v[f] = 1;
    for (std::size_t i = 0; i < pivots.size(); ++i) v[pivots[i]] = -a[i][f];
    expr::clean_row(v);
    // sin^2 + cos^2 = 1 where it shortens an entry (-eps (sin^2 q + cos^2 q) is -eps): every
    // matching equation is a combination of these rows.
    for (auto& e : v) e = expr::pythagorean_reduced(e);
    rows.push_back(v);
  }
  GiNaC::matrix out(static_cast<unsigned>(rows.size()), n);
  for (unsigned i = 0; i < rows.size(); ++i)
    for (unsigned j = 0; j < n; ++j) out(i, j) = rows[i][j];
  return out;
}

}  // namespace idapbc::matching
