// Zero tests, row cleaning and TeX names.
#include "helpers.hpp"
#include "idapbc/expr/tex_name.hpp"

using namespace idapbc;

TEST(Vanishes, SymbolicAndTrig) {
  GiNaC::symbol x("x"), y("y");
  EXPECT_TRUE(expr::vanishes((x + y) * (x + y) - x * x - 2 * x * y - y * y));
  EXPECT_TRUE(expr::vanishes(GiNaC::pow(GiNaC::sin(x), 2) + GiNaC::pow(GiNaC::cos(x), 2) - 1));
  EXPECT_TRUE(expr::vanishes(GiNaC::sin(x + y) - GiNaC::sin(x) * GiNaC::cos(y) - GiNaC::cos(x) * GiNaC::sin(y)));
  EXPECT_FALSE(expr::vanishes(GiNaC::sin(x) - x));
  EXPECT_FALSE(expr::vanishes(x - y));
  EXPECT_TRUE(expr::vanishes(GiNaC::sqrt(x * x) * GiNaC::sqrt(x * x) - x * x));
}

TEST(CleanRow, ClearsDenominatorsAndCommonFactors) {
  GiNaC::symbol x("x"), y("y"), k("k");
  std::vector<GiNaC::ex> row = {-1 / (k * x), -y / (k * x), 2 / k};
  expr::clean_row(row);
  // proportional to the original, polynomial, no common factor, leading sign +
  EXPECT_EQUIV(row[0], 1);
  EXPECT_EQUIV(row[1], y);
  EXPECT_EQUIV(row[2], -2 * x);
}

TEST(CleanRow, KeepsTrigAndRadicals) {
  GiNaC::symbol x("x"), y("y");
  GiNaC::ex l = GiNaC::sqrt(x * x + y * y);
  std::vector<GiNaC::ex> row = {x / l, y / l, GiNaC::sin(x) / l};
  expr::clean_row(row);
  EXPECT_EQUIV(row[0], x);
  EXPECT_EQUIV(row[1], y);
  EXPECT_EQUIV(row[2], GiNaC::sin(x));
}

TEST(CleanRow, ZeroRowStaysZero) {
  std::vector<GiNaC::ex> row = {0, 0, 0};
  expr::clean_row(row);
  for (auto& e : row) EXPECT_TRUE(e.is_zero());
}

TEST(DivideIn, ParametersInTheLeadingCoefficient) {
  GiNaC::symbol x("x"), c("c"), d("d");
  const GiNaC::ex a = GiNaC::pow(x, 3) + d * x, b = GiNaC::pow(1 + c * x, 2);
  const auto [q, r] = expr::divide_in(a, b, x);
  EXPECT_TRUE(expr::vanishes(q * b + r - a));
  EXPECT_LT(r.degree(x), 2);
  EXPECT_GE(q.degree(x), 1);
  EXPECT_FALSE(GiNaC::is_a<GiNaC::fail>(q) || GiNaC::is_a<GiNaC::fail>(r));
  // Exact division leaves no remainder; a lower degree leaves the dividend.
  EXPECT_TRUE(expr::divide_in((x + c) * (x - d), x + c, x).second.is_zero());
  EXPECT_TRUE(expr::vanishes(expr::divide_in(d, x + c, x).second - d));
  EXPECT_THROW(expr::divide_in(x, 0, x), std::invalid_argument);
  EXPECT_THROW(expr::divide_in(1 / x, x + 1, x), std::invalid_argument);
}

TEST(MergePowers, SymbolicExponentsCancel) {
  GiNaC::symbol x("x"), y("y"), n("n");
  const GiNaC::ex e = GiNaC::pow(x, 3 - n) * GiNaC::pow(x, n) * y / GiNaC::pow(x, 2);
  EXPECT_TRUE((expr::merge_powers(e) - x * y).is_zero()) << expr::merge_powers(e);
  EXPECT_TRUE((expr::merge_powers(GiNaC::pow(GiNaC::pow(x, n), -2) * GiNaC::pow(x, 2 * n)) - 1).is_zero());
  // A non-integer outer exponent is left alone: (x^2)^(1/2) is |x|, not x.
  EXPECT_FALSE((expr::merge_powers(GiNaC::sqrt(GiNaC::pow(x, 2 * n))) - GiNaC::pow(x, n)).is_zero());
}

TEST(SplitPositivePowers, RadicalsShareTheirAtoms) {
  GiNaC::symbol x("x"), A("A"), c("c");
  const GiNaC::ex a = expr::split_positive_powers(GiNaC::sqrt(2 * x / A), {A});
  EXPECT_TRUE((a - GiNaC::sqrt(GiNaC::ex(2)) * GiNaC::pow(A, GiNaC::numeric(-1, 2)) * GiNaC::sqrt(x)).is_zero()) << a;
  const GiNaC::ex b = expr::split_positive_powers(GiNaC::sqrt(A / x) * x, {A});
  EXPECT_TRUE((b - GiNaC::sqrt(A) * GiNaC::sqrt(x)).is_zero()) << b;
  // Neither x nor c is known to be positive: sqrt(x c) stays as it is.
  EXPECT_TRUE((expr::split_positive_powers(GiNaC::sqrt(x * c), {A}) - GiNaC::sqrt(x * c)).is_zero());
}

TEST(TexName, PaperSpelling) {
  EXPECT_EQ(expr::tex_name("x1"), "x_{1}");
  EXPECT_EQ(expr::tex_name("theta"), "\\theta");
  EXPECT_EQ(expr::tex_name("lambda3"), "\\lambda_{3}");
  EXPECT_EQ(expr::tex_name("H_a"), "H_{a}");
  EXPECT_EQ(expr::tex_name("c0"), "c_{0}");
  EXPECT_EQ(expr::tex_name("Md23"), "\\mathit{Md}_{23}");
  EXPECT_EQ(expr::tex_name("k"), "k");
}

TEST(Algebra, ZeroEvidence) {
  GiNaC::symbol x("x"), y("y");
  EXPECT_EQ(expr::zero_evidence((x + y) * (x + y) - x * x - 2 * x * y - y * y), Evidence::symbolic);
  EXPECT_EQ(expr::zero_evidence(GiNaC::ex(0)), Evidence::symbolic);
  EXPECT_FALSE(expr::zero_evidence(x - y));
  EXPECT_FALSE(expr::zero_evidence(GiNaC::sin(x) - x));
}
