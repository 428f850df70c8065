// Factorization with weighted homogeneities taken out (factor.hpp): the factors are those of
// GiNaC::factor up to constant multiples, found through the smaller polynomial when there is a
// homogeneity or a monomial content to take out, and by GiNaC::factor as it is otherwise.
#include <gtest/gtest.h>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/factor.hpp"
#include "idapbc/expr/print.hpp"

namespace idapbc {
namespace {

using GiNaC::ex;

// The non-numeric factors of a factorization, with their multiplicities.
std::vector<std::pair<ex, int>> factors_of(const ex& f) {
  std::vector<std::pair<ex, int>> out;
  for (std::size_t i = 0; i < (GiNaC::is_a<GiNaC::mul>(f) ? f.nops() : 1); ++i) {
    const ex g = GiNaC::is_a<GiNaC::mul>(f) ? f.op(i) : f;
    if (GiNaC::is_a<GiNaC::numeric>(g)) continue;
    if (GiNaC::is_a<GiNaC::power>(g))
      out.emplace_back(g.op(0), GiNaC::ex_to<GiNaC::numeric>(g.op(1)).to_int());
    else
      out.emplace_back(g, 1);
  }
  return out;
}

// f equals p, and its factors are GiNaC's up to constant multiples, multiplicities included.
void expect_same_factorization(const ex& p, const ex& f) {
  EXPECT_TRUE((f.expand() - p.expand()).is_zero()) << f;
  auto ours = factors_of(f), theirs = factors_of(GiNaC::factor(p.expand()));
  ASSERT_EQ(ours.size(), theirs.size()) << f << " vs " << GiNaC::factor(p.expand());
  for (const auto& [g, k] : ours) {
    bool found = false;
    for (const auto& [h, l] : theirs)
      if (k == l && GiNaC::is_a<GiNaC::numeric>(GiNaC::normal(g / h))) found = true;
    EXPECT_TRUE(found) << g << "^" << k << " in " << f;
  }
}

TEST(Factor, WeightedHomogeneousThroughTheSmallerPolynomial) {
  GiNaC::symbol a("a"), b("b"), k("k"), s("s"), c("c"), m("m"), x("x"), y("y");
  const std::vector<ex> cases = {
      // homogeneous in (a, b), in (m, k) and weighted in s, c, m (the kinetic-energy case split)
      -(a * k * GiNaC::pow(s, 3) + b * k * c * c * GiNaC::pow(s, 3) - 3 * b * k * GiNaC::pow(s, 5) - 2 * b * m) *
          (2 * a * k * GiNaC::pow(s, 3) + 2 * b * k * c * c * GiNaC::pow(s, 3) - 3 * b * k * GiNaC::pow(s, 5) - 5 * b * m),
      // weights 1 and 2 (whichever variable comes first), a repeated factor
      GiNaC::pow(y - x * x, 2) * (y + 2 * x * x),
      // a monomial content and an irreducible homogeneous factor
      GiNaC::pow(x, 2) * y * (x * x + x * y + y * y),
      // only a monomial content
      x * (x * x + y + 1),
  };
  for (const ex& p : cases) {
    const auto f = expr::factor_weighted(p);
    ASSERT_TRUE(f.has_value()) << p;
    expect_same_factorization(p, *f);
    expect_same_factorization(p, expr::factor(p));
  }
}

TEST(Factor, NothingToTakeOutGoesToGinac) {
  GiNaC::symbol x("x"), y("y");
  const std::vector<ex> cases = {
      (x + y * y + 1) * (x - y),  // no homogeneity, no monomial content
      (x * x - 1) * (x + 2),      // one variable
      // weights 2 and 3: no variable of unit weight, and y = 1 would split x^3 - 1 further
      GiNaC::pow(GiNaC::pow(x, 3) - GiNaC::pow(y, 2), 2) * (GiNaC::pow(x, 3) + 2 * GiNaC::pow(y, 2)),
      (GiNaC::sin(x) + 1) * (GiNaC::sin(x) - 1) * y * (y + 1),  // not a polynomial in symbols
  };
  for (const ex& p : cases) {
    EXPECT_FALSE(expr::factor_weighted(p).has_value()) << p;
    EXPECT_TRUE((expr::factor(p).expand() - GiNaC::factor(p).expand()).is_zero()) << p;
  }
  expect_same_factorization(cases[0], expr::factor(cases[0]));
  expect_same_factorization(cases[2], expr::factor(cases[2]));
  // not rational: homogeneous, but left alone
  EXPECT_FALSE(expr::factor_weighted(x * x - GiNaC::sqrt(GiNaC::numeric(2)) * x * y).has_value());
}


// The normal form through the smaller expression: equal to e, numerator and denominator
// coprime, and GiNaC's normal form up to a constant factor.
void expect_normal_form(const ex& e, const ex& n) {
  const ex g = GiNaC::normal(e);
  EXPECT_TRUE(GiNaC::normal(n - g).is_zero()) << n << " vs " << g;
  const ex ours = n.numer_denom();
  GiNaC::exmap repl;
  const ex num = ours.op(0).expand().to_polynomial(repl), den = ours.op(1).expand().to_polynomial(repl);
  EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>(GiNaC::gcd(num, den))) << n;
  EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>(GiNaC::normal(n / g))) << n << " vs " << g;
}

TEST(NormalWeighted, HomogeneousThroughTheSmallerExpression) {
  GiNaC::symbol a("a"), b("b"), k("k"), m("m"), q("q"), p("p");
  const ex s = GiNaC::sin(q), c = GiNaC::cos(q);
  const std::vector<ex> cases = {
      // homogeneous in (a, b) and in k, sines and cosines as variables: a common factor to find
      (a * a * k * s + b * b * k * c * c * s - 3 * a * b * k) * (a + b * c) /
          ((a * a * k - 2 * b * b * k * s * s) * (a * a + 2 * a * b * c + b * b * c * c)),
      // a sum of fractions over different denominators, a power of v to place (weight -1)
      p * (a + b * s) / (a * a - b * b * c) - p * b / (a * (a - b * c)) + p * p * k / (m * (a + b)),
      // an atom weighing nothing beside b, and a inside it: b is set to 1
      (a * GiNaC::sin(a * m) + b) * (a - b) / (a * a - b * b),
      // weights 1 and 2 (m weighs twice a), and the common factor (a^2 + m) once
      (GiNaC::pow(a, 4) - m * m) / ((a * a + m) * (a * a + m * c)),
  };
  for (const ex& e : cases) {
    const auto n = expr::normal_weighted(e);
    ASSERT_TRUE(n.has_value()) << e;
    expect_normal_form(e, *n);
    expect_normal_form(e, expr::reduced_fraction(e, 0));
  }
}

TEST(NormalWeighted, NothingToTakeOutGoesToGinac) {
  GiNaC::symbol a("a"), b("b"), x("x");
  const std::vector<ex> cases = {
      (a + b * b + 1) / (a - b),  // no homogeneity
      // homogeneous (a and sin(a x) weigh the same), but a is inside an atom, the other an atom
      (a * GiNaC::sin(a * x) + a * a) / (GiNaC::pow(a, 3) + a * GiNaC::pow(GiNaC::sin(a * x), 2)),
      // homogeneous, but with a radical among the atoms
      (a + GiNaC::sqrt(a * b)) / (a * a - b * b),
      a / b,  // no sum
  };
  for (const ex& e : cases) {
    EXPECT_FALSE(expr::normal_weighted(e).has_value()) << e;
    EXPECT_TRUE(expr::reduced_fraction(e, 0).is_equal(GiNaC::normal(e))) << e;
  }
  // small: GiNaC's normal as it is, although homogeneous
  const ex h = (a * a - b * b) / (a - b);
  ASSERT_TRUE(expr::normal_weighted(h).has_value());
  EXPECT_TRUE(expr::reduced_fraction(h).is_equal(GiNaC::normal(h)));
}

TEST(DivideBySymbol, GiNaCsAnswerAndForm) {
  // The same answer as GiNaC::divide and the same quotient, operand for operand (is_equal on
  // unexpanded forms) and as printed, on products, powers, sums and their expansions, with the
  // symbol first, last or absent in the polynomial's order of symbols.
  GiNaC::symbol a("a"), b("b"), c("c"), y("y");
  const std::vector<ex> polys = {
      y,
      3 * y,
      a,
      7,
      0,
      a * b * y,
      GiNaC::pow(y, 3) * a,
      GiNaC::pow(a + y, 2),
      GiNaC::pow(a * y + b * y, 2),
      (a + b) * (b + c * y) * y,
      (a * y + b * y * c + 2 * GiNaC::pow(y, 2) * a) * (a + b),
      (GiNaC::pow(a, 2) * y + b * c * y - 3 * GiNaC::pow(y, 4) + y * c / 5).expand(),
      (GiNaC::pow(a, 2) * y + b * c * y - 3 * GiNaC::pow(y, 4) + c / 5).expand(),
      ((a + b * y) * (c * y + a * b) * (y + 1) * y).expand(),
      ((a + b * y) * (c * y + a * b) * (y + 1)).expand(),
      (GiNaC::pow(a, 3) * b * y + a * GiNaC::pow(c, 2) * GiNaC::pow(y, 2) - b * c * y).expand(),
  };
  int divisible = 0;
  for (const ex& p : polys) {
    ex q, expected;
    const bool ours = expr::divide_by_symbol(p, y, q);
    const bool theirs = GiNaC::divide(p, y, expected);
    ASSERT_EQ(ours, theirs) << p;
    if (!theirs) continue;
    ++divisible;
    EXPECT_TRUE(q.is_equal(expected)) << p << ": " << q << " vs " << expected;
    EXPECT_EQ(expr::print(q), expr::print(expected)) << p;
    EXPECT_TRUE((q * y - p).expand().is_zero()) << p;
  }
  EXPECT_EQ(divisible, 11);
  // Not a polynomial with rational coefficients: false (GiNaC throws).
  ex q;
  EXPECT_FALSE(expr::divide_by_symbol(GiNaC::sin(a) * y, y, q));
  EXPECT_FALSE(expr::divide_by_symbol(y / a, y, q));
}

TEST(MayDivide, NeverNoWhenItDividesAndNoOnFailures) {
  // A "no" is a proof (the images modulo a prime do not divide); a product is never refused,
  // and the failures of the exact division that the images see are refused.
  GiNaC::symbol a("a"), b("b"), c("c"), s("s");
  const std::vector<ex> divisors = {a + b, a * b + c * c - 3, GiNaC::pow(s, 2) * a + b / 7 + c,
                                    a - GiNaC::numeric(2, 3) * b * c, GiNaC::pow(c, 3) + a * s + 1};
  const std::vector<ex> cofactors = {1, a, b * c - s, GiNaC::pow(a + c, 3), (s - 1) / 5};
  for (const ex& d : divisors)
    for (const ex& q : cofactors) {
      const ex p = (d * q).expand();
      EXPECT_TRUE(expr::may_divide(p, d)) << p << " / " << d;
      EXPECT_FALSE(expr::may_divide((p + a * a * c + 1).expand(), d)) << p << " + a^2 c + 1 / " << d;
      EXPECT_FALSE(expr::may_divide((p * s + b).expand(), d)) << p << " s + b / " << d;
    }
  // Not polynomials with rational coefficients: no proof, "may".
  EXPECT_TRUE(expr::may_divide(GiNaC::sin(a) + b, a + b));
  EXPECT_TRUE(expr::may_divide(a + b, GiNaC::sqrt(a) + b));
  EXPECT_TRUE(expr::may_divide(a + b, GiNaC::numeric(3)));
}

}  // namespace
}  // namespace idapbc
