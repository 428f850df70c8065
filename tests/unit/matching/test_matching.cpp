// Matching PDEs: the annihilator's defining properties, and PDEs checked
// against hand derivations on systems not among the shipped specs.
#include "helpers.hpp"

using namespace idapbc;

namespace {

// Rows proportional: all 2x2 minors vanish, and neither is zero.
bool proportional(const std::vector<GiNaC::ex>& a, const std::vector<GiNaC::ex>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j)
      if (!expr::vanishes(a[i] * b[j] - a[j] * b[i])) return false;
  return true;
}

std::vector<GiNaC::ex> row_of(const matching::Pde& p) {
  std::vector<GiNaC::ex> r = p.coefficients;
  r.push_back(p.rhs);
  return r;
}

matching::Matching derive(const std::string& y) {
  return matching::derive_matching(model::build_model(test::read(y)));
}

}  // namespace

TEST(LeftAnnihilator, StateDependentG) {
  GiNaC::symbol x("x"), y("y"), z("z");
  GiNaC::matrix g = {{1, x}, {y, 0}, {GiNaC::sin(z), 1}};
  GiNaC::matrix gp = matching::left_annihilator(g);
  ASSERT_EQ(gp.rows(), 1u);
  GiNaC::matrix prod = gp.mul(g);
  for (unsigned j = 0; j < prod.cols(); ++j) EXPECT_TRUE(expr::vanishes(prod(0, j)));
  EXPECT_EQ(expr::rank(gp), 1u);
}

// sin^2 + cos^2 = 1 applied where it shortens an entry: PVTOL's input matrix gives the row
// (cos q, sin q, -eps) up to a factor, not one with -eps (sin^2 + cos^2) in it.
TEST(LeftAnnihilator, PythagoreanEntriesReduced) {
  GiNaC::symbol q("q"), eps("eps");
  GiNaC::matrix g = {{-GiNaC::sin(q), eps * GiNaC::cos(q)}, {GiNaC::cos(q), eps * GiNaC::sin(q)}, {0, 1}};
  GiNaC::matrix gp = matching::left_annihilator(g);
  ASSERT_EQ(gp.rows(), 1u);
  GiNaC::matrix prod = gp.mul(g);
  for (unsigned j = 0; j < prod.cols(); ++j) EXPECT_TRUE(expr::vanishes(prod(0, j)));
  for (unsigned j = 0; j < 3; ++j) {
    const GiNaC::ex e = gp(0, j).expand();
    EXPECT_FALSE(e.has(GiNaC::pow(GiNaC::sin(q), 2)) && e.has(GiNaC::pow(GiNaC::cos(q), 2))) << e;
  }
  EXPECT_TRUE(expr::vanishes(gp(0, 2) / gp(0, 0) + eps / GiNaC::cos(q))) << gp;
}

TEST(LeftAnnihilator, FullRankAndPolynomialRows) {
  GiNaC::symbol a("a"), b("b");
  GiNaC::matrix g = {{a}, {b}, {1}, {0}};
  GiNaC::matrix gp = matching::left_annihilator(g);
  ASSERT_EQ(gp.rows(), 3u);
  EXPECT_EQ(expr::rank(gp), 3u);
  GiNaC::matrix prod = gp.mul(g);
  for (unsigned i = 0; i < 3; ++i) EXPECT_TRUE(expr::vanishes(prod(i, 0)));
}

TEST(MatchingPch, HandDerivedTwoStates) {
  // g_perp = [1, 0]; row 1 of (J_d - R_d) = [0, a]; rhs = (1 - a) dH/dx2 = (1 - a) x2.
  auto m = derive(R"Y(name: t
states: [x1, x2]
parameters: {a: 2, r: 1}
H: "x1^2/2 + x2^2/2"
J: [[0, 1], [-1, 0]]
g: [[0], [1]]
design:
  J_d: [[0, a], [-a, 0]]
  R_d: [[0, 0], [0, r]]
)Y");
  ASSERT_EQ(m.pdes.size(), 1u);
  GiNaC::ex a = m.model.spec.symbols.find("a")->value;
  GiNaC::ex x2 = m.model.spec.symbols.find("x2")->value;
  EXPECT_TRUE(proportional(row_of(m.pdes[0]), {0, a, (1 - a) * x2}));
  EXPECT_EQ(m.pdes[0].unknown.get_name(), "H_a");
}

TEST(MatchingPch, TwoInputsFourStatesStateDependentG) {
  // g = [[1,0],[0,0],[0,1],[x1,0]]: g_perp rows span {(-x1,0,0,1), (0,1,0,0)}.
  auto m = derive(R"Y(name: t
states: [x1, x2, x3, x4]
H: "x1*x2 + x3^2 + x4^2/2"
J: [[0,1,0,0],[-1,0,0,0],[0,0,0,1],[0,0,-1,0]]
g: [[1,0],[0,0],[0,1],[x1,0]]
design:
  J_d: [[0,1,0,0],[-1,0,1,0],[0,-1,0,1],[0,0,-1,0]]
)Y");
  ASSERT_EQ(m.pdes.size(), 2u);
  GiNaC::ex x1 = m.model.spec.symbols.find("x1")->value;
  GiNaC::ex x2 = m.model.spec.symbols.find("x2")->value;
  GiNaC::ex x3 = m.model.spec.symbols.find("x3")->value;
  GiNaC::ex x4 = m.model.spec.symbols.find("x4")->value;
  // Independent derivation: v (J_d) grad Ha = v (J - J_d) grad H for v in the span.
  GiNaC::matrix Jd = {{0, 1, 0, 0}, {-1, 0, 1, 0}, {0, -1, 0, 1}, {0, 0, -1, 0}};
  GiNaC::matrix J = {{0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, -1, 0}};
  GiNaC::matrix gradH = {{x2}, {x1}, {2 * x3}, {x4}};
  std::vector<std::vector<GiNaC::ex>> expected;
  for (GiNaC::matrix v : {GiNaC::matrix{{-x1, 0, 0, 1}}, GiNaC::matrix{{0, 1, 0, 0}}}) {
    GiNaC::matrix l = v.mul(Jd), r = v.mul(J.sub(Jd)).mul(gradH);
    expected.push_back({l(0, 0), l(0, 1), l(0, 2), l(0, 3), r(0, 0)});
  }
  // Each derived row is in the span of the expected rows: the 3x5 stack has rank 2.
  for (const auto& p : m.pdes) {
    GiNaC::matrix st(3, 5);
    auto r = row_of(p);
    for (unsigned j = 0; j < 5; ++j) {
      st(0, j) = expected[0][j];
      st(1, j) = expected[1][j];
      st(2, j) = r[j];
    }
    EXPECT_EQ(expr::rank(st), 2u);
  }
}

TEST(MatchingMechanical, PotentialShapingOnly) {
  auto m = derive(R"Y(name: t
parameters: {a: 3, b: 1, c: 2, d: 5}
mechanical:
  q: [q1, q2]
  M: [[a, "b*cos(q2)"], ["b*cos(q2)", c]]
  V: "d*cos(q2)"
  G: [[1], [0]]
)Y");
  ASSERT_EQ(m.pdes.size(), 1u);
  GiNaC::ex q2 = m.model.spec.symbols.find("q2")->value;
  GiNaC::ex d = m.model.spec.symbols.find("d")->value;
  EXPECT_TRUE(proportional(row_of(m.pdes[0]), {0, 1, -d * GiNaC::sin(q2)}));
  EXPECT_EQ(m.pdes[0].unknown.get_name(), "V_d");
}

TEST(MatchingMechanical, KineticShapingWithMd) {
  // G_perp = [0, 1]: M_d M^-1 row 2 . grad V_d = dV/dq2.
  auto m = derive(R"Y(name: t
mechanical:
  q: [q1, q2]
  M: [[2, 0], [0, 1]]
  V: "q2^2"
  G: [[1], [0]]
design:
  M_d: [[4, 1], [1, 3]]
)Y");
  ASSERT_EQ(m.pdes.size(), 1u);
  GiNaC::ex q2 = m.model.spec.symbols.find("q2")->value;
  EXPECT_TRUE(proportional(row_of(m.pdes[0]), {GiNaC::numeric(1, 2), 3, 2 * q2}));
}

TEST(MatchingPde, DenominatorsCleared) {
  auto m = derive(R"Y(name: t
pde:
  variables: [x, y]
  equations:
    - coefficients: ["1/x", "1/y"]
      rhs: "1"
)Y");
  ASSERT_EQ(m.pdes.size(), 1u);
  GiNaC::ex x = m.model.spec.symbols.find("x")->value;
  GiNaC::ex y = m.model.spec.symbols.find("y")->value;
  EXPECT_EQUIV(m.pdes[0].coefficients[0], y);
  EXPECT_EQUIV(m.pdes[0].coefficients[1], x);
  EXPECT_EQUIV(m.pdes[0].rhs, x * y);
}

TEST(MatchingPch, FullyActuatedHasNoPdes) {
  auto m = derive("name: t\nstates: [x]\nH: \"x^2\"\nJ: [[0]]\ng: [[1]]\n");
  EXPECT_TRUE(m.pdes.empty());
}

// The minors' way gives left_annihilator's rows exactly (not only the same space): a matrix of
// trigonometric polynomials of rank 5 in 9 x 6 (a kinetic-energy system's transpose), and one
// of rank 2 in 6 x 4 (two free columns).
TEST(LeftAnnihilator, ByMinorsTheSameRows) {
  GiNaC::symbol q("q"), e("e"), k1("k1"), k3("k3"), m12("m12"), m33("m33"), x("x"), y("y");
  const GiNaC::ex s = GiNaC::sin(q), c = GiNaC::cos(q);
  const std::vector<std::vector<GiNaC::ex>> at = {
      {-2 * k3 * s, -2 * s * m12, -2 * c * k1 * s, 2 * k3 * e, 2 * e * m12, 2 * e * c * k1, 0, 0, 0},
      {2 * k3 * c - 2 * s * m12, -2 * k3 * s + 2 * c * m12, 2 * c * c * k1 - 2 * k1 * s * s, 2 * e * m12, 2 * k3 * e,
       2 * e * k1 * s, 2 * k3 * e, 2 * e * m12, 2 * e * c * k1},
      {-2 * c * k1 * s, -2 * k1 * s * s, -2 * m33 * s, 2 * k3 * c + 2 * e * c * k1, 2 * c * m12 + 2 * e * k1 * s,
       2 * c * c * k1 + 2 * e * m33, 2 * k3 * s, 2 * s * m12, 2 * c * k1 * s},
      {2 * c * m12, 2 * k3 * c, 2 * c * k1 * s, 0, 0, 0, 2 * e * m12, 2 * k3 * e, 2 * e * k1 * s},
      {2 * c * c * k1, 2 * c * k1 * s, 2 * c * m33, 2 * c * m12, 2 * k3 * c, 2 * c * k1 * s,
       2 * e * c * k1 + 2 * s * m12, 2 * k3 * s + 2 * e * k1 * s, 2 * k1 * s * s + 2 * e * m33},
      {0, 0, 0, 2 * c * c * k1, 2 * c * k1 * s, 2 * c * m33, 2 * c * k1 * s, 2 * k1 * s * s, 2 * m33 * s}};
  GiNaC::matrix big(6, 9);
  for (unsigned i = 0; i < 6; ++i)
    for (unsigned j = 0; j < 9; ++j) big(i, j) = at[i][j];
  GiNaC::matrix twice(6, 4);  // rows 3..5 combinations of rows 0..2, columns 2, 3 of 0, 1
  const std::vector<std::vector<GiNaC::ex>> base = {{x, y * s, 1}, {c, x * y, y}, {1 + x, 0, s}};
  for (unsigned j = 0; j < 3; ++j) {
    twice(0, j) = base[0][j], twice(1, j) = base[1][j];
    twice(2, j) = x * base[0][j] + c * base[1][j];
    twice(3, j) = base[0][j] - y * base[1][j];
    twice(4, j) = s * base[0][j];
    twice(5, j) = base[1][j] * (x + 2);
  }
  for (unsigned i = 0; i < 6; ++i) twice(i, 3) = twice(i, 0) + twice(i, 1);
  for (const auto& g : {big, twice}) {
    const GiNaC::matrix want = matching::left_annihilator(g), got = matching::left_annihilator_by_minors(g);
    ASSERT_EQ(got.rows(), want.rows()) << got;
    ASSERT_GT(got.rows(), 0u);
    for (unsigned i = 0; i < got.rows(); ++i)
      for (unsigned j = 0; j < got.cols(); ++j)
        EXPECT_TRUE((got(i, j) - want(i, j)).expand().is_zero()) << got << " vs " << want;
  }
}

// A row that depends on the others only through sin^2 + cos^2 = 1 (s row0 + 10 c row1): the
// values at a point would pick it as a pivot row, and its minors give cos q times the
// elimination's row, which annihilates g only by the identity. The rows must still be the
// elimination's.
TEST(LeftAnnihilator, ByMinorsNotFooledByThePythagoreanIdentity) {
  GiNaC::symbol q("q");
  const GiNaC::ex s = GiNaC::sin(q), c = GiNaC::cos(q);
  const std::vector<std::vector<GiNaC::ex>> rows = {
      {1, 0, s, 0, 0, 0}, {0, 1, c, 0, 0, 0}, {s, 10 * c, 10 - 9 * s * s, 0, 0, 0}, {0, 0, 0, 1, 0, 0}};
  GiNaC::matrix g(6, 4);  // its columns are those rows (the rows of g^T)
  for (unsigned i = 0; i < 6; ++i)
    for (unsigned j = 0; j < 4; ++j) g(i, j) = rows[j][i];
  const GiNaC::matrix want = matching::left_annihilator(g), got = matching::left_annihilator_by_minors(g);
  ASSERT_EQ(got.rows(), want.rows()) << got;
  for (unsigned i = 0; i < got.rows(); ++i)
    for (unsigned j = 0; j < got.cols(); ++j)
      EXPECT_TRUE((got(i, j) - want(i, j)).expand().is_zero()) << got << " vs " << want;
}
