// Two-variable ODE classes: each yields a checked first integral.
#include "helpers.hpp"
#include "idapbc/integrals/ode.hpp"

using namespace idapbc;
using GiNaC::ex;

namespace {
GiNaC::symbol x("x"), y("y"), c("c");

void expect_integral(const ex& Px, const ex& Py, const std::string& method) {
  auto r = integrals::ode_first_integral(Px, Py, x, y);
  ASSERT_TRUE(r.has_value()) << "dy/dx = (" << Py << ")/(" << Px << ")";
  EXPECT_EQ(r->method, method);
  EXPECT_TRUE(expr::vanishes(Px * r->value.diff(x) + Py * r->value.diff(y))) << r->value;
}
}  // namespace

TEST(Ode, Separable) { expect_integral(x, -y, "separable"); }
TEST(Ode, SeparableWithFunctions) { expect_integral(GiNaC::cos(y), x * GiNaC::sin(x), "separable"); }
TEST(Ode, Linear) { expect_integral(ex(1), c * y + x, "linear"); }
TEST(Ode, LinearInX) { expect_integral(x + y * y, ex(1), "linear"); }
TEST(Ode, Bernoulli) {
  // y' = y + x y^3: no integrating factor of one variable, not homogeneous.
  expect_integral(ex(1), y + x * GiNaC::pow(y, 3), "Bernoulli");
  // y' = y/x + y^(1/2) (n = 1/2).
  expect_integral(x, y + x * x * GiNaC::sqrt(y), "Bernoulli");
}
TEST(Ode, BernoulliInX) { expect_integral(x + x * x * x * y, ex(1), "Bernoulli"); }
TEST(Ode, Exact) {
  // (2xy + 1) dy + y^2 dx... Px dy - Py dx = 0 with M = -Py = y^2 + 2x, N = Px = 2xy + 1
  expect_integral(2 * x * y + 1, -(y * y + 2 * x), "exact");
}
TEST(Ode, IntegratingFactorOfOneVariable) {
  // (3 x y + y^2) dx + (x^2 + x y) dy = 0 has mu = x (and is no Bernoulli equation).
  expect_integral(x * x + x * y, -(3 * x * y + y * y), "integrating factor");
}
TEST(Ode, BernoulliBeforeIntegratingFactor) {
  // y dx + (x^2 y - x) dy = 0 (mu = 1/x^2) is x' = x/y - x^2, Bernoulli in x.
  expect_integral(x * x * y - x, -y, "Bernoulli");
}
TEST(Ode, Homogeneous) { expect_integral(x - y, x + y, "homogeneous"); }
TEST(Ode, ZeroCoefficient) {
  auto r = integrals::ode_first_integral(x, 0, x, y);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->value, y);
}
TEST(Ode, RiccatiWithAPowerSolution) {
  // y' = 2/x^2 - y^2 has y = 2/x (and y = -1/x).
  expect_integral(ex(1), 2 / (x * x) - y * y, "Riccati");
}
TEST(Ode, NotFoundIsNotAGuess) {
  // Riccati with no elementary integral (no particular solution k x^m).
  EXPECT_FALSE(integrals::ode_first_integral(1, x * x + y * y, x, y).has_value());
}
