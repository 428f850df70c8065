// Factorization with weighted homogeneities taken out (factor.hpp): the factors are those of
// GiNaC::factor up to constant multiples, found through the smaller polynomial when there is a
// homogeneity or a monomial content to take out, and by GiNaC::factor as it is otherwise.
#include <gtest/gtest.h>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/factor.hpp"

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

}  // namespace
}  // namespace idapbc
