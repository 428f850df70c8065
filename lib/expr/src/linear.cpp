// Linear algebra over rational functions (see linear.hpp).
#include "idapbc/expr/linear.hpp"

#include <vector>

namespace idapbc::expr {

GiNaC::ex determinant(const GiNaC::matrix& m) {
  const unsigned n = m.rows();
  if (n == 0 || m.cols() != n) return m.determinant();
  // Non-rational parts (sin q, sqrt 2) stand as symbols, one per distinct part, so that lcm
  // and the exact division work on polynomials.
  GiNaC::exmap repl;
  GiNaC::matrix P(n, n);
  GiNaC::ex den = 1;
  for (unsigned i = 0; i < n; ++i) {
    std::vector<GiNaC::ex> num(n), dd(n);
    GiNaC::ex l = 1;
    for (unsigned j = 0; j < n; ++j) {
      const GiNaC::ex nd = GiNaC::numer_denom(GiNaC::normal(m(i, j)).to_rational(repl));
      num[j] = nd.op(0);
      dd[j] = nd.op(1);
      if (!num[j].is_zero()) l = GiNaC::lcm(l, dd[j]);
    }
    for (unsigned j = 0; j < n; ++j) {
      GiNaC::ex q;
      if (num[j].is_zero()) {
        P(i, j) = 0;
      } else if (GiNaC::divide(l, dd[j], q)) {
        P(i, j) = GiNaC::expand(num[j] * q);
      } else {
        return m.determinant();  // not expected: l is a multiple of every denominator
      }
    }
    den *= l;
  }
  return GiNaC::normal(P.determinant() / den).subs(repl, GiNaC::subs_options::no_pattern);
}

}  // namespace idapbc::expr
