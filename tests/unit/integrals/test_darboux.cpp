// Darboux polynomials: the factors kept are Darboux for every field, their products of powers
// are invariants (a cross-ratio), and their logarithms give particular solutions.
#include "helpers.hpp"
#include "idapbc/integrals/darboux.hpp"
#include "idapbc/integrals/first_integrals.hpp"

using namespace idapbc;
using GiNaC::ex;

namespace {
GiNaC::symbol x1("x1"), x2("x2"), x3("x3"), x4("x4"), a("a");
const std::vector<GiNaC::symbol> xs{x1, x2, x3, x4};
// Built on first use, not during static initialization: with GiNaC and CLN linked statically,
// CLN's rings are set up by its own objects, after this file's, and x1 * x1 at namespace
// scope dereferences an empty cl_I_ring (the test binary crashed while listing its tests).
const std::vector<integrals::Operator>& projective_fields() {
  static const std::vector<integrals::Operator> fields{{{1, 1, 1, 1}}, {{x1 * x1, x2 * x2, x3 * x3, x4 * x4}}};
  return fields;
}
}  // namespace

TEST(Darboux, KeptFactorsAreDarbouxForEveryField) {
  const auto& projective = projective_fields();
  const auto ds = integrals::darboux_polynomials(projective, xs, Deadline());
  ASSERT_GE(ds.size(), 6u);  // the six differences x_i - x_j
  for (const auto& d : ds)
    for (std::size_t k = 0; k < projective.size(); ++k)
      EXPECT_TRUE(expr::vanishes(integrals::apply(projective[k], d.F, xs) - d.cofactors[k] * d.F)) << d.F;
}

TEST(Darboux, CrossRatioOfTheProjectiveLine) {
  const auto& projective = projective_fields();
  const auto ds = integrals::darboux_polynomials(projective, xs, Deadline());
  const auto inv = integrals::darboux_invariants(ds, xs);
  ASSERT_FALSE(inv.empty());
  for (const auto& phi : inv)
    for (const auto& op : projective) EXPECT_TRUE(expr::vanishes(integrals::apply(op, phi, xs))) << phi;
  // The closure {T, K, D} has rank 3: one independent invariant in four variables.
  EXPECT_EQ(integrals::jacobian_rank(inv, xs), 1u);
}

TEST(Darboux, LogarithmsGiveAParticularSolution) {
  const auto& projective = projective_fields();
  const auto ds = integrals::darboux_polynomials(projective, xs, Deadline());
  const std::vector<ex> rhs{0, x1 + x2 + x3 + x4};
  auto u = integrals::darboux_particular(ds, rhs, xs);
  ASSERT_TRUE(u);
  for (std::size_t k = 0; k < projective.size(); ++k)
    EXPECT_TRUE(expr::vanishes(integrals::apply(projective[k], *u, xs) - rhs[k])) << *u;
  // No sum of logarithms meets a right side that is not a combination of the cofactors.
  EXPECT_FALSE(integrals::darboux_particular(ds, {ex(1), ex(0)}, xs));
}

TEST(Darboux, ParametersInTheCofactors) {
  // Lotka-Volterra X = x (1 - y) d/dx + y (a x - 1) d/dy... in (x1, x2): x1 and x2 are Darboux,
  // but their cofactors 1 - x2 and a x1 - 1 have no combination that vanishes.
  const std::vector<integrals::Operator> lv{{{x1 * (1 - x2), x2 * (a * x1 - 1), 0, 0}}};
  const auto ds = integrals::darboux_polynomials(lv, xs, Deadline());
  bool has_x1 = false;
  for (const auto& d : ds) has_x1 = has_x1 || d.F.is_equal(x1);
  EXPECT_TRUE(has_x1);
  for (const auto& phi : integrals::darboux_invariants(ds, xs))
    EXPECT_TRUE(expr::vanishes(integrals::apply(lv[0], phi, xs))) << phi;
}

TEST(Darboux, NonPolynomialFieldsAreLeftAlone) {
  const std::vector<integrals::Operator> trig{{{GiNaC::sin(x2), 1, 0, 0}}};
  EXPECT_TRUE(integrals::darboux_polynomials(trig, xs, Deadline()).empty());
}
