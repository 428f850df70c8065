// Invariants of linear fields from the structure of A (linear.hpp), and through the collector.
#include "helpers.hpp"
#include "idapbc/integrals/first_integrals.hpp"
#include "idapbc/integrals/linear.hpp"
#include "idapbc/expr/zero_rows.hpp"

#include <chrono>

using namespace idapbc;
using GiNaC::ex;
using GiNaC::symbol;

namespace {

std::vector<symbol> vars(std::size_t n) {
  std::vector<symbol> x;
  for (std::size_t i = 1; i <= n; ++i) x.emplace_back("x" + std::to_string(i));
  return x;
}

integrals::Operator op(std::vector<ex> c) { return integrals::Operator{std::move(c)}; }

// Every candidate is an invariant (by substitution, symbolically) and `want` of them are
// functionally independent.
void expect_complete(const std::optional<std::vector<integrals::LinearInvariant>>& inv, const integrals::Operator& X,
                     const std::vector<symbol>& x, std::size_t want) {
  ASSERT_TRUE(inv.has_value());
  std::vector<ex> values;
  for (const auto& r : *inv) {
    EXPECT_TRUE(expr::symbolically_zero(integrals::apply(X, r.value, x))) << r.value << " (" << r.method << ")";
    bool depends = false;
    for (const auto& v : x) depends = depends || r.value.has(v);
    if (depends) values.push_back(r.value);
  }
  EXPECT_EQ(integrals::jacobian_rank(values, x), want);
}

}  // namespace

TEST(Linear, NilpotentChainAllInvariantsPolynomial) {
  // sum_i x_{i+1} d/dx_i: one Jordan block of size n; n - 1 polynomial invariants.
  for (std::size_t n : {2u, 3u, 6u, 9u}) {
    auto x = vars(n);
    std::vector<ex> c;
    for (std::size_t i = 0; i + 1 < n; ++i) c.push_back(x[i + 1]);
    c.push_back(0);
    auto inv = integrals::linear_invariants(op(c), x, Deadline());
    expect_complete(inv, op(c), x, n - 1);
    for (const auto& r : *inv)
      for (const auto& v : x) EXPECT_TRUE(r.value.is_polynomial(v)) << r.value;
  }
}

TEST(Linear, ChainOfSixteenIsFastThroughTheCollector) {
  const std::size_t n = 16;
  auto x = vars(n);
  std::vector<ex> c;
  for (std::size_t i = 0; i + 1 < n; ++i) c.push_back(x[i + 1]);
  c.push_back(0);
  const auto t0 = std::chrono::steady_clock::now();
  auto inv = integrals::first_integrals({op(c)}, x, n - 1, Deadline(30));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(inv.size(), n - 1);
  EXPECT_LT(s, 10.0);  // generous: a regression to the ansatz takes minutes
}

TEST(Linear, DefectiveRealEigenvalue) {
  // A = [[2, 1, 0], [0, 2, 0], [0, 0, -1]]: a Jordan block of 2 and a simple eigenvalue.
  auto x = vars(3);
  auto X = op({2 * x[0] + x[1], 2 * x[1], -x[2]});
  expect_complete(integrals::linear_invariants(X, x, Deadline()), X, x, 2);
}

TEST(Linear, RatiosOfPowers) {
  auto x = vars(3);
  auto X = op({x[0], 2 * x[1], -3 * x[2]});
  auto inv = integrals::linear_invariants(X, x, Deadline());
  expect_complete(inv, X, x, 2);
  for (const auto& r : *inv) EXPECT_FALSE(r.value.has(GiNaC::log(GiNaC::wild()))) << r.value;
}

TEST(Linear, ComplexPairsRotationsAndSpiral) {
  auto x = vars(4);
  auto rot = op({x[1], -x[0], 2 * x[3], -2 * x[2]});  // two rotations, frequencies 1 and 2
  expect_complete(integrals::linear_invariants(rot, x, Deadline()), rot, x, 3);
  auto spiral = op({-x[0] + x[1], -x[0] - x[1], x[2], 0});  // eigenvalues -1 +- i, 1, 0
  expect_complete(integrals::linear_invariants(spiral, x, Deadline()), spiral, x, 3);
}

TEST(Linear, AffineField) {
  auto x = vars(3);
  auto X = op({1, x[0] + 2, x[1] - x[2]});
  expect_complete(integrals::linear_invariants(X, x, Deadline()), X, x, 2);
  auto constant = op({1, 2, 3});
  expect_complete(integrals::linear_invariants(constant, x, Deadline()), constant, x, 2);
}

TEST(Linear, ParameterInEigenvectorsOnly) {
  symbol a("a");
  auto x = vars(2);
  auto X = op({x[0] + a * x[1], 2 * x[1]});  // eigenvalues 1, 2 whatever a is
  expect_complete(integrals::linear_invariants(X, x, Deadline()), X, x, 1);
}

TEST(Linear, StructureDependingOnAParameterIsNotDecided) {
  symbol a("a");
  auto x = vars(2);
  // Eigenvalues a and 1: equal (a Jordan block or not) when a = 1.
  EXPECT_FALSE(integrals::linear_invariants(op({a * x[0], x[1]}), x, Deadline()).has_value());
  // [[0, a], [0, 0]]: a Jordan block when a != 0, zero when a = 0.
  EXPECT_FALSE(integrals::linear_invariants(op({a * x[1], 0}), x, Deadline()).has_value());
  // x'' = -w x: a rotation or a saddle by the sign of w.
  EXPECT_FALSE(integrals::linear_invariants(op({x[1], -a * x[0]}), x, Deadline()).has_value());
}

TEST(Linear, NotLinearOrNotRational) {
  auto x = vars(2);
  EXPECT_FALSE(integrals::linear_invariants(op({x[1] * x[1], x[0]}), x, Deadline()).has_value());
  EXPECT_FALSE(integrals::linear_invariants(op({GiNaC::sin(x[1]), x[0]}), x, Deadline()).has_value());
  EXPECT_FALSE(integrals::linear_invariants(op({x[0] * x[1], 1}), x, Deadline()).has_value());
  // Eigenvalues +- sqrt(2): irrational, not handled here.
  EXPECT_FALSE(integrals::linear_invariants(op({x[1], 2 * x[0]}), x, Deadline()).has_value());
  // The zero field.
  EXPECT_FALSE(integrals::linear_invariants(op({0, 0}), x, Deadline()).has_value());
}

TEST(Linear, CheckerCanFail) {
  // The completeness check above must reject a planted wrong candidate.
  auto x = vars(2);
  auto X = op({x[1], 0});
  std::vector<integrals::LinearInvariant> wrong = {{x[0], "planted"}};
  EXPECT_FALSE(expr::symbolically_zero(integrals::apply(X, wrong[0].value, x)));
}
