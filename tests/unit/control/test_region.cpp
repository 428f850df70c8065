// The region-of-attraction estimate (region.hpp) on small cases whose answer is known, and
// through the whole pipeline on a shipped spec.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"
#include "region.hpp"

namespace idapbc {
namespace {

using control::RegionLimit;
using control::detail::estimate_region;
using control::detail::RegionProblem;

const double kMargin = control::detail::RegionOptions{}.margin;

RegionProblem one_dimensional(const GiNaC::symbol& x, const GiNaC::ex& H, double at = 0) {
  RegionProblem p;
  p.H_d = H;
  p.coordinates = {x};
  p.point = {{x, at}};
  return p;
}

// H_d(x) at a double.
double value(const GiNaC::ex& H, const GiNaC::symbol& x, double v) {
  return *expr::evaluate(H, {{x, v}});
}

TEST(Region, OtherCriticalPointsLimitTheLevel) {
  // x^2/2 - x^4/4: maxima at x = +-1, at the level 1/4.
  GiNaC::symbol x("x");
  const GiNaC::ex H = GiNaC::pow(x, 2) / 2 - GiNaC::pow(x, 4) / 4;
  auto r = estimate_region(one_dimensional(x, H), Deadline());
  ASSERT_TRUE(r.estimated) << r.reason;
  EXPECT_NEAR(r.limit_level, 0.25, 1e-9);
  EXPECT_NEAR(r.level, kMargin * 0.25, 1e-9);
  EXPECT_EQ(r.limited_by, RegionLimit::critical_point);
  EXPECT_EQ(r.rays, 2u);
  // The box is the component {H_d <= c}: symmetric, inside (-1, 1), its ends on the level.
  ASSERT_EQ(r.lo.size(), 1u);
  EXPECT_NEAR(r.lo[0], -r.hi[0], 1e-6);
  EXPECT_LT(r.hi[0], 1.0);
  EXPECT_NEAR(value(H, x, r.hi[0]), r.level, 1e-5);
  EXPECT_NEAR(value(H, x, r.boundary_point[0]), r.level, 1e-5);
}

TEST(Region, SaddleInTwoDimensions) {
  // x^2/2 + y^2/2 - x^4/4: saddles at (+-1, 0), level 1/4; along every other ray from the
  // origin the maximum of H_d is higher (1/(4 cos^4 phi)).
  GiNaC::symbol x("x"), y("y");
  RegionProblem p;
  p.H_d = GiNaC::pow(x, 2) / 2 + GiNaC::pow(y, 2) / 2 - GiNaC::pow(x, 4) / 4;
  p.coordinates = {x, y};
  p.point = {{x, 0}, {y, 0}};
  auto r = estimate_region(p, Deadline());
  ASSERT_TRUE(r.estimated) << r.reason;
  EXPECT_NEAR(r.limit_level, 0.25, 1e-9);
  EXPECT_EQ(r.limited_by, RegionLimit::critical_point);
  EXPECT_GT(r.rays, 192u);  // and the refinement around the limiting ray
  // y is not limited by the saddles: the component reaches y^2/2 = c.
  EXPECT_NEAR(r.hi[1], std::sqrt(2 * r.level), 1e-4);
}

TEST(Region, DenominatorOfTheLawLimitsTheLevel) {
  // H_d = x^2/2 is fine everywhere, but u = 1/(x - 1) has a pole at x = 1; the region keeps
  // 1% of the denominator's value at x* (x <= 0.99: the level 0.99^2/2).
  GiNaC::symbol x("x");
  auto p = one_dimensional(x, GiNaC::pow(x, 2) / 2);
  p.scanned = {1 / (x - 1)};
  auto r = estimate_region(p, Deadline());
  ASSERT_TRUE(r.estimated) << r.reason;
  EXPECT_NEAR(r.limit_level, 0.99 * 0.99 / 2, 1e-6);
  EXPECT_EQ(r.limited_by, RegionLimit::denominator);
  ASSERT_TRUE(r.limit_expression.has_value());
  EXPECT_EQUIV(*r.limit_expression, x - 1);
}

TEST(Region, LogarithmAndRootArguments) {
  // log(2 + x) needs 2 + x >= 0.02 (x >= -1.98); sqrt(3 - x) needs 3 - x >= 0.03 (x <= 2.97).
  GiNaC::symbol x("x");
  auto p = one_dimensional(x, GiNaC::pow(x, 2) / 2);
  p.scanned = {GiNaC::log(2 + x), GiNaC::sqrt(3 - x)};
  auto r = estimate_region(p, Deadline());
  ASSERT_TRUE(r.estimated) << r.reason;
  EXPECT_NEAR(r.limit_level, 1.98 * 1.98 / 2, 1e-6);
  EXPECT_EQ(r.limited_by, RegionLimit::logarithm);
  p.scanned = {GiNaC::sqrt(3 - x)};
  r = estimate_region(p, Deadline());
  EXPECT_NEAR(r.limit_level, 2.97 * 2.97 / 2, 1e-6);
  EXPECT_EQ(r.limited_by, RegionLimit::root);
}

TEST(Region, ParametersAreSubstitutedFirst) {
  // 1/(x - k) with k = 2: the pole at x = 2, kept at 1% of |x* - k| (x <= 1.98).
  GiNaC::symbol x("x"), k("k");
  auto p = one_dimensional(x, GiNaC::pow(x, 2) / 2);
  p.scanned = {1 / (x - k)};
  p.parameters = {{k, 2}};
  auto r = estimate_region(p, Deadline());
  ASSERT_TRUE(r.estimated) << r.reason;
  EXPECT_NEAR(r.limit_level, 1.98 * 1.98 / 2, 1e-6);
  // Without a value for k there is nothing to evaluate: said, not guessed.
  p.parameters.clear();
  r = estimate_region(p, Deadline());
  EXPECT_FALSE(r.estimated);
  EXPECT_NE(r.reason.find("'k'"), std::string::npos) << r.reason;
}

TEST(Region, AssumedPositiveStateLimitsTheLevel) {
  // x* = 1, H_d = (x - 1)^2/2, x assumed positive: x = 0.01 (1% of x*) at the level 0.99^2/2
  // (x = 11, the sampling box, is much higher).
  GiNaC::symbol x("x");
  auto p = one_dimensional(x, GiNaC::pow(x - 1, 2) / 2, 1);
  p.positive = {x};
  auto r = estimate_region(p, Deadline());
  ASSERT_TRUE(r.estimated) << r.reason;
  EXPECT_NEAR(r.limit_level, 0.99 * 0.99 / 2, 1e-6);
  EXPECT_EQ(r.limited_by, RegionLimit::assume);
  EXPECT_GT(r.lo[0], 0.0);
}

TEST(Region, UnboundedCaseIsCappedByTheSamplingBox) {
  GiNaC::symbol x("x");
  auto r = estimate_region(one_dimensional(x, GiNaC::pow(x, 2) / 2), Deadline());
  ASSERT_TRUE(r.estimated) << r.reason;
  EXPECT_EQ(r.limited_by, RegionLimit::sampling_box);
  EXPECT_NEAR(r.limit_level, 50.0, 1e-9);  // x = +-10 max(|x*|, 1)
  EXPECT_DOUBLE_EQ(r.radius, 10.0);
}

TEST(Region, KineticInertiaMustStayPositiveDefinite) {
  // M_d(q) = 1 - q^2/4 is positive for |q| < 2, and keeps 1% of its value at q* = 0 for
  // q^2 <= 3.96; H_d = p^2/2 + q^2/2 alone would not see it.
  GiNaC::symbol q("q"), p("p");
  RegionProblem pr;
  pr.H_d = GiNaC::pow(p, 2) / 2 + GiNaC::pow(q, 2) / 2;
  pr.coordinates = {q, p};
  pr.point = {{q, 0}, {p, 0}};
  pr.M_d = GiNaC::matrix{{1 - GiNaC::pow(q, 2) / 4}};
  auto r = estimate_region(pr, Deadline());
  ASSERT_TRUE(r.estimated) << r.reason;
  EXPECT_NEAR(r.limit_level, 3.96 / 2, 1e-6);
  EXPECT_EQ(r.limited_by, RegionLimit::M_d);
}

TEST(Region, ASaddleBetweenTheRaysIsCoveredByTheMargin) {
  // u^2/2 - u^3/3 + v^2 in coordinates turned by 0.3 rad: a saddle at (u, v) = (1, 0) with the
  // level 1/6, on none of the sampled rays. The rays near it see a slightly higher level; the
  // margin must bring c below the true 1/6.
  GiNaC::symbol x("x"), y("y");
  const GiNaC::ex u = x * std::cos(0.3) + y * std::sin(0.3),
                  v = -x * std::sin(0.3) + y * std::cos(0.3);
  RegionProblem p;
  p.H_d = GiNaC::pow(u, 2) / 2 - GiNaC::pow(u, 3) / 3 + GiNaC::pow(v, 2);
  p.coordinates = {x, y};
  p.point = {{x, 0}, {y, 0}};
  auto r = estimate_region(p, Deadline());
  ASSERT_TRUE(r.estimated) << r.reason;
  EXPECT_GE(r.limit_level, 1.0 / 6 - 1e-9);  // a sampled estimate can only be too high
  EXPECT_LT(r.limit_level, 1.05 / 6);
  EXPECT_LT(r.level, 1.0 / 6);
  EXPECT_TRUE(r.limited_by == RegionLimit::not_increasing ||
              r.limited_by == RegionLimit::critical_point);
}

TEST(Region, NarrowValleyToTheNextMinimumIsFound) {
  // 50 (x - y)^2 + (1 - cos(x + y))/20: a valley along x = y, stiff across it (condition number
  // 2000), leading over the saddle at x + y = pi (level 1/10) to the next minimum. Rays spread
  // evenly missed it (the inertia wheel of iwp_tune: the sampling box instead of the saddle);
  // the whitened directions and the refinement must find it.
  GiNaC::symbol x("x"), y("y");
  RegionProblem p;
  p.H_d = 50 * GiNaC::pow(x - y, 2) + (1 - GiNaC::cos(x + y)) / 20;
  p.coordinates = {x, y};
  p.point = {{x, 0}, {y, 0}};
  auto r = estimate_region(p, Deadline());
  ASSERT_TRUE(r.estimated) << r.reason;
  EXPECT_GE(r.limit_level, 0.1 - 1e-9);
  EXPECT_LT(r.limit_level, 0.105);
  EXPECT_LT(r.level, 0.1);
  EXPECT_NE(r.limited_by, RegionLimit::sampling_box);
}

TEST(Region, SameAnswerEveryRun) {
  GiNaC::symbol x("x"), y("y");
  RegionProblem p;
  p.H_d = GiNaC::pow(x, 2) / 2 + GiNaC::pow(y, 2) / 2 - GiNaC::pow(x, 4) / 4 + x * y / 3;
  p.coordinates = {x, y};
  p.point = {{x, 0}, {y, 0}};
  auto a = estimate_region(p, Deadline()), b = estimate_region(p, Deadline());
  EXPECT_EQ(a.level, b.level);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_EQ(a.boundary_point, b.boundary_point);
  EXPECT_EQ(a.samples, b.samples);
}

TEST(Region, StartedOnAnotherThreadTheSameAsWaitedFor) {
  // The sampling runs on a second thread; reading the region waits for it. The answer, the
  // limiting expression built on reading, is the one of the estimate waited for at once, and
  // copies read the one estimate.
  GiNaC::symbol x("x"), y("y");
  RegionProblem p;
  p.H_d = GiNaC::pow(x, 2) / 2 + GiNaC::pow(y, 2) / 2 + x * y / 3;
  p.scanned = {1 / (x - 1)};
  p.coordinates = {x, y};
  p.point = {{x, 0}, {y, 0}};
  const auto a = estimate_region(p, Deadline());
  control::PendingRegion started = control::detail::start_region(p, Deadline());
  const control::PendingRegion copy = started;
  ASSERT_TRUE(copy.has_value());
  ASSERT_TRUE(copy->estimated) << copy->reason;
  EXPECT_EQ(copy->limited_by, RegionLimit::denominator);
  ASSERT_TRUE(copy->limit_expression.has_value());
  EXPECT_TRUE((*copy->limit_expression - (x - 1)).is_zero()) << *copy->limit_expression;
  EXPECT_EQ(&*copy, &*started);
  EXPECT_EQ(started->level, a.level);
  EXPECT_EQ(started->boundary_point, a.boundary_point);
  EXPECT_EQ(started->samples, a.samples);
  EXPECT_FALSE(control::PendingRegion().has_value());
}

TEST(Region, TimeLimitWhileSamplingLeavesItNotEstimated) {
  GiNaC::symbol x("x");
  auto r = estimate_region(one_dimensional(x, GiNaC::pow(x, 2) / 2), Deadline::passed());
  EXPECT_FALSE(r.estimated);
  EXPECT_EQ(r.reason, "the time limit was reached");
}

TEST(Region, ReportedWithEveryChosenLaw) {
  auto r =
      pipeline::run_solve({"t.yaml",
                           "name: t\nstates: [x1, x2]\n"
                           "H: \"x1^2/2 + x2^2/2\"\nJ: [[0, 1], [-1, 0]]\ng: [[0], [1]]\n"
                           "design:\n  R_d: [[0, 0], [0, 1]]\n  equilibrium: {x1: 1, x2: 0}\n"},
                          Deadline(30));
  ASSERT_TRUE(r.controller && r.controller->chosen);
  const auto& region = r.controller->equilibrium.region;
  ASSERT_TRUE(region.has_value());
  EXPECT_TRUE(region->estimated) << region->reason;
  EXPECT_GT(region->level, 0);
  ASSERT_EQ(region->boundary_point.size(), 2u);
  // The boundary point is on the level set H_d = H_d(x*) + c.
  const auto& e = r.controller->equilibrium;
  GiNaC::exmap at{{e.coordinates[0], region->boundary_point[0]},
                  {e.coordinates[1], region->boundary_point[1]}};
  double H0 = *expr::evaluate(r.controller->chosen->H_d, e.point);
  double H1 = *expr::evaluate(r.controller->chosen->H_d, at);
  EXPECT_NEAR(H1 - H0, region->level, 1e-4 * region->level);
}

}  // namespace
}  // namespace idapbc
