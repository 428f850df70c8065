// Undetermined coefficients and the invariant collector.
#include "helpers.hpp"
#include "idapbc/integrals/first_integrals.hpp"

using namespace idapbc;
using GiNaC::ex;

namespace {
GiNaC::symbol x("x"), y("y"), z("z"), t("t"), k("k");
integrals::Operator op(std::vector<ex> c) { return integrals::Operator{std::move(c)}; }
}  // namespace

TEST(Ansatz, RotationInvariantIsFound) {
  auto inv = integrals::ansatz_invariants({op({y, -x, 0})}, {x, y, z}, 2, Deadline());
  bool has_r2 = false;
  for (const auto& p : inv)
    if (expr::vanishes(p - (x * x + y * y)) || expr::vanishes(p + x * x + y * y)) has_r2 = true;
  EXPECT_TRUE(has_r2);
  for (const auto& p : inv) EXPECT_TRUE(expr::vanishes(y * p.diff(x) - x * p.diff(y))) << p;
}

TEST(Ansatz, TrigonometricAtoms) {
  // X = sin(t) d/dx - cos(t) d/dy + ... : x cos t + y sin t is an invariant of d/dt - y d/dx + x d/dy? use
  // X = cos(t) d/dx + sin(t) d/dy: invariant x sin t - y cos t, and t.
  auto inv = integrals::ansatz_invariants({op({GiNaC::cos(t), GiNaC::sin(t), 0})}, {x, y, t}, 2, Deadline());
  ASSERT_FALSE(inv.empty());
  for (const auto& p : inv)
    EXPECT_TRUE(expr::vanishes(GiNaC::cos(t) * p.diff(x) + GiNaC::sin(t) * p.diff(y))) << p;
}

TEST(Ansatz, ParticularWithParameters) {
  // k u_x + (x + y) u_y = x y has a polynomial solution for generic k.
  auto u = integrals::ansatz_particular({op({k, x + y})}, {x * y}, {x, y}, 3, Deadline());
  if (u) {
    EXPECT_TRUE(expr::vanishes(k * u->diff(x) + (x + y) * u->diff(y) - x * y)) << *u;
  }
  // u_x = x^2 at degree 3 must be found.
  auto v = integrals::ansatz_particular({op({1, 0})}, {x * x}, {x, y}, 3, Deadline());
  ASSERT_TRUE(v.has_value());
  EXPECT_TRUE(expr::vanishes(v->diff(x) - x * x));
}

TEST(Ansatz, InconsistentGivesNothing) {
  // u_x = 0 and u_x = 1 together have no solution.
  EXPECT_FALSE(integrals::ansatz_particular({op({1, 0}), op({1, 0})}, {0, 1}, {x, y}, 2, Deadline()));
}

TEST(ExpandTrig, SumsAndMultiples) {
  EXPECT_TRUE(expr::vanishes(expr::expand_trig(GiNaC::sin(x + y)) -
                             (GiNaC::sin(x) * GiNaC::cos(y) + GiNaC::cos(x) * GiNaC::sin(y))));
  ex e = expr::expand_trig(GiNaC::cos(2 * x));
  EXPECT_FALSE(e.has(GiNaC::cos(2 * x)));
  EXPECT_TRUE(expr::vanishes(e - GiNaC::cos(2 * x)));
}

TEST(FirstIntegrals, IndependentOnly) {
  // d/dx + d/dy on (x, y, z): two invariants, y - x and z; never three.
  auto inv = integrals::first_integrals({op({1, 1, 0})}, {x, y, z}, 2, Deadline());
  ASSERT_EQ(inv.size(), 2u);
  EXPECT_EQ(integrals::jacobian_rank({inv[0].value, inv[1].value}, {x, y, z}), 2u);
}

TEST(FirstIntegrals, ReductionToConstantCoefficients) {
  // X1 = d/dy, X2 = x d/dx + b x d/dy - (1 + x) d/dz (MEMS-like): one common invariant.
  GiNaC::symbol b("b");
  auto inv = integrals::first_integrals({op({0, 1, 0}), op({x, b * x, -(1 + x)})}, {x, y, z}, 1, Deadline());
  ASSERT_EQ(inv.size(), 1u);
  EXPECT_FALSE(inv[0].value.has(y));
}

TEST(FirstIntegrals, RanksOfFields) {
  EXPECT_EQ(integrals::field_rank({op({1, 0, 0}), op({0, 1, 0}), op({1, 1, 0})}, {x, y, z}), 2u);
  EXPECT_EQ(integrals::jacobian_rank({x + y, 2 * x + 2 * y}, {x, y}), 1u);
}

TEST(FirstIntegrals, ReductionClosesAPair) {
  // d/dx1 + x1^2 d/dx2 + x2 d/dx3: dx3/dx1 = x2 closes once x2 = c + x1^3/3. (Not linear:
  // d/dx1 + x1 d/dx2 + x2 d/dx3 is solved from its matrix first, test_linear.cpp.)
  GiNaC::symbol x1("x1"), x2("x2"), x3("x3");
  auto inv = integrals::first_integrals({op({1, x1 * x1, x2})}, {x1, x2, x3}, 2, Deadline());
  ASSERT_EQ(inv.size(), 2u);
  bool reduced = false;
  for (const auto& i : inv) reduced = reduced || i.method.find("reduction") == 0;
  EXPECT_TRUE(reduced);
  for (const auto& i : inv)
    EXPECT_TRUE(expr::vanishes(i.value.diff(x1) + x1 * x1 * i.value.diff(x2) + x2 * i.value.diff(x3)));
}

TEST(Ansatz, ParticularWithLogarithmsOfTheDenominators) {
  // (x + 1) u_x + y u_y = 1 + y: u = log(x + 1) + y, whose log is none of the equation's
  // atoms (and no polynomial solves it: the constant term of (x + 1) u_x + y u_y is u_x(0)).
  const std::vector<integrals::Operator> ops{op({x + 1, y})};
  const std::vector<ex> rhs{1 + y};
  EXPECT_FALSE(integrals::ansatz_particular(ops, rhs, {x, y}, 2, Deadline()).has_value());
  const auto logs = integrals::log_atoms(ops, rhs, {x, y});
  ASSERT_EQ(logs.size(), 1u);
  auto u = integrals::ansatz_particular(ops, rhs, {x, y}, 2, Deadline(), true, logs);
  ASSERT_TRUE(u.has_value());
  EXPECT_TRUE(expr::vanishes((x + 1) * u->diff(x) + y * u->diff(y) - 1 - y)) << *u;
}

TEST(Ansatz, ExponentialsOfOneVariableShareAnAtom) {
  // (6 exp(3 y) + 6) u_x - 3 u_y = 3 y exp(x/2 + 4 y) - 3 exp(x/2 + y): u = y exp(x/2 + y)
  // needs exp(x/2 + 4 y) = exp(x/2) exp(y)^4 (property test, seed 1, problem 824).
  GiNaC::symbol x("x"), y("y");
  const std::vector<GiNaC::symbol> xy{x, y};
  const std::vector<integrals::Operator> ops{{{6 * GiNaC::exp(3 * y) + 6, -3}}};
  const ex rhs = 3 * y * GiNaC::exp(x / 2 + 4 * y) - 3 * GiNaC::exp(x / 2 + y);
  auto u = integrals::ansatz_particular(ops, {rhs}, xy, 3, Deadline());
  ASSERT_TRUE(u);
  EXPECT_TRUE(expr::vanishes(integrals::apply(ops[0], *u, xy) - rhs)) << *u;
}

TEST(Ansatz, ReciprocalsOfTheDenominators) {
  // A rational particular solution u = 2 x1 + 2 x1/x3 (property test, seed 1, problem 5).
  GiNaC::symbol x1("x1"), x2("x2"), x3("x3");
  const std::vector<GiNaC::symbol> xs{x1, x2, x3};
  const std::vector<integrals::Operator> ops{
      {{-x1 * x2 - 2 * x1 * x3, -x2 * x2 - x2 * x3, -2 * x2 * x3 - 2 * x3 * x3}}};
  const ex rhs = (-2 * x1 * x2 * x3 + 2 * x1 * x2 - 4 * x1 * x3 * x3) / x3;
  const auto recips = integrals::denominator_factors(ops, {rhs}, xs, 1);
  ASSERT_EQ(recips.size(), 1u);
  EXPECT_TRUE(expr::vanishes(recips[0] - x3)) << recips[0];  // in all three denominators
  EXPECT_FALSE(integrals::ansatz_particular(ops, {rhs}, xs, 2, Deadline()));  // no polynomial one
  auto u = integrals::ansatz_particular(ops, {rhs}, xs, 2, Deadline(), true, {}, recips);
  ASSERT_TRUE(u);
  EXPECT_TRUE(expr::vanishes(integrals::apply(ops[0], *u, xs) - rhs)) << *u;
}

TEST(FirstIntegrals, TimeLimitCarriesWhatWasFound) {
  // The limit reached at once: an InvariantsTimedOut (a Timeout), with nothing found yet.
  GiNaC::symbol x1("x1"), x2("x2"), x3("x3");
  try {
    integrals::first_integrals({op({1, x1 * x1, x2})}, {x1, x2, x3}, 2, Deadline::passed());
    FAIL() << "no time limit reached";
  } catch (const integrals::InvariantsTimedOut& t) {
    EXPECT_TRUE(t.found.empty());
  }
  bool as_timeout = false;
  try {
    integrals::first_integrals({op({1, x1 * x1, x2})}, {x1, x2, x3}, 2, Deadline::passed());
  } catch (const Timeout&) {
    as_timeout = true;
  }
  EXPECT_TRUE(as_timeout);
}
