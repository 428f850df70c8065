// The design search (design.tune, design.kappa) and the conditions of assignability: the
// choice certified, the impossible proved, the conditions stated in the design's constants.
#include <gtest/gtest.h>

#include "helpers.hpp"

namespace idapbc {
namespace {

// dx/dt = J grad H + g u with x2 actuated: H_a = Phi(x1), and the directions Phi cannot shape
// at x* = 0 are x2's, where H_d has the curvature of H.
std::string spec(const std::string& H, const std::string& parameters, const std::string& design = "") {
  return "name: t\nstates: [x1, x2]\nparameters: " + parameters + "\nH: \"" + H +
         "\"\nJ: [[0, 1], [-1, 0]]\ng: [[0], [1]]\n"
         "design:\n  R_d: [[0, 0], [0, 1]]\n  equilibrium: {x1: 0, x2: 0}\n" + design;
}

pipeline::Solved solve(const std::string& yaml) {
  auto r = pipeline::run_solve({"t.yaml", yaml}, Deadline(30));
  EXPECT_EQ(r.solution.status(), Status::solved);
  EXPECT_TRUE(r.controller.has_value());
  return r;
}

double value_of(const pipeline::Solved& r, const std::string& name) {
  for (const auto& p : r.solution.pfaffian.matching.model.spec.parameters)
    if (p.name == name && p.value) return p.value->to_double();
  ADD_FAILURE() << "no value for " << name;
  return 0;
}

// Curvature c - 1 along x2: assignable iff c > 1. Written c = 0.5; the search must find a c in
// the box, short, with the certificate, and every later output must use it.
TEST(Design, TuneFindsAValueAndItIsCertified) {
  auto r = solve(spec("x1^2/2 + (c - 1)*x2^2/2", "{c: 0.5}", "  tune: {c: [0, 3]}\n"));
  const auto& c = *r.controller;
  ASSERT_TRUE(c.design_choice);
  ASSERT_EQ(c.design_choice->values.size(), 1u);
  const double v = c.design_choice->values[0].second.to_double();
  EXPECT_GT(v, 1);
  EXPECT_LE(v, 3);
  EXPECT_EQ(c.design_choice->values[0].second, GiNaC::numeric(2));  // margin 1 from c = 2 on: the shortest
  EXPECT_TRUE(c.equilibrium.assignable) << c.equilibrium.reason;
  ASSERT_TRUE(c.chosen);
  EXPECT_TRUE(c.chosen->closed_loop_verified);
  EXPECT_TRUE(c.equilibrium.hessian_exact);
  EXPECT_DOUBLE_EQ(value_of(r, "c"), 2);  // the reported solution carries the value
  EXPECT_TRUE(r.complete(true));
}

// The same without tune: not assignable, and the condition says what to change.
TEST(Design, ConditionSaysWhatToChange) {
  auto r = solve(spec("x1^2/2 + (c - 1)*x2^2/2", "{c: 0.5}"));
  const auto& e = r.controller->equilibrium;
  EXPECT_FALSE(e.assignable);
  EXPECT_FALSE(e.proved);
  ASSERT_EQ(e.conditions.size(), 1u) << e.reason;
  EXPECT_EQ(e.conditions[0].relation, control::Condition::Relation::positive);
  EXPECT_EQ(e.conditions[0].bound, "c > 1");
  ASSERT_TRUE(e.conditions[0].holds);
  EXPECT_FALSE(*e.conditions[0].holds);
}

// No value can help: the curvature along x2 is zero for every c, and that is proved.
TEST(Design, NoValueWorksIsProved) {
  auto r = solve(spec("x1^2/2 + c*x2^3", "{c: 1}", "  tune: {c: [-1, 1]}\n"));
  const auto& c = *r.controller;
  EXPECT_FALSE(c.design_choice);
  EXPECT_FALSE(c.equilibrium.assignable);
  EXPECT_TRUE(c.equilibrium.proved) << c.equilibrium.reason;
  EXPECT_NE(c.equilibrium.reason.find("proved: "), std::string::npos) << c.equilibrium.reason;
  EXPECT_FALSE(c.chosen);
  EXPECT_FALSE(r.complete(true));
}

// Not proved, only searched: a box that misses the good values says so.
TEST(Design, NothingInTheBoxIsOnlySearched) {
  auto r = solve(spec("x1^2/2 + (c - 1)*x2^2/2", "{c: 0.5}", "  tune: {c: [-2, 0.9]}\n"));
  const auto& e = r.controller->equilibrium;
  EXPECT_FALSE(e.assignable);
  EXPECT_FALSE(e.proved);
  EXPECT_NE(e.reason.find("searched, not proved"), std::string::npos) << e.reason;
}

// design.kappa fixes the quadratic weight; too small a one is refused by the certificate.
TEST(Design, KappaIsTheUsers) {
  // H = x1^2/2 - x1^2 ... : the x1 direction needs kappa > 1 (H's curvature there is -1).
  auto big = solve(spec("-x1^2/2 + x2^2/2", "{c: 1}", "  kappa: 5\n"));
  ASSERT_TRUE(big.controller->equilibrium.kappa);
  EXPECT_EQUIV(*big.controller->equilibrium.kappa, GiNaC::ex(5));
  EXPECT_TRUE(big.controller->equilibrium.kappa_given);
  EXPECT_TRUE(big.controller->equilibrium.assignable) << big.controller->equilibrium.reason;
  auto small = solve(spec("-x1^2/2 + x2^2/2", "{c: 1}", "  kappa: 0.5\n"));
  EXPECT_FALSE(small.controller->equilibrium.assignable);
  EXPECT_FALSE(small.controller->chosen);
  EXPECT_NE(small.controller->equilibrium.reason.find("design.kappa"), std::string::npos)
      << small.controller->equilibrium.reason;
}

// Two constants, one of which does not matter: the search is over both, reproducibly.
TEST(Design, TwoConstantsTheSameChoiceEveryTime) {
  const std::string yaml = spec("x1^2/2 + (c - d^2)*x2^2/2", "{c: 0, d: 1}", "  tune: {c: [-1, 4], d: [-1, 1]}\n");
  auto a = solve(yaml), b = solve(yaml);
  ASSERT_TRUE(a.controller->design_choice && b.controller->design_choice);
  ASSERT_TRUE(a.controller->equilibrium.assignable) << a.controller->equilibrium.reason;
  const auto& va = a.controller->design_choice->values;
  const auto& vb = b.controller->design_choice->values;
  ASSERT_EQ(va.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(va[i].second, vb[i].second);
  EXPECT_GT(va[0].second.to_double() - va[1].second.to_double() * va[1].second.to_double(), 0);
}

TEST(Design, BadTuneAndKappaAreLocatedErrors) {
  auto err = [](const std::string& design) {
    return test::error_of([&] { test::read(spec("x1^2/2 + x2^2/2", "{c: 1}", design)); });
  };
  EXPECT_EQ(err("  tune: {x1: [0, 1]}\n"),
            "t.yaml:10:10: error[bad_value]: 'x1' under 'tune' must be a parameter, but it is a state (at /design/tune/x1)");
  EXPECT_EQ(err("  tune: {e: [0, 1]}\n").substr(0, 35), "t.yaml:10:10: error[unknown_symbol]");
  EXPECT_EQ(err("  tune: {c: [1]}\n"),
            "t.yaml:10:13: error[wrong_type]: the range of 'c' must be a list [lo, hi], not a list of 1 (at /design/tune/c)");
  EXPECT_EQ(err("  tune: {c: [2, 1]}\n"),
            "t.yaml:10:13: error[bad_value]: the range of 'c' must have lo < hi (at /design/tune/c)");
  EXPECT_EQ(err("  tune: {c: [0, x1]}\n"),
            "t.yaml:10:17: error[wrong_type]: the range of 'c' must be a number, not an expression (at /design/tune/c/1)");
  EXPECT_EQ(err("  kappa: -1\n"), "t.yaml:10:10: error[bad_value]: 'kappa' must be positive (at /design/kappa)");
}

}  // namespace
}  // namespace idapbc
