// Equilibrium assignment: Phi chosen (or given) so that x* is a strict
// minimum of H_d, or the honest reason why no Phi can do it.
#include <gtest/gtest.h>

#include "helpers.hpp"

namespace idapbc {
namespace {

// dx/dt = J grad H + g u with the second state actuated: H_a = Phi(x1).
std::string spec(const std::string& H, const std::string& eq, const std::string& phi = "") {
  return "name: t\nstates: [x1, x2]\n"
         "H: \"" + H + "\"\nJ: [[0, 1], [-1, 0]]\ng: [[0], [1]]\n"
         "design:\n  R_d: [[0, 0], [0, 1]]\n  equilibrium: " + eq + "\n" +
         (phi.empty() ? "" : "  Phi: \"" + phi + "\"\n");
}

control::Controller controller(const std::string& yaml) {
  auto r = pipeline::run_solve({"t.yaml", yaml}, Deadline(30));
  EXPECT_EQ(r.solution.status(), Status::solved);
  EXPECT_TRUE(r.controller.has_value());
  return *r.controller;
}

TEST(Equilibrium, ChoosesPhiForAStrictMinimum) {
  auto c = controller(spec("x1^2/2 + x2^2/2", "{x1: 1, x2: 0}"));
  const auto& e = c.equilibrium;
  ASSERT_TRUE(e.assignable) << e.reason;
  ASSERT_TRUE(c.chosen.has_value());
  EXPECT_TRUE(c.chosen->closed_loop_verified);
  ASSERT_EQ(e.a.size(), 1u);
  EXPECT_EQUIV(e.a[0], GiNaC::ex(-1));  // grad H(x*) = (1, 0) cancelled by a*grad xi
  EXPECT_TRUE(e.grad_zero && *e.grad_zero);
  EXPECT_TRUE(e.hessian_positive && *e.hessian_positive);
  ASSERT_EQ(e.eigenvalues.size(), 2u);
  EXPECT_GT(e.eigenvalues.front(), 0);
  // grad H_d vanishes at (1, 0) symbolically, checked here once more.
  GiNaC::symbol x1 = c.equilibrium.coordinates[0];
  GiNaC::symbol x2 = c.equilibrium.coordinates[1];
  GiNaC::exmap at{{x1, 1}, {x2, 0}};
  EXPECT_EQUIV(c.chosen->H_d.diff(x1).subs(at), GiNaC::ex(0));
  EXPECT_EQUIV(c.chosen->H_d.diff(x2).subs(at), GiNaC::ex(0));
}

TEST(Equilibrium, RestrictedHessianIndefiniteIsNotAssignable) {
  // Along x2 (which Phi(x1) cannot shape) H = -x2^2/2 is a maximum.
  auto c = controller(spec("x1^2/2 - x2^2/2", "{x1: 1, x2: 0}"));
  const auto& e = c.equilibrium;
  EXPECT_FALSE(e.assignable);
  EXPECT_FALSE(c.chosen.has_value());
  ASSERT_EQ(e.restricted_eigenvalues.size(), 1u);
  EXPECT_NEAR(e.restricted_eigenvalues[0], -1.0, 1e-12);
  EXPECT_NE(e.reason.find("negative eigenvalue -1"), std::string::npos) << e.reason;
  EXPECT_FALSE(c.general.u.empty());  // the general law (Phi free) is still there
}

TEST(Equilibrium, PointThatNoPhiMakesStationary) {
  // grad H = (0, 1) at (0, 1): the x2 component cannot be cancelled by Phi(x1).
  auto c = controller(spec("x1^2/2 + x2^2/2", "{x1: 0, x2: 1}"));
  EXPECT_FALSE(c.equilibrium.assignable);
  EXPECT_NE(c.equilibrium.reason.find("no Phi makes grad H_d vanish at x*"), std::string::npos)
      << c.equilibrium.reason;
}

TEST(Equilibrium, UsesTheSpecsPhiAndChecksIt) {
  auto good = controller(spec("x1^2/2 + x2^2/2", "{x1: 1, x2: 0}", "-(xi1 - 1) + 2*(xi1 - 1)^2"));
  EXPECT_TRUE(good.equilibrium.assignable) << good.equilibrium.reason;
  EXPECT_TRUE(good.equilibrium.user_Phi);
  ASSERT_TRUE(good.chosen.has_value());
  ASSERT_EQ(good.equilibrium.eigenvalues.size(), 2u);
  EXPECT_NEAR(good.equilibrium.eigenvalues[0], 1.0, 1e-9);  // d2/dx1^2: 1 + 4 = 5; d2/dx2^2: 1
  EXPECT_NEAR(good.equilibrium.eigenvalues[1], 5.0, 1e-9);
  // Without the linear term grad H_d(x*) = (1, 0): reported, no controller.
  auto bad = controller(spec("x1^2/2 + x2^2/2", "{x1: 1, x2: 0}", "(xi1 - 1)^2"));
  EXPECT_FALSE(bad.equilibrium.assignable);
  EXPECT_FALSE(bad.chosen.has_value());
  EXPECT_TRUE(bad.equilibrium.grad_zero && !*bad.equilibrium.grad_zero);
}

// Issue 12: a user's Phi that makes x* a saddle of H_d is no certificate (it was reported
// assigned, with hessian_positive false), and no law is offered for it.
TEST(Equilibrium, SaddleMakingPhiIsNotAssigned) {
  auto c = controller(spec("x1^2/2 + x2^2/2", "{x1: 0, x2: 0}", "-xi1^2"));
  EXPECT_FALSE(c.equilibrium.assignable);
  EXPECT_FALSE(c.chosen.has_value());
  ASSERT_TRUE(c.equilibrium.hessian_positive.has_value());
  EXPECT_FALSE(*c.equilibrium.hessian_positive);
  EXPECT_NE(c.equilibrium.reason.find("not positive definite"), std::string::npos) << c.equilibrium.reason;
}

// A Phi that leaves the Hessian singular (a flat direction) is not a strict minimum either.
TEST(Equilibrium, SingularHessianIsNotAssigned) {
  auto c = controller(spec("x1^2/2 + x2^2/2", "{x1: 0, x2: 0}", "-xi1^2/2"));
  EXPECT_FALSE(c.equilibrium.assignable);
  EXPECT_FALSE(c.chosen.has_value());
}

// kappa by the conditioning of the Hessian: where E already has a minimum along the
// invariant, kappa = 1 (nearest 1 among the near-best); an inertia wheel with a nearly
// singular M_d (issue 12) is assigned, proved exactly, and reported ill conditioned (its
// M_d^-1 has an eigenvalue of 1.3e4 that no Phi shapes).
TEST(Equilibrium, KappaByConditioning) {
  auto c = controller(spec("x1^2/2 + x2^2/2", "{x1: 1, x2: 0}"));
  ASSERT_TRUE(c.equilibrium.kappa.has_value());
  EXPECT_EQUIV(*c.equilibrium.kappa, GiNaC::ex(1));
  auto r = pipeline::run_solve(spec::read_source(IDAPBC_SOURCE_DIR "/tests/golden/trust/iwp_nearly_singular_md.yaml"),
                               Deadline(30));
  ASSERT_TRUE(r.controller.has_value());
  const auto& e = r.controller->equilibrium;
  ASSERT_TRUE(e.assignable) << e.reason;
  EXPECT_TRUE(e.hessian_exact);
  EXPECT_TRUE(e.ill_conditioned);
  ASSERT_EQ(r.controller->warnings.size(), 1u);
  EXPECT_EQ(r.controller->warnings[0].id, "ill_conditioned");
}

// A parameter called xi1 keeps its name; Phi's arguments are renamed instead.
TEST(Equilibrium, InvariantNamesNeverCollideWithTheSpecs) {
  std::string yaml = "name: t\nparameters: {xi1: 2}\nstates: [x1, x2]\nH: \"xi1*x1^2/2 + x2^2/2\"\n"
                     "J: [[0, 1], [-1, 0]]\ng: [[0], [1]]\ndesign:\n  R_d: [[0, 0], [0, 1]]\n"
                     "  equilibrium: {x1: 1, x2: 0}\n";
  auto c = controller(yaml);
  ASSERT_EQ(c.equilibrium.xi.size(), 1u);
  EXPECT_EQ(c.equilibrium.xi[0].get_name(), "xi_1");
  EXPECT_TRUE(c.equilibrium.assignable) << c.equilibrium.reason;
}

TEST(Equilibrium, PhiOfAStateIsABadSpec) {
  std::string msg = test::error_of([] {
    pipeline::run_solve({"t.yaml", spec("x1^2/2 + x2^2/2", "{x1: 1, x2: 0}", "xi1 + x2")}, Deadline(30));
  });
  EXPECT_EQ(msg,
            "t.yaml:9:9: error[phi_arguments]: 'Phi' must be a function of the invariants only, but it "
            "uses 'x2' (at /design/Phi); write it in xi1 and the parameters");
}

TEST(Equilibrium, NoEquilibriumGiven) {
  std::string yaml = "name: t\nstates: [x1, x2]\nH: \"x1^2/2 + x2^2/2\"\nJ: [[0, 1], [-1, 0]]\n"
                     "g: [[0], [1]]\ndesign:\n  R_d: [[0, 0], [0, 1]]\n";
  auto c = controller(yaml);
  EXPECT_FALSE(c.equilibrium.given);
  EXPECT_FALSE(c.equilibrium.assignable);
  EXPECT_EQ(c.equilibrium.reason, "no equilibrium given (design.equilibrium)");
}

}  // namespace
}  // namespace idapbc
