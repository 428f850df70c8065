// Linear algebra over rational functions (linear.hpp): the determinant with the rows cleared
// of their denominators equals GiNaC's, checked by subtraction, on matrices with fractions,
// roots and trigonometric entries, singular ones included; the inverse times the matrix is the
// identity, and a singular matrix gets GiNaC's error.
#include <gtest/gtest.h>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/linear.hpp"

namespace idapbc {
namespace {

GiNaC::matrix of(const std::vector<std::vector<GiNaC::ex>>& rows) {
  GiNaC::matrix m(static_cast<unsigned>(rows.size()), static_cast<unsigned>(rows.front().size()));
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) m(i, j) = rows[i][j];
  return m;
}

// Nonsingular matrices with fractions, a root, exponential and trigonometric entries.
std::vector<GiNaC::matrix> nonsingular() {
  const GiNaC::symbol x("x"), y("y"), c("c");
  const GiNaC::ex s = GiNaC::sqrt(2 * x + 1);
  return {
      of({{1 / (x + 1), y / (x - c)}, {s, x * y / (y + 1)}}),
      of({{GiNaC::numeric(117, 10), x * GiNaC::pow(GiNaC::cos(y), 3) / (5 * c)},
          {x * GiNaC::pow(GiNaC::cos(y), 3) / (5 * c), GiNaC::pow(GiNaC::cos(y), 4) * x}}),
      of({{GiNaC::sin(x) / (1 + c), GiNaC::cos(x), 0},
          {1 / s, x / (y + 1), c},
          {GiNaC::exp(x), 1 / (x * x + 1), GiNaC::sin(x) * GiNaC::cos(x) / (y - 2)}}),
      of({{x / (y + 1), 3, 1 / (c + 1), 0},
          {0, y, 0, 1 / x},
          {1 / (x + 1), 0, c * s, 2},
          {5, 1 / (y - x), 0, x}}),
  };
}

TEST(LinearAlgebra, DeterminantEqualsGinacs) {
  for (const auto& m : nonsingular()) {
    const GiNaC::ex d = expr::determinant(m);
    EXPECT_TRUE(expr::vanishes(d - m.determinant())) << d;
    EXPECT_FALSE(expr::vanishes(d));
  }
}

TEST(LinearAlgebra, SingularAndTrivialMatrices) {
  GiNaC::symbol x("x"), y("y");
  // Row 2 = row 1 times (x + 1)/y: the determinant is 0, exactly.
  const GiNaC::matrix m = of({{1 / (x + 1), y / (x - 1)}, {1 / y, (x + 1) / (x - 1)}});
  EXPECT_TRUE(expr::determinant(m).is_zero()) << expr::determinant(m);
  EXPECT_TRUE(expr::vanishes(expr::determinant(of({{x / y}})) - x / y));
  EXPECT_TRUE(expr::determinant(of({{0, 0}, {x, 1 / y}})).is_zero());
}


TEST(LinearAlgebra, InverseTimesTheMatrixIsTheIdentity) {
  GiNaC::symbol x("x"), y("y");
  std::vector<GiNaC::matrix> cases = nonsingular();
  cases.push_back(of({{x / y}}));
  for (const auto& m : cases) {
    const GiNaC::matrix inv = expr::inverse(m), one = inv.mul(m);
    for (unsigned i = 0; i < m.rows(); ++i)
      for (unsigned j = 0; j < m.cols(); ++j) EXPECT_TRUE(expr::vanishes(one(i, j) - (i == j ? 1 : 0))) << inv;
  }
  const GiNaC::matrix singular = of({{1 / (x + 1), y / (x - 1)}, {1 / y, (x + 1) / (x - 1)}});
  EXPECT_THROW(expr::inverse(singular), std::runtime_error);
}

}  // namespace
}  // namespace idapbc
