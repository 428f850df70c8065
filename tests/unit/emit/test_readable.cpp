// Readable forms (lib/emit/src/readable.hpp): always equal to what they replace, and shorter.
#include "readable.hpp"

#include <random>

#include "helpers.hpp"
#include "idapbc/expr/print.hpp"

using namespace idapbc;
using GiNaC::ex;
using GiNaC::symbol;

namespace {

// e1 - e2 at a few random points of its symbols.
bool equal_at_points(const ex& e1, const ex& e2, const std::vector<symbol>& xs) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(0.2, 1.3);
  for (int k = 0; k < 5; ++k) {
    GiNaC::exmap point;
    for (const symbol& x : xs) point[x] = d(rng);
    const auto a = expr::evaluate(e1, point), b = expr::evaluate(e2, point);
    if (!a || !b || std::abs(*a - *b) > 1e-9 * (1 + std::abs(*a))) return false;
  }
  return true;
}

}  // namespace

// A long expression in the momenta whose fractions share a long factor that cancels only over
// a common denominator, written with sin^2 + cos^2 = 1: printed collected in p, each
// coefficient one reduced fraction.
TEST(Readable, LongTrigExpressionCollectedInTheMomenta) {
  symbol a("alpha"), b("beta"), q("q"), p1("p1"), p2("p2");
  const ex s2 = GiNaC::pow(GiNaC::sin(q), 2), c = GiNaC::cos(q);
  const ex D = GiNaC::expand(GiNaC::pow(a + b * s2, 3) * GiNaC::pow(a - c * c, 2));
  const auto over = [&](const ex& top, const ex& bottom) { return GiNaC::expand(D * top) / GiNaC::expand(D * bottom); };
  const ex e = p1 * p1 * (over(1 + a, c) + over(a * s2, c * c)) + p1 * p2 * (over(b, 1) - over(b * c * c, 1 - s2)) +
               p2 * over(a, c);
  const std::string before = expr::print(e);
  ASSERT_GT(before.size(), 1500u);  // long enough to be worth the normal forms
  const ex s = emit::shortest(e);
  EXPECT_TRUE(equal_at_points(e, s, {a, b, q, p1, p2}));
  EXPECT_LT(expr::print(s).size(), before.size() / 10) << expr::print(s);
}

// A short expression is not put through the normal forms, and an expression without sines
// and cosines is left to the other forms: equal either way.
TEST(Readable, ShortAndTrigFreeFormsStayEqual) {
  symbol a("a"), q("q"), p("p");
  const ex short_one = p * (GiNaC::pow(GiNaC::sin(q), 2) + GiNaC::pow(GiNaC::cos(q), 2)) * a;
  const ex s1 = emit::shortest(short_one);
  EXPECT_TRUE(equal_at_points(short_one, s1, {a, q, p}));
  EXPECT_LE(expr::print(s1).size(), expr::print(short_one).size());
  ex poly = 0;
  for (int k = 0; k < 40; ++k) poly += GiNaC::pow(a + k * q, 3) * p / (1 + k * a);
  const ex s2 = emit::shortest(poly);
  EXPECT_TRUE(equal_at_points(poly, s2, {a, q, p}));
}

// A sum with a logarithm in it (an invariant) is kept whole when the rest is collected.
TEST(Readable, InvariantSumsAreKeptWhole) {
  symbol a("a"), q1("q1"), q2("q2"), p("p");
  const ex w = q1 + 2 * GiNaC::log((1 + GiNaC::sin(q2)) / GiNaC::cos(q2));
  ex e = 0;
  for (int k = 1; k < 18; ++k)
    e += GiNaC::expand(GiNaC::pow(a + k * GiNaC::pow(GiNaC::sin(q2), 2), 2)) * w * (p + k) /
         GiNaC::expand(k + a * GiNaC::pow(GiNaC::cos(q2), 2));
  ASSERT_GT(expr::print(e).size(), 1500u);
  const ex s = emit::shortest(e);
  EXPECT_TRUE(equal_at_points(e, s, {a, q1, q2, p}));
  const std::string text = expr::print(s);
  EXPECT_LT(text.size(), expr::print(e).size());
  // w is printed as one factor, never split into its q1 and log terms.
  EXPECT_NE(text.find(expr::print(w)), std::string::npos) << text.size() << " " << expr::print(e).size();
}
