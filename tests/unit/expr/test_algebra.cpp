// Zero tests, row cleaning and TeX names.
#include "helpers.hpp"
#include "idapbc/expr/tex_name.hpp"

#include <algorithm>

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

// The numeric test at random points (50 digits, |value| <= 1e-35 at 20 points): the value is
// taken node by node, shared subtrees once, builtin functions of floats directly. Zeros that
// need the arithmetic of every kind of node, and near-zeros of 1e-30 that are not zero.
TEST(Algebra, NumericallyZeroNodeByNode) {
  GiNaC::symbol a("a"), b("b"), c("c"), q("q"), x("x"), y("y");
  const GiNaC::ex s = GiNaC::sin(q), co = GiNaC::cos(q), tiny = GiNaC::pow(GiNaC::numeric(10), -30);
  const GiNaC::ex trig = a * a * s * s + a * a * co * co - a * a;
  EXPECT_TRUE(expr::numerically_zero(trig));
  EXPECT_FALSE(expr::numerically_zero(trig + tiny * a * b));
  // many terms, each a product made afresh by op(): the sum of 28 against its power
  const GiNaC::ex p = GiNaC::pow(a + b + c, 6);
  EXPECT_TRUE(expr::numerically_zero(p.expand() - p));
  EXPECT_FALSE(expr::numerically_zero(p.expand() - p + tiny * c));
  // exp, log, tanh, abs, Pi and a power with a symbol for exponent
  EXPECT_TRUE(expr::numerically_zero(GiNaC::exp(b * GiNaC::log(a)) - GiNaC::pow(a, b)));
  EXPECT_TRUE(expr::numerically_zero(GiNaC::tanh(x) - (GiNaC::exp(2 * x) - 1) / (GiNaC::exp(2 * x) + 1)));
  EXPECT_TRUE(expr::numerically_zero(GiNaC::abs(x - 3) - GiNaC::sqrt(GiNaC::pow(x - 3, 2))));
  EXPECT_TRUE(expr::numerically_zero(GiNaC::pow(GiNaC::sin(GiNaC::Pi * x), 2) + GiNaC::pow(GiNaC::cos(GiNaC::Pi * x), 2) - 1));
  EXPECT_FALSE(expr::numerically_zero(GiNaC::exp(b * GiNaC::log(a)) - GiNaC::pow(a, b) + tiny));
  // an unknown function's calls: one value per call, whatever form its argument has
  const unsigned f = GiNaC::function::register_new(GiNaC::function_options("f_node_by_node", 1));
  const GiNaC::ex f1 = GiNaC::function(f, GiNaC::exvector{(x * x - 1) / (x - 1)});
  const GiNaC::ex f2 = GiNaC::function(f, GiNaC::exvector{x + 1});
  EXPECT_TRUE(expr::numerically_zero(y * f1 - y * f2));
  EXPECT_FALSE(expr::numerically_zero(f1 - GiNaC::function(f, GiNaC::exvector{x + y})));
}

// Square roots: the normal form takes sqrt(x) as a symbol s; with s^2 = x the identities that
// need it (a rationalized denominator) are proved, nested roots included. Roots of different
// bases stay unrelated (at most numeric evidence), and a nonzero is never called zero.
TEST(Algebra, ZeroEvidenceWithSquareRoots) {
  GiNaC::symbol x("x"), y("y");
  const GiNaC::ex s = GiNaC::sqrt(x);
  EXPECT_EQ(expr::zero_evidence(1 / (1 + s) - (1 - s) / (1 - x)), Evidence::symbolic);
  EXPECT_EQ(expr::zero_evidence(GiNaC::pow(x, GiNaC::numeric(3, 2)) / (x + s) - x / (s + 1)), Evidence::symbolic);
  const GiNaC::ex r = GiNaC::sqrt(y + s);  // sqrt(y + sqrt(x)): r^2 = y + s, s^2 = x
  EXPECT_EQ(expr::zero_evidence((r * r * r - y * r) * (r * r * r - y * r) - x * (y + s)), Evidence::symbolic);
  EXPECT_EQ(expr::zero_evidence(1 / (r - 1) - (r + 1) / (y + s - 1)), Evidence::symbolic);
  // sqrt(x y) = sqrt(x) sqrt(y) holds at the (positive) test points, not for all x, y.
  EXPECT_EQ(expr::zero_evidence(GiNaC::sqrt(x * y) - s * GiNaC::sqrt(y)), Evidence::numeric);
  EXPECT_FALSE(expr::zero_evidence(1 / (1 + s) - (1 + s) / (1 - x)));
  EXPECT_FALSE(expr::zero_evidence(r * r * r - y * r - x));
  EXPECT_FALSE(expr::zero_evidence(s * s * s - x));
}

// exp(c log a) = a^c (the principal power) is used: such a zero is proved, not only sampled.
TEST(Algebra, ZeroEvidenceWithExpOfLog) {
  GiNaC::symbol a("a"), k("k"), m("m");
  const GiNaC::ex e = GiNaC::pow(a, k / m) * GiNaC::exp(-k * GiNaC::log(a) / m);
  EXPECT_EQ(expr::zero_evidence(e - 1), Evidence::symbolic);
  EXPECT_EQ(expr::zero_evidence(a * e * k - a * k), Evidence::symbolic);
  EXPECT_FALSE(expr::zero_evidence(GiNaC::pow(a, k / m) * GiNaC::exp(k * GiNaC::log(a) / m) - 1));
}

// Taylor pieces of a polynomial in the momenta: free of them, and all zero iff it is zero.
TEST(Algebra, TaylorPieces) {
  GiNaC::symbol q("q"), p1("p1"), p2("p2");
  const std::vector<GiNaC::symbol> p{p1, p2};
  auto free_of_p = [&](const std::vector<GiNaC::ex>& v) {
    for (const auto& e : v)
      if (e.has(p1) || e.has(p2)) return false;
    return true;
  };
  // Unexpanded, with coefficients that are no polynomials in q.
  const GiNaC::ex e = GiNaC::pow(p1 + GiNaC::sin(q) * p2, 2) / (1 + q) + p1 * GiNaC::cos(q) + GiNaC::exp(q);
  auto pieces = expr::taylor_pieces(e, p, 2);
  ASSERT_TRUE(pieces);
  EXPECT_TRUE(free_of_p(*pieces));
  // e(0) = exp q; d/dp1 = cos q; d2/dp1^2 = 2/(1 + q); d2/dp1dp2 = 2 sin q/(1 + q); d2/dp2^2 = 2 sin^2 q/(1 + q).
  EXPECT_EQ(pieces->size(), 5u);
  // A zero quadratic written as a nonzero-looking one: every piece vanishes.
  const GiNaC::ex z = GiNaC::pow(p1 + q * p2, 2) - p1 * p1 - 2 * q * p1 * p2 - q * q * p2 * p2;
  auto zp = expr::taylor_pieces(z, p, 2);
  ASSERT_TRUE(zp);
  for (const auto& piece : *zp) EXPECT_TRUE(expr::vanishes(piece)) << piece;
  // One wrong coefficient: a piece does not vanish.
  auto wp = expr::taylor_pieces(z + p2 / (1 + q * q), p, 2);
  ASSERT_TRUE(wp);
  EXPECT_TRUE(std::any_of(wp->begin(), wp->end(), [](const GiNaC::ex& x) { return !expr::vanishes(x); }));
  // Not a polynomial of degree <= 2 in p: no pieces.
  EXPECT_FALSE(expr::taylor_pieces(p1 / (1 + p2), p, 2));
  EXPECT_FALSE(expr::taylor_pieces(GiNaC::sin(p1) + q, p, 2));
  EXPECT_FALSE(expr::taylor_pieces(p1 * p1 * p2 + q, p, 2));
  EXPECT_TRUE(expr::taylor_pieces(p1 * p1 * p2 + q, p, 3));
}
