// PDE -> characteristic (Pfaffian) system, and the curl test.
#include "idapbc/pfaffian/pfaffian.hpp"

#include "idapbc/core/error.hpp"

namespace idapbc::pfaffian {

System characteristic_system(const matching::Pde& pde) {
  System s;
  s.differentials = pde.variables;
  s.differentials.push_back(pde.unknown);
  s.denominators = pde.coefficients;
  s.denominators.push_back(pde.rhs);
  return s;
}

Pfaffian derive_pfaffian(const matching::Matching& m) {
  Pfaffian out{m, {}};
  for (const auto& p : m.pdes) out.systems.push_back(characteristic_system(p));
  return out;
}

GiNaC::ex curl_test(const std::vector<GiNaC::ex>& X, const std::vector<GiNaC::symbol>& x) {
  IDAPBC_CHECK(X.size() == 3 && x.size() == 3, "curl_test needs three components");
  // curl X = (X3_y - X2_z, X1_z - X3_x, X2_x - X1_y)
  GiNaC::ex c0 = X[2].diff(x[1]) - X[1].diff(x[2]);
  GiNaC::ex c1 = X[0].diff(x[2]) - X[2].diff(x[0]);
  GiNaC::ex c2 = X[1].diff(x[0]) - X[0].diff(x[1]);
  return GiNaC::normal(X[0] * c0 + X[1] * c1 + X[2] * c2);
}

}  // namespace idapbc::pfaffian
