// Linear algebra over rational functions (see linear.hpp).
#include "idapbc/expr/linear.hpp"

#include <vector>

namespace idapbc::expr {

namespace {

// m = diag(1 / l_i) P with P polynomial: row i of m over the lcm l_i of its denominators.
// Non-rational parts (sin q, sqrt 2) stand as symbols (repl), one per distinct part, so that lcm
// and the exact division work on polynomials. False if a row cannot be cleared so.
bool cleared_rows(const GiNaC::matrix& m, GiNaC::exmap& repl, GiNaC::matrix& P, std::vector<GiNaC::ex>& lcms) {
  const unsigned n = m.rows(), c = m.cols();
  P = GiNaC::matrix(n, c);
  lcms.assign(n, 1);
  for (unsigned i = 0; i < n; ++i) {
    std::vector<GiNaC::ex> num(c), dd(c);
    GiNaC::ex l = 1;
    for (unsigned j = 0; j < c; ++j) {
      const GiNaC::ex nd = GiNaC::numer_denom(GiNaC::normal(m(i, j)).to_rational(repl));
      num[j] = nd.op(0);
      dd[j] = nd.op(1);
      if (!num[j].is_zero()) l = GiNaC::lcm(l, dd[j]);
    }
    for (unsigned j = 0; j < c; ++j) {
      GiNaC::ex q;
      if (num[j].is_zero()) P(i, j) = 0;
      else if (GiNaC::divide(l, dd[j], q)) P(i, j) = GiNaC::expand(num[j] * q);
      else return false;  // not expected: l is a multiple of every denominator
    }
    lcms[i] = l;
  }
  return true;
}

}  // namespace

GiNaC::ex determinant(const GiNaC::matrix& m) {
  const unsigned n = m.rows();
  if (n == 0 || m.cols() != n) return m.determinant();
  GiNaC::exmap repl;
  GiNaC::matrix P;
  std::vector<GiNaC::ex> lcms;
  if (!cleared_rows(m, repl, P, lcms)) return m.determinant();
  GiNaC::ex den = 1;
  for (const auto& l : lcms) den *= l;
  return GiNaC::normal(P.determinant() / den).subs(repl, GiNaC::subs_options::no_pattern);
}

GiNaC::matrix inverse(const GiNaC::matrix& m) {
  const unsigned n = m.rows();
  if (n == 0 || n > 4 || m.cols() != n) return m.inverse();
  GiNaC::exmap repl;
  GiNaC::matrix P;
  std::vector<GiNaC::ex> lcms;
  if (!cleared_rows(m, repl, P, lcms)) return m.inverse();
  const GiNaC::ex det = P.determinant();
  if (det.is_zero()) return m.inverse();  // singular: GiNaC's error, as before
  // m^-1 = P^-1 diag(l) = adj(P) diag(l) / det P, adj(P)(i, j) the cofactor of P(j, i).
  GiNaC::matrix out(n, n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) {
      GiNaC::ex cofactor = 1;
      if (n > 1) {
        GiNaC::matrix minor(n - 1, n - 1);
        for (unsigned r = 0, mr = 0; r < n; ++r) {
          if (r == j) continue;
          for (unsigned c = 0, mc = 0; c < n; ++c)
            if (c != i) minor(mr, mc++) = P(r, c);
          ++mr;
        }
        cofactor = ((i + j) % 2 == 0 ? 1 : -1) * minor.determinant();
      }
      out(i, j) = (cofactor * lcms[j] / det).subs(repl, GiNaC::subs_options::no_pattern);
    }
  return out;
}

}  // namespace idapbc::expr
