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

TEST(TexName, PaperSpelling) {
  EXPECT_EQ(expr::tex_name("x1"), "x_{1}");
  EXPECT_EQ(expr::tex_name("theta"), "\\theta");
  EXPECT_EQ(expr::tex_name("lambda3"), "\\lambda_{3}");
  EXPECT_EQ(expr::tex_name("H_a"), "H_{a}");
  EXPECT_EQ(expr::tex_name("c0"), "c_{0}");
  EXPECT_EQ(expr::tex_name("Md23"), "\\mathit{Md}_{23}");
  EXPECT_EQ(expr::tex_name("k"), "k");
}
