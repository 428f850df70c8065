// Quadrature: each rule, and refusal instead of a wrong answer.
#include "helpers.hpp"
#include "idapbc/integrals/quadrature.hpp"

using namespace idapbc;
using GiNaC::ex;

namespace {
GiNaC::symbol x("x"), a("a"), b("b");

// The antiderivative exists and differentiates back.
void expect_integrates(const ex& f) {
  auto F = integrals::integrate(f, x);
  ASSERT_TRUE(F.has_value()) << "cannot integrate " << f;
  EXPECT_TRUE(expr::vanishes(F->diff(x) - f)) << f << " -> " << *F;
}
}  // namespace

TEST(Quadrature, Polynomials) {
  expect_integrates(3 * x * x - 2 * x + 1);
  expect_integrates(a * GiNaC::pow(x, 5));
  expect_integrates(ex(7));
}

TEST(Quadrature, PowersOfLinearForms) {
  expect_integrates(1 / x);
  expect_integrates(GiNaC::pow(a * x + b, 3));
  expect_integrates(1 / (2 * x + 1));
  expect_integrates(GiNaC::pow(x + 1, GiNaC::numeric(-1, 2)));
}

TEST(Quadrature, ElementaryFunctions) {
  expect_integrates(GiNaC::exp(a * x + b));
  expect_integrates(GiNaC::sin(2 * x));
  expect_integrates(GiNaC::cos(x + a));
  expect_integrates(GiNaC::tan(x));
  expect_integrates(GiNaC::log(x));
  expect_integrates(1 / GiNaC::cos(x));
}

TEST(Quadrature, ByParts) {
  expect_integrates(x * GiNaC::exp(-a * x));
  expect_integrates((x * x + 1) * GiNaC::sin(x));
  expect_integrates(GiNaC::pow(x, 3) * GiNaC::cos(2 * x));
}

TEST(Quadrature, RationalFunctions) {
  expect_integrates((x + a) / x);
  expect_integrates(1 / (x * x - 1));
  expect_integrates(1 / (x * x + 1));
  expect_integrates((2 * x + 3) / (x * x + 2 * x + 5));
  expect_integrates(1 / GiNaC::pow(x - 1, 2));
  expect_integrates(x * x * x / (x + 1));
}

// Partial fractions whose denominator has a symbolic leading coefficient (GiNaC's quo/rem
// give up on these; found by the property test under LeakSanitizer).
TEST(Quadrature, RationalFunctionsWithParameters) {
  expect_integrates(GiNaC::pow(x, 3) / GiNaC::pow(1 + a * x, 3));
  expect_integrates(x / (a * x * x + b));
  expect_integrates((x * x + 1) / (a * x + b));
}

// A quotient by an exponential, as normal forms write it (found by the property test: the
// expanded terms carried exp(a)^-1).
TEST(Quadrature, QuotientsByExponentials) {
  const ex e = GiNaC::exp(3 * x / 2);
  expect_integrates((-4 * e * (a - x) - 3) / (2 * e));
  expect_integrates((x * GiNaC::exp(x) + 1) / GiNaC::exp(2 * x));
}

// Symbolic exponents: powers of x merged, exp(k log x) = x^k.
TEST(Quadrature, SymbolicExponents) {
  expect_integrates(GiNaC::pow(x, 2) * GiNaC::pow(x, -a));
  expect_integrates(GiNaC::pow(x, 2) / GiNaC::pow(x, a));
  expect_integrates(GiNaC::exp(-a * GiNaC::log(x)) * x);
}

TEST(Quadrature, Substitution) {
  expect_integrates(2 * x * GiNaC::exp(x * x));
  expect_integrates(GiNaC::cos(x) / GiNaC::sin(x));
  expect_integrates(x / (x * x + a));
  expect_integrates(GiNaC::sin(x) * GiNaC::pow(GiNaC::cos(x), 3));
}

TEST(Quadrature, SaysSoWhenItCannot) {
  EXPECT_FALSE(integrals::integrate(GiNaC::exp(x * x), x).has_value());
  EXPECT_FALSE(integrals::integrate(GiNaC::log(GiNaC::cos(x)), x).has_value());
  EXPECT_FALSE(integrals::integrate(GiNaC::sin(x) / x, x).has_value());
}
