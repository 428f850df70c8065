// Multiplier combinations: exact forms, the staged method for integrable ones, refusal of
// non-integrable ones, and invariants a polynomial ansatz cannot find.
#include "helpers.hpp"
#include "idapbc/integrals/multipliers.hpp"

using namespace idapbc;
using GiNaC::ex;

namespace {
GiNaC::symbol x("x"), y("y"), z("z"), a("a"), b("b"), c("c");
const std::vector<GiNaC::symbol> xyz{x, y, z};

// grad phi is parallel to lambda (phi is a first integral of lambda . dx = 0).
void expect_parallel(const ex& phi, const std::vector<ex>& l) {
  const std::vector<ex> g{phi.diff(x), phi.diff(y), phi.diff(z)};
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_TRUE(expr::vanishes(l[i] * g[(i + 1) % 3] - l[(i + 1) % 3] * g[i])) << phi;
}

ex apply(const std::vector<ex>& P, const ex& phi) {
  return P[0] * phi.diff(x) + P[1] * phi.diff(y) + P[2] * phi.diff(z);
}
}  // namespace

TEST(Pfaffian, ExactFormHasAPotential) {
  const std::vector<ex> l{2 * x * y, x * x, ex(1)};
  auto r = integrals::integrate_pfaffian(l, xyz);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->method, "exact");
  EXPECT_TRUE(expr::vanishes(r->value - x * x * y - z)) << r->value;
}

TEST(Pfaffian, IntegrableFormByTheStagedMethod) {
  // (y - z) dx - (x - z) dy + (x - y) dz = (y - z)^2 d((x - z)/(y - z)): curl test 0, not exact.
  const std::vector<ex> l{y - z, -(x - z), x - y};
  auto r = integrals::integrate_pfaffian(l, xyz);
  ASSERT_TRUE(r);
  EXPECT_NE(r->method.find("staged"), std::string::npos) << r->method;
  expect_parallel(r->value, l);
}

TEST(Pfaffian, IntegrableFormWithParameters) {
  // a y z dx + b x z dy + c x y dz = x y z d(a log x + b log y + c log z).
  const std::vector<ex> l{a * y * z, b * x * z, c * x * y};
  auto r = integrals::integrate_pfaffian(l, xyz);
  ASSERT_TRUE(r);
  expect_parallel(r->value, l);
}

TEST(Pfaffian, NonIntegrableFormIsRefused) {
  // y dx + dz: X . curl X = -y != 0, no integrating factor exists.
  EXPECT_FALSE(integrals::integrate_pfaffian({y, ex(0), ex(1)}, xyz));
  EXPECT_FALSE(integrals::integrate_pfaffian({z, x, y}, xyz));
}

TEST(Multipliers, LogarithmicInvariantWithSymbolicExponents) {
  // grad(a log x + b log y + c log z) x grad(x + y + z), cleared: no pair closes and the
  // invariant x^a y^b z^c is no polynomial for symbolic a, b, c.
  const std::vector<ex> P{x * (b * z - c * y), y * (c * x - a * z), z * (a * y - b * x)};
  auto rs = integrals::multiplier_invariants({P}, xyz, Deadline());
  ASSERT_FALSE(rs.empty());
  bool has_log = false;
  for (const auto& r : rs) {
    EXPECT_TRUE(expr::vanishes(apply(P, r.value))) << r.value;
    has_log = has_log || r.value.has(GiNaC::log(GiNaC::wild()));
    ex s = 0;
    for (std::size_t i = 0; i < 3; ++i) s += r.multipliers[i] * P[i];
    EXPECT_TRUE(expr::vanishes(s));
  }
  EXPECT_TRUE(has_log);
}

TEST(Multipliers, LinearMultipliersOfAnIntegrableForm) {
  // X = (x, y, z): (y - z, z - x, x - y) . X = 0 and that form is integrable.
  const std::vector<ex> P{x, y, z};
  auto rs = integrals::multiplier_invariants({P}, xyz, Deadline());
  ASSERT_FALSE(rs.empty());
  for (const auto& r : rs) EXPECT_TRUE(expr::vanishes(apply(P, r.value))) << r.value;
}

TEST(Multipliers, IntegrableMemberOfAPencil) {
  // (x^2 - y z, y^2 - z x, z^2 - x y): the linear multipliers with sum lambda_i P_i = 0 are
  // (y - z, z - x, x - y) (integrable) and grad(x y + y z + z x) (exact); a basis of their
  // span mixes them, and only the right member of the pencil passes the curl test.
  const std::vector<ex> P{x * x - y * z, y * y - z * x, z * z - x * y};
  auto rs = integrals::multiplier_invariants({P}, xyz, Deadline());
  ASSERT_FALSE(rs.empty());
  for (const auto& r : rs) {
    EXPECT_TRUE(expr::vanishes(apply(P, r.value))) << r.value;
    EXPECT_NE(r.method.find("staged"), std::string::npos) << r.method;
  }
}

TEST(Multipliers, NonRationalFieldsAreLeftToOtherMethods) {
  EXPECT_TRUE(integrals::multiplier_invariants({{GiNaC::sin(x), ex(1), ex(0)}}, xyz, Deadline()).empty());
}
