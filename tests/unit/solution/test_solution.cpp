// The solution stage: statuses, closure, compatibility, verification.
#include "helpers.hpp"
#include "idapbc/expr/parse.hpp"

using namespace idapbc;

namespace {
solution::Solution solve(const std::string& y) {
  return solution::solve(pipeline::run_pdes({"t.yaml", y}), Deadline(30));
}
}  // namespace

TEST(Solve, LinearTwoVariables) {
  auto s = solve("name: t\npde:\n  variables: [x, y]\n  equations:\n    - coefficients: [x, y]\n      rhs: \"x*y\"\n");
  ASSERT_EQ(s.solutions.size(), 1u);
  const auto& r = s.solutions[0];
  EXPECT_EQ(r.status, Status::solved);
  EXPECT_TRUE(r.verified);
  ASSERT_EQ(r.invariants.size(), 1u);
  ASSERT_TRUE(r.particular);
  GiNaC::symbol x = r.variables[0], y = r.variables[1];
  EXPECT_TRUE(expr::vanishes(x * r.particular->diff(x) + y * r.particular->diff(y) - x * y));
}

TEST(Solve, IncompatibleCommutingOperators) {
  // u_x = y, u_y = 0: [d/dx, d/dy] = 0 but d/dx(0) - d/dy(y) = -1.
  auto s = solve("name: t\npde:\n  variables: [x, y]\n  equations:\n"
                 "    - coefficients: [1, 0]\n      rhs: y\n    - coefficients: [0, 1]\n      rhs: 0\n");
  EXPECT_EQ(s.status(), Status::incompatible);
  ASSERT_TRUE(s.solutions[0].obstruction);
  EXPECT_TRUE(expr::vanishes(*s.solutions[0].obstruction + 1) || expr::vanishes(*s.solutions[0].obstruction - 1));
}

TEST(Solve, ClosureNotEquationCount) {
  // d/dx + y d/dz and d/dy do not commute: the closure has rank 3, no invariants.
  auto s = solve("name: t\npde:\n  variables: [x, y, z]\n  equations:\n"
                 "    - coefficients: [1, 0, y]\n      rhs: 0\n    - coefficients: [0, 1, 0]\n      rhs: 0\n");
  EXPECT_EQ(s.solutions[0].closure_rank, 3u);
  EXPECT_EQ(s.solutions[0].expected_invariants, 0u);
  EXPECT_EQ(s.status(), Status::solved);  // u = const
}

TEST(Solve, QuasiLinearIsImplicit) {
  auto s = solve("name: t\npde:\n  variables: [x, y]\n  equations:\n    - coefficients: [1, u]\n      rhs: 0\n");
  const auto& r = s.solutions[0];
  EXPECT_TRUE(r.implicit);
  EXPECT_EQ(r.status, Status::solved);
  EXPECT_EQ(r.invariants.size(), 2u);
  EXPECT_NE(solution::general_solution(r).find("= 0"), std::string::npos);
}

TEST(Solve, UnknownFunctionsAreUnsolvedNotGuessed) {
  auto s = solve("name: t\nunknowns: {f: [x]}\npde:\n  variables: [x, y]\n  equations:\n"
                 "    - coefficients: [\"f(x)\", 1]\n      rhs: 0\n");
  EXPECT_EQ(s.status(), Status::unsolved);
  EXPECT_TRUE(s.solutions[0].invariants.empty());
}

TEST(Solve, PartialWhenNoElementaryIntegral) {
  // u_x + tan(x) u_y + y u_z = cos(x): the second invariant needs int log(cos x).
  auto s = solve("name: t\npde:\n  variables: [x, y, z]\n  equations:\n"
                 "    - coefficients: [1, \"tan(x)\", y]\n      rhs: \"cos(x)\"\n");
  EXPECT_EQ(s.status(), Status::partial);
  EXPECT_TRUE(s.solutions[0].verified);
}

TEST(Solve, TimeoutIsReported) {
  auto p = pipeline::run_pdes({"t.yaml", "name: t\npde:\n  variables: [x, y, z]\n  equations:\n"
                                         "    - coefficients: [1, \"tan(x)\", y]\n      rhs: \"cos(x)\"\n"});
  Deadline past(1e-9);
  auto s = solution::solve(p, past);
  EXPECT_TRUE(s.timed_out());
}

// Regression: a particular solution that is a sum with a leading minus was
// printed as "Phi(...) - a - b" instead of "Phi(...) - (a + b)".
TEST(Regression, GeneralSolutionSubtractsWholeSum) {
  auto s = solve("name: t\npde:\n  variables: [x, y]\n  equations:\n    - coefficients: [1, 1]\n      rhs: \"-u - x*y\"\n");
  const auto& r = s.solutions[0];
  ASSERT_EQ(r.status, Status::solved);
  std::string g = solution::general_solution(r);
  // Parse back with Phi replaced by 0: must equal the particular solution.
  auto p = pipeline::run_pdes({"t.yaml", "name: t\npde:\n  variables: [x, y]\n  equations:\n    - coefficients: [1, 1]\n      rhs: \"0\"\n"});
  std::string expr_text = g;
  std::size_t at = expr_text.find("Phi(x - y)");
  ASSERT_NE(at, std::string::npos) << g;
  expr_text.replace(at, 10, "0");
  GiNaC::ex back = expr::parse(expr_text, p.matching.model.spec.symbols, {"g", 1, 1, ""});
  GiNaC::exmap same;
  for (std::size_t i = 0; i < r.variables.size(); ++i)
    same[p.matching.model.spec.symbols.find(r.variables[i].get_name())->value] = r.variables[i];
  EXPECT_TRUE(expr::vanishes(back.subs(same) - *r.particular)) << g;
}
