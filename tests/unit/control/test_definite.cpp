// Positive definiteness that rounding cannot fool (lib/control/src/definite.hpp): exact
// pivots for rational matrices, 60 digits with a margin otherwise, "undecided" when a pivot
// is zero up to rounding or an entry has no value.
#include <gtest/gtest.h>

#include "definite.hpp"

namespace idapbc::control::detail {
namespace {

using GiNaC::ex;
using Rows = std::vector<std::vector<ex>>;

Definiteness check(const Rows& m, const GiNaC::exmap& values = {}) { return positive_definite(m, values); }

TEST(Definite, RationalPositiveDefiniteIsExact) {
  auto d = check({{2, 1}, {1, 1}});
  EXPECT_EQ(d.verdict, Definite::positive);
  EXPECT_TRUE(d.exact);
}

TEST(Definite, IndefiniteIsNotPositive) {
  // [[1, 2], [2, -5]]: the constant M_d of the inertia wheel in issue 12.
  auto d = check({{1, 2}, {2, -5}});
  EXPECT_EQ(d.verdict, Definite::not_positive);
}

TEST(Definite, ExactlySingularIsNotPositive) {
  EXPECT_EQ(check({{1, 1}, {1, 1}}).verdict, Definite::not_positive);
  EXPECT_EQ(check({{0, 0}, {0, 1}}).verdict, Definite::not_positive);
}

TEST(Definite, TinyButPositivePivotIsProvedExactly) {
  // det = 10^-40: doubles would call this singular, exact pivots do not.
  ex eps = GiNaC::pow(10, -40);
  auto d = check({{1, 1}, {1, 1 + eps}});
  EXPECT_EQ(d.verdict, Definite::positive);
  EXPECT_TRUE(d.exact);
}

TEST(Definite, IrrationalEntriesUseSixtyDigits) {
  auto d = check({{GiNaC::sqrt(ex(2)), 1}, {1, GiNaC::sqrt(ex(3))}});
  EXPECT_EQ(d.verdict, Definite::positive);
  EXPECT_FALSE(d.exact);
  EXPECT_EQ(check({{-GiNaC::sqrt(ex(2)), 0}, {0, 1}}).verdict, Definite::not_positive);
}

TEST(Definite, SingularUpToRoundingIsUndecided) {
  // [[sqrt2, 1], [1, 1/sqrt2]] is singular; in floating point its last pivot is tiny.
  ex r = GiNaC::sqrt(ex(2));
  EXPECT_EQ(check({{r, 1}, {1, 1 / r}}).verdict, Definite::undecided);
}

TEST(Definite, ParametersTakeTheirValues) {
  GiNaC::symbol a("a");
  EXPECT_EQ(check({{a, 0}, {0, 1}}, {{a, ex(GiNaC::numeric(1, 10))}}).verdict, Definite::positive);
  EXPECT_EQ(check({{a, 0}, {0, 1}}, {{a, -1}}).verdict, Definite::not_positive);
  EXPECT_EQ(check({{a, 0}, {0, 1}}).verdict, Definite::undecided);  // a has no value
}

}  // namespace
}  // namespace idapbc::control::detail
