// Model checks: decided cases are errors, undecidable ones warnings.
#include "helpers.hpp"

using namespace idapbc;

namespace {
std::string pch(const std::string& R, const std::string& extra = "") {
  return "name: a\nstates: [x1, x2]\nparameters: {r: 1, s: null}\nH: \"x1^2 + x2^2\"\n"
         "J: [[0, 1], [-1, 0]]\nR: " + R + "\ng: [[1], [0]]\n" + extra;
}
model::Model build(const std::string& y) { return model::build_model(test::read(y)); }
}  // namespace

TEST(Model, ValidConstantDamping) {
  model::Model m = build(pch("[[r, 0], [0, 0]]"));
  EXPECT_TRUE(m.diagnostics.warnings.empty());
  EXPECT_EQ(m.J_d, m.J);  // defaults
}

TEST(Model, NotPsdAtParameterValues) {
  EXPECT_EQ(test::error_of([] { build(pch("[[-r, 0], [0, 0]]")); }),
            "t.yaml:6:4: error[not_positive_semidefinite]: 'R' must be positive semidefinite, but at "
            "the parameter values it has the eigenvalue -1 (at /R)");
}

TEST(Model, UndecidableIsAWarning) {
  model::Model a = build(pch("[[s, 0], [0, 0]]"));  // parameter without value
  ASSERT_EQ(a.diagnostics.warnings.size(), 1u);
  EXPECT_EQ(a.diagnostics.warnings[0].id, "psd_undecided");
  model::Model b = build(pch("[[x1, 0], [0, 0]]"));  // state-dependent, no equilibrium
  ASSERT_EQ(b.diagnostics.warnings.size(), 1u);
  EXPECT_EQ(b.diagnostics.warnings[0].id, "psd_undecided");
}

TEST(Model, StateDependentCheckedAtEquilibrium) {
  EXPECT_NO_THROW(build(pch("[[x1, 0], [0, 0]]", "design:\n  equilibrium: {x1: 1, x2: 0}\n")));
  EXPECT_NE(test::error_of([] { build(pch("[[x1, 0], [0, 0]]", "design:\n  equilibrium: {x1: -1, x2: 0}\n")); })
                .find("at the equilibrium it has the eigenvalue -1"),
            std::string::npos);
}

TEST(Model, SkewSymmetryUpToTrigIdentities) {
  EXPECT_NO_THROW(build("name: a\nstates: [x1, x2]\nH: x1\nJ: [[0, \"sin(x1)^2\"], [\"cos(x1)^2 - 1\", 0]]\ng: [[1], [0]]\n"));
}

TEST(Model, RankOfStateDependentG) {
  EXPECT_EQ(test::error_of([] {
              build("name: a\nstates: [x1, x2, x3]\nH: x1\nJ: [[0,0,0],[0,0,0],[0,0,0]]\n"
                    "g: [[1, x1], [x2, \"x1*x2\"], [0, 0]]\n");
            }),
            "t.yaml:5:4: error[rank_deficient]: 'g' must have full column rank 2, but its rank is 1 (at /g)");
}

TEST(Model, MechanicalMdFromMdMinvMustBeSymmetric) {
  const char* y = R"Y(name: a
mechanical:
  q: [q1, q2]
  M: [[2, 1], [1, 1]]
  V: "cos(q1)"
  G: [[1], [0]]
design:
  Md_Minv: [[1, 0], [0, 2]]
)Y";
  EXPECT_NE(test::error_of([&] { build(y); }).find("error[not_symmetric]: 'M_d = Md_Minv*M' must be symmetric"),
            std::string::npos);
}
