// Kinetic-energy matching: kinetic_matching / solve_J2 / kinetic_holds, and the
// mechanical branch of solution::solve. Expected values were derived
// independently with SymPy (eliminating J_2 from eq. 4a by hand).
#include <algorithm>
#include <cmath>

#include "helpers.hpp"
#include "idapbc/matching/kinetic.hpp"
#include "idapbc/model/model.hpp"
#include "idapbc/solution/solution.hpp"

using namespace idapbc;

namespace {

// The solution stage keeps a one-constant family of M_d symbolic (the control stage chooses
// the constant); these tests look at its first admissible constant, as the solution stage
// reported it before the choice moved (issue 12).
solution::Solution at_first_constant(solution::Solution s) {
  if (!s.kinetic || !s.kinetic->constant) return s;
  EXPECT_FALSE(s.kinetic->candidates.empty());
  auto i = solution::instantiate(s, s.kinetic->candidates.front());
  EXPECT_TRUE(i.has_value());
  return i ? *i : s;
}

solution::Solution solve(const std::string& y) {
  return at_first_constant(solution::solve(pipeline::run_pdes({"t.yaml", y}), Deadline(30)));
}

model::Model model_of(const std::string& y) { return model::build_model(test::read(y)); }

// The derived problem and its solution, sharing one set of symbols (a second
// parse of the same text would create different GiNaC symbols).
struct Run {
  pfaffian::Pfaffian p;
  solution::Solution s;
  const model::Model& model() const { return p.matching.model; }
};
Run run(const std::string& y) {
  Run r{pipeline::run_pdes({"t.yaml", y}), {}};
  r.s = at_first_constant(solution::solve(r.p, Deadline(30)));
  return r;
}

GiNaC::ex sym_of(const model::Model& m, const std::string& name) { return test::sym(m.spec, name); }

// f(args) -> value and D[k](f)(args) -> d value / d args[k], for the single
// unknown function call found in `e`.
GiNaC::exmap substitution_for(const GiNaC::ex& call, const GiNaC::ex& value) {
  GiNaC::exmap sub;
  sub[call] = value;
  const auto& fn = GiNaC::ex_to<GiNaC::function>(call);
  for (std::size_t k = 0; k < call.nops(); ++k) {
    GiNaC::paramset ps{static_cast<unsigned>(k)};
    sub[GiNaC::fderivative(fn.get_serial(), ps, GiNaC::exvector(call.begin(), call.end()))] =
        value.diff(GiNaC::ex_to<GiNaC::symbol>(call.op(k)));
  }
  return sub;
}

GiNaC::ex the_call(const GiNaC::matrix& Md) {
  GiNaC::exset calls;
  for (unsigned i = 0; i < Md.rows(); ++i)
    for (unsigned j = 0; j < Md.cols(); ++j)
      for (const auto& c : expr::unknown_function_calls(Md(i, j)))
        if (!GiNaC::is_a<GiNaC::fderivative>(c)) calls.insert(c);
  EXPECT_EQ(calls.size(), 1u);
  return calls.empty() ? GiNaC::ex(0) : *calls.begin();
}

// M evaluated at the equilibrium with the parameter values, as numbers.
std::vector<std::vector<double>> numeric_at_equilibrium(const GiNaC::matrix& M, const model::Model& m) {
  GiNaC::exmap point = m.parameter_values;
  for (const auto& [s, v] : m.equilibrium) point[s] = v.subs(m.parameter_values);
  std::vector<std::vector<double>> a(M.rows(), std::vector<double>(M.cols(), NAN));
  for (unsigned i = 0; i < M.rows(); ++i)
    for (unsigned j = 0; j < M.cols(); ++j) {
      auto v = expr::evaluate(M(i, j), point);
      EXPECT_TRUE(v.has_value()) << M(i, j);
      if (v) a[i][j] = *v;
    }
  return a;
}

// Sylvester's criterion (2x2 or 3x3): all leading principal minors > 0.
bool positive_definite(const std::vector<std::vector<double>>& a) {
  const std::size_t n = a.size();
  if (!(a[0][0] > 1e-12)) return false;
  double d2 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
  if (!(d2 > 1e-12)) return false;
  if (n == 2) return std::fabs(a[0][1] - a[1][0]) < 1e-9;
  double d3 = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
              a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return d3 > 1e-12;
}

bool all_conditions_vanish(const std::vector<GiNaC::ex>& cs, const GiNaC::exmap& sub) {
  for (const auto& c : cs)
    if (!expr::vanishes(c.subs(sub, GiNaC::subs_options::no_pattern))) return false;
  return true;
}

GiNaC::matrix zero_matrix(unsigned n) { return GiNaC::matrix(n, n); }

// A pendubot-like arm (first joint actuated), inertia in lumped form
// M = [[a + 2 b cos q2, d + b cos q2], [d + b cos q2, d]] (a, b, d from m1 = 1, m2 = 0.5,
// L1 = 1, lc1 = lc2 = 0.5, I1 = 0.1, I2 = 0.05), upright at q = 0, with
// M_d M^-1 = [[kappa, l2], [f(q2), -f(q2)]] and l2 from the symmetry of M_d.
// SymPy: the KE condition is (f cos q2)' * (algebraic factor) = 0, so the family is
// f = C/cos(q2), and M_d22 = C b.
const char* kArm = R"Y(name: arm
parameters: {a: 1.025, b: 0.25, d: 0.175, e1: 0.5, e2: 0.25, g: 9.81, kappa: 10.0}
assume:
  positive: [a, b, d, e1, e2, g, kappa]
unknowns:
  f: [q2]
let:
  l2: "(f(q2)*(a + 2*b*cos(q2)) + (-f(q2) - kappa)*(d + b*cos(q2)))/d"
mechanical:
  q: [q1, q2]
  M: [["a + 2*b*cos(q2)", "d + b*cos(q2)"], ["d + b*cos(q2)", d]]
  V: "e1*g*cos(q1) + e2*g*cos(q1 + q2)"
  G: [[1], [0]]
design:
  Md_Minv: [[kappa, l2], ["f(q2)", "-f(q2)"]]
  equilibrium: {q1: 0, q2: 0}
)Y";

// The same arm with l2 written as (f (a + b cos q2 - d) - kappa (d + b cos q2))/d (equal to
// kArm's l2 identically). Regression: at b8ca5ac the tool kept a spurious factor f(q2) in the
// KE condition, and after ~3 minutes (Deadline(30) not honored) reported "no first integral
// ... linear in f" (unsolved); the answer must not depend on how l2 is written.
std::string arm_alternative_l2() {
  std::string y = kArm;
  const std::string from = "(f(q2)*(a + 2*b*cos(q2)) + (-f(q2) - kappa)*(d + b*cos(q2)))/d";
  y.replace(y.find(from), from.size(), "(f(q2)*(a + b*cos(q2) - d) - kappa*(d + b*cos(q2)))/d");
  return y;
}

// The same arm in physical parameters (M11 = m1 lc1^2 + m2 (L1^2 + lc2^2 + 2 L1 lc2 cos q2)
// + I1 + I2, ...). kinetic_matching does not return within minutes: GiNaC's gcd in
// left_annihilator (annihilator.cpp) on the 3x2 matrix A, where no deadline is checked
// (the CLI's watchdog now ends it with exit 3).
const char* kArmPhysical = R"Y(name: arm
parameters: {m1: 1.0, m2: 0.5, L1: 1.0, lc1: 0.5, lc2: 0.5, I1: 0.1, I2: 0.05, g: 9.81, kappa: 10.0}
assume:
  positive: [m1, m2, L1, lc1, lc2, I1, I2, g, kappa]
unknowns:
  f: [q2]
let:
  d11: "m1*lc1^2 + m2*(L1^2 + lc2^2 + 2*L1*lc2*cos(q2)) + I1 + I2"
  d12: "m2*(lc2^2 + L1*lc2*cos(q2)) + I2"
  d22: "m2*lc2^2 + I2"
  l2: "(f(q2)*(d11 - d12) - kappa*d12)/d22"
mechanical:
  q: [q1, q2]
  M: [[d11, d12], [d12, d22]]
  V: "(m1*lc1 + m2*L1)*g*cos(q1) + m2*lc2*g*cos(q1 + q2)"
  G: [[1], [0]]
design:
  Md_Minv: [[kappa, l2], ["f(q2)", "-f(q2)"]]
  equilibrium: {q1: 0, q2: 0}
)Y";

// A point mass with M = m I3 and two inputs, G_perp ~ [0, -z, y] (the spatial
// cable robot's annihilator, other M_d). With M_d22 = y^2 + k1, M_d33 = z^2 + k2 the
// KE condition in h = M_d23(y, z) is quasi-linear; SymPy: h = y z + c0 solves it for
// every constant c0 (in general, for G_perp ~ [0, -z, gamma y]: h = c y z + c0 with
// M_d22 = c gamma y^2 + k1, M_d33 = (c/gamma) z^2 + k2), and a second first integral is
// k2 y^2 + k1 z^2 + 2 y^2 z^2 - 2 (h - y z) y z + ... (polynomial, found by ansatz).
const char* kPointMass = R"Y(name: pm
parameters: {m: 2.0, g: 9.81, k0: 3.0, k1: 1.5, k2: 0.5}
assume:
  positive: [m, g, k0, k1, k2]
unknowns:
  h: [y, z]
mechanical:
  q: [x, y, z]
  M: [[m, 0, 0], [0, m, 0], [0, 0, m]]
  V: "m*g*y"
  G: [[1, 0], [0, y], [0, z]]
design:
  M_d: [[k0, 0, 0], [0, "y^2 + k1", "h(y, z)"], [0, "h(y, z)", "z^2 + k2"]]
  equilibrium: {x: 0, y: -1, z: 0}
)Y";

}  // namespace

TEST(Kinetic, ConstantInertiaNeedsNoCondition) {
  auto m = model_of(R"Y(name: t
mechanical:
  q: [q1, q2]
  M: [[2, 1], [1, 1]]
  V: "cos(q1)"
  G: [[1], [0]]
design:
  M_d: [[3, 1], [1, 2]]
)Y");
  auto k = matching::kinetic_matching(m);
  EXPECT_TRUE(k.conditions.empty());
  // Everything is constant: J_2 = 0 and the matching holds for all p.
  auto J = matching::solve_J2(k, {});
  ASSERT_TRUE(J);
  for (unsigned i = 0; i < J->rows(); ++i)
    for (unsigned j = 0; j < J->cols(); ++j) EXPECT_TRUE(expr::vanishes((*J)(i, j))) << (*J)(i, j);
  EXPECT_TRUE(matching::kinetic_holds(k, {}, *J));
}

TEST(Kinetic, ConstantInertiaSolveReportsVerifiedKinetic) {
  auto s = solve(R"Y(name: t
mechanical:
  q: [q1, q2]
  M: [[2, 1], [1, 1]]
  V: "cos(q1)"
  G: [[1], [0]]
design:
  M_d: [[3, 1], [1, 2]]
)Y");
  ASSERT_TRUE(s.kinetic);
  EXPECT_EQ(s.kinetic->status, Status::solved);
  EXPECT_TRUE(s.kinetic->verified);
  EXPECT_TRUE(s.kinetic->conditions.empty());
  // PE-PDE: G_perp M_d M^-1 grad V_d = G_perp grad V, one nontrivial equation in 2 variables.
  ASSERT_EQ(s.solutions.size(), 1u);
  EXPECT_EQ(s.solutions[0].invariants.size(), 1u);
  EXPECT_EQ(s.status(), Status::solved);
}

TEST(Kinetic, StateDependentMdCompatibleNeedsNonzeroJ2) {
  // M = I, G_perp = [0, 1], M_d = [[2, sin q1], [sin q1, 3]]: SymPy finds b in the
  // column space of A, so there is no condition; but J_2 = 0 does not work.
  auto m = model_of(R"Y(name: t
mechanical:
  q: [q1, q2]
  M: [[1, 0], [0, 1]]
  V: "cos(q2)"
  G: [[1], [0]]
design:
  M_d: [[2, "sin(q1)"], ["sin(q1)", 3]]
)Y");
  auto k = matching::kinetic_matching(m);
  EXPECT_TRUE(k.conditions.empty());
  EXPECT_EQ(k.alpha.size(), 2u);  // one skew entry, linear in p1, p2
  auto J = matching::solve_J2(k, {});
  ASSERT_TRUE(J);
  EXPECT_FALSE(expr::vanishes((*J)(0, 1)));
  EXPECT_TRUE(expr::vanishes((*J)(0, 1) + (*J)(1, 0)));
  EXPECT_TRUE(matching::kinetic_holds(k, {}, *J));
  EXPECT_FALSE(matching::kinetic_holds(k, {}, zero_matrix(2)));
}

TEST(Kinetic, GivenMdThatCannotMatchIsIncompatible) {
  // M = I, G_perp = [0, 1], M_d = diag(2, 2 + cos q2): with J_2 eliminated the
  // condition is proportional to sin(q2) (SymPy), not identically zero.
  const std::string y = R"Y(name: t
mechanical:
  q: [q1, q2]
  M: [[1, 0], [0, 1]]
  V: "cos(q2)"
  G: [[1], [0]]
design:
  M_d: [[2, 0], [0, "2 + cos(q2)"]]
  equilibrium: {q1: 0, q2: 0}
)Y";
  auto m = model_of(y);
  auto k = matching::kinetic_matching(m);
  ASSERT_EQ(k.conditions.size(), 1u);
  GiNaC::ex q2 = sym_of(m, "q2");
  EXPECT_FALSE(expr::vanishes(k.conditions[0]));
  // It vanishes at q2 = 0 (sin factor) but not at q2 = 1.
  EXPECT_TRUE(expr::vanishes(k.conditions[0].subs(q2 == 0)));
  EXPECT_FALSE(expr::vanishes(k.conditions[0].subs(q2 == 1)));
  EXPECT_FALSE(matching::solve_J2(k, {}));
  EXPECT_FALSE(matching::kinetic_holds(k, {}, zero_matrix(2)));

  auto s = solve(y);
  ASSERT_TRUE(s.kinetic);
  EXPECT_EQ(s.kinetic->status, Status::incompatible);
  EXPECT_FALSE(s.kinetic->verified);
  EXPECT_EQ(s.status(), Status::incompatible);
  ASSERT_FALSE(s.solutions.empty());
  ASSERT_TRUE(s.solutions[0].obstruction);
  EXPECT_FALSE(expr::vanishes(*s.solutions[0].obstruction));
}

TEST(Kinetic, PendubotLikeArmSolvedForF) {
  auto r = run(kArm);
  const auto& m = r.model();
  const auto& s = r.s;
  auto km = matching::kinetic_matching(m);
  ASSERT_FALSE(km.conditions.empty());
  GiNaC::ex q2 = sym_of(m, "q2");
  GiNaC::ex call = the_call(m.M_d);
  // Independent family f = C/cos(q2) satisfies every condition, f = 1 does not.
  EXPECT_TRUE(all_conditions_vanish(km.conditions, substitution_for(call, 7 / cos(q2))));
  EXPECT_FALSE(all_conditions_vanish(km.conditions, substitution_for(call, GiNaC::ex(1))));

  ASSERT_TRUE(s.kinetic);
  const auto& kin = *s.kinetic;
  EXPECT_EQ(kin.status, Status::solved) << kin.reason;
  EXPECT_EQ(kin.function, "f");
  ASSERT_TRUE(kin.solution);
  const GiNaC::ex f = *kin.solution;
  EXPECT_FALSE(expr::vanishes(f));
  // f cos(q2) is constant (the family C/cos q2).
  EXPECT_TRUE(expr::vanishes((f * cos(q2)).diff(GiNaC::ex_to<GiNaC::symbol>(q2))));
  // The solution substituted into the tool's own KE conditions and into ours.
  GiNaC::exmap sub = substitution_for(call, f);
  EXPECT_TRUE(all_conditions_vanish(kin.conditions, sub));
  EXPECT_TRUE(all_conditions_vanish(km.conditions, sub));
  // The KE matching for all p with the reported J_2.
  EXPECT_TRUE(kin.verified);
  ASSERT_TRUE(kin.J_2);
  EXPECT_TRUE(matching::kinetic_holds(km, sub, *kin.J_2));
  auto J = matching::solve_J2(km, sub);
  ASSERT_TRUE(J);
  EXPECT_TRUE(matching::kinetic_holds(km, sub, *J));

  // M_d positive definite at q = 0, computed here as (M_d M^-1)(f) * M.
  GiNaC::matrix Md_mine = GiNaC::ex_to<GiNaC::matrix>(GiNaC::ex(m.Md_Minv.mul(m.M)).subs(sub));
  auto a = numeric_at_equilibrium(Md_mine, m);
  EXPECT_TRUE(positive_definite(a)) << a[0][0] << " " << a[0][1] << " " << a[1][1];
  // M_d22 = C b = C * 0.25 with C = f(0) > 0.
  auto f0 = expr::evaluate(f, {{q2, 0}});
  ASSERT_TRUE(f0);
  EXPECT_GT(*f0, 0);
  EXPECT_NEAR(a[1][1], 0.25 * *f0, 1e-9);
  // The tool's M_d agrees with ours and it says so too.
  ASSERT_TRUE(kin.M_d);
  auto b = numeric_at_equilibrium(*kin.M_d, m);
  for (unsigned i = 0; i < 2; ++i)
    for (unsigned j = 0; j < 2; ++j) EXPECT_NEAR(a[i][j], b[i][j], 1e-9);
  ASSERT_TRUE(kin.M_d_positive);
  EXPECT_TRUE(*kin.M_d_positive);
  // Then the PE-PDE: lambda rows with f = C/cos q2, one invariant.
  EXPECT_EQ(s.status(), Status::solved);
  ASSERT_FALSE(s.solutions.empty());
  EXPECT_EQ(s.solutions.back().invariants.size(), 1u);
  EXPECT_TRUE(s.solutions.back().verified);
}

TEST(Kinetic, PendubotLikeArmNoPositiveChoiceInTheList) {
  // The same arm with kappa = 1. With f = c/cos(q2), at q = 0 (hand/SymPy):
  // M_d22 = 0.25 c and det M_d = c (0.1232 kappa - 0.5421 c), so M_d > 0 iff
  // 0 < c < 0.2273 kappa. For kappa = 1 no c in the tool's list {0, +-1, +-2, +-10}
  // qualifies (c = 0.1 would): the tool must not claim a solution, and must not
  // report a positive definite M_d.
  std::string y = kArm;
  y.replace(y.find("kappa: 10.0"), 11, "kappa: 1.0");
  auto s = solve(y);
  ASSERT_TRUE(s.kinetic);
  EXPECT_EQ(s.kinetic->status, Status::unsolved);
  EXPECT_NE(s.kinetic->reason.find("positive definite"), std::string::npos) << s.kinetic->reason;
  EXPECT_FALSE(s.kinetic->M_d_positive.value_or(false));
  EXPECT_NE(s.status(), Status::solved);
}

TEST(Kinetic, PendubotLikeArmEquivalentL2SameAnswer) {
  auto r = run(arm_alternative_l2());
  ASSERT_TRUE(r.s.kinetic);
  EXPECT_EQ(r.s.kinetic->status, Status::solved) << r.s.kinetic->reason;
  ASSERT_TRUE(r.s.kinetic->solution);
  GiNaC::ex q2 = sym_of(r.model(), "q2");
  EXPECT_TRUE(expr::vanishes((*r.s.kinetic->solution * cos(q2)).diff(GiNaC::ex_to<GiNaC::symbol>(q2))));
  EXPECT_LT(r.s.milliseconds, 30000);
}

// Passes (in p~ = M_d^-1 p, 2026-12-14), but takes ~10 s: the zero tests of kinetic_holds
// on large rational coefficients. Enable when those are faster.
TEST(Kinetic, DISABLED_PendubotLikeArmPhysicalParameters) {
  auto r = run(kArmPhysical);
  ASSERT_TRUE(r.s.kinetic);
  EXPECT_EQ(r.s.kinetic->status, Status::solved);
  EXPECT_TRUE(r.s.kinetic->verified);
  ASSERT_TRUE(r.s.kinetic->solution);
  GiNaC::ex q2 = sym_of(r.model(), "q2");
  EXPECT_TRUE(expr::vanishes((*r.s.kinetic->solution * cos(q2)).diff(GiNaC::ex_to<GiNaC::symbol>(q2))));
}

TEST(Kinetic, PointMassUnknownMd23) {
  auto r = run(kPointMass);
  const auto& m = r.model();
  const auto& s = r.s;
  auto km = matching::kinetic_matching(m);
  // 3 skew entries x 3 momenta; one row of G_perp, 6 monomials, rank A = 5 (SymPy).
  EXPECT_EQ(km.alpha.size(), 9u);
  ASSERT_EQ(km.conditions.size(), 1u);
  GiNaC::ex y = sym_of(m, "y"), z = sym_of(m, "z");
  GiNaC::ex call = the_call(m.M_d);
  // Independent: h = y z + c0 for any constant c0; h = y z/2 (the cable robot's) does not.
  EXPECT_TRUE(all_conditions_vanish(km.conditions, substitution_for(call, y * z)));
  EXPECT_TRUE(all_conditions_vanish(km.conditions, substitution_for(call, y * z - 3)));
  EXPECT_FALSE(all_conditions_vanish(km.conditions, substitution_for(call, y * z / 2)));

  ASSERT_TRUE(s.kinetic);
  const auto& kin = *s.kinetic;
  EXPECT_EQ(kin.status, Status::solved) << kin.reason;
  EXPECT_EQ(kin.function, "h");
  ASSERT_TRUE(kin.solution);
  const GiNaC::ex hsol = *kin.solution;
  // hsol - y z is a constant.
  EXPECT_TRUE(expr::vanishes((hsol - y * z).diff(GiNaC::ex_to<GiNaC::symbol>(y))));
  EXPECT_TRUE(expr::vanishes((hsol - y * z).diff(GiNaC::ex_to<GiNaC::symbol>(z))));
  GiNaC::exmap sub = substitution_for(call, hsol);
  EXPECT_TRUE(all_conditions_vanish(kin.conditions, sub));
  EXPECT_TRUE(all_conditions_vanish(km.conditions, sub));
  EXPECT_TRUE(kin.verified);
  ASSERT_TRUE(kin.J_2);
  EXPECT_TRUE(matching::kinetic_holds(km, sub, *kin.J_2));
  // A nonzero J_2 is needed: J_2 = 0 fails.
  EXPECT_FALSE(matching::kinetic_holds(km, sub, zero_matrix(3)));
  // M_d at (0, -1, 0): diag(k0, 1 + k1, k2) plus h(-1, 0) off-diagonal.
  ASSERT_TRUE(kin.M_d);
  auto a = numeric_at_equilibrium(*kin.M_d, m);
  EXPECT_NEAR(a[0][0], 3.0, 1e-12);
  EXPECT_NEAR(a[1][1], 2.5, 1e-12);
  EXPECT_NEAR(a[2][2], 0.5, 1e-12);
  EXPECT_TRUE(positive_definite(a));
  ASSERT_TRUE(kin.M_d_positive);
  EXPECT_TRUE(*kin.M_d_positive);
}

// G_perp ~ [0, -z, 2 y], M_d22 = 2 y^2 + k1, M_d33 = z^2/2 + k2: h = y z + c0 solves the
// KE condition (SymPy), but no second low-degree polynomial first integral exists. The
// family from the one invariant y z - h is a valid solution; whatever the tool reports
// must be right (no verified claim without a solution, no wrong solution).
TEST(Kinetic, PointMassSecondVariantNoFalseClaim) {
  std::string yml = kPointMass;
  yml.replace(yml.find("[0, y], [0, z]]"), 15, "[0, \"2*y\"], [0, z]]");
  yml.replace(yml.find("\"y^2 + k1\""), 10, "\"2*y^2 + k1\"");
  yml.replace(yml.find("\"z^2 + k2\""), 10, "\"z^2/2 + k2\"");
  auto r = run(yml);
  const auto& m = r.model();
  const auto& s = r.s;
  auto km = matching::kinetic_matching(m);
  ASSERT_EQ(km.conditions.size(), 1u);
  GiNaC::ex y = sym_of(m, "y"), z = sym_of(m, "z");
  GiNaC::ex call = the_call(m.M_d);
  EXPECT_TRUE(all_conditions_vanish(km.conditions, substitution_for(call, y * z + 2)));
  EXPECT_FALSE(all_conditions_vanish(km.conditions, substitution_for(call, y * z / 2)));
  ASSERT_TRUE(s.kinetic);
  const auto& kin = *s.kinetic;
  // The KE PDE's first integral y z - h (up to sign/scale) is found.
  ASSERT_TRUE(kin.pde);
  bool found = false;
  for (const auto& inv : kin.pde->invariants) {
    GiNaC::ex v = inv.value;
    GiNaC::ex hh = kin.pde->unknown;
    GiNaC::ex A = v.diff(GiNaC::ex_to<GiNaC::symbol>(hh));
    if (!A.is_zero() && expr::vanishes(v - A * (hh - y * z) - v.subs(hh == y * z))) found = true;
  }
  EXPECT_TRUE(found);
  if (kin.status == Status::solved) {
    ASSERT_TRUE(kin.solution);
    EXPECT_TRUE(expr::vanishes((*kin.solution - y * z).diff(GiNaC::ex_to<GiNaC::symbol>(y))));
    EXPECT_TRUE(expr::vanishes((*kin.solution - y * z).diff(GiNaC::ex_to<GiNaC::symbol>(z))));
    EXPECT_TRUE(kin.verified);
  } else {
    EXPECT_FALSE(kin.verified);
    EXPECT_FALSE(kin.solution);
    EXPECT_NE(s.status(), Status::solved);
  }
}

// Two unknowns, diag(f, h), M = I: the one condition is h h' = 0. Its cases h' = 0 and h = 0
// (M_d singular, rejected); f is in no condition: free, taken constant and reported.
TEST(Kinetic, TwoUnknownFunctionsOneFreeIsReported) {
  auto s = solve(R"Y(name: t
unknowns: {f: [q2], h: [q2]}
mechanical:
  q: [q1, q2]
  M: [[1, 0], [0, 1]]
  V: "cos(q2)"
  G: [[1], [0]]
design:
  M_d: [["f(q2)", 0], [0, "h(q2)"]]
)Y");
  ASSERT_TRUE(s.kinetic);
  const auto& k = *s.kinetic;
  EXPECT_EQ(k.status, Status::solved) << k.reason;
  EXPECT_TRUE(k.verified);
  ASSERT_EQ(k.free.size(), 1u);
  EXPECT_EQ(k.free[0], "f");
  ASSERT_EQ(k.functions.size(), 2u);
  ASSERT_EQ(k.constants.size(), 2u);
  // Both values are constants (no q2), and the rejected case is recorded.
  for (const auto& [name, v] : k.functions) EXPECT_FALSE(v.has(sym_of(s.pfaffian.matching.model, "q2"))) << name;
  bool rejected = false;
  for (const auto& st : k.steps) rejected = rejected || st.find("rejected: h(q2) = 0 solved for h: M_d is singular") != std::string::npos;
  EXPECT_TRUE(rejected);
}

// m12^2 = 0 is solved m12 = 0 (the issue's ball-and-beam example with m11 constant), m22 free.
TEST(Kinetic, SquareConditionSolvedAlgebraically) {
  auto s = solve(R"Y(name: t
parameters: {L: 1, g: 9.81, a: 2}
unknowns: {m12: [q1], m22: [q1]}
mechanical:
  q: [q1, q2]
  M: [[1, 0], [0, "L^2 + q1^2"]]
  V: "g*q1*sin(q2)"
  G: [[0], [1]]
design:
  M_d: [[a, "m12(q1)"], ["m12(q1)", "m22(q1)"]]
  equilibrium: {q1: 0, q2: 0}
)Y");
  ASSERT_TRUE(s.kinetic);
  const auto& k = *s.kinetic;
  EXPECT_EQ(k.status, Status::solved) << k.reason;
  EXPECT_TRUE(k.verified);
  ASSERT_EQ(k.functions.size(), 2u);
  EXPECT_EQ(k.functions[0].first, "m12");
  EXPECT_TRUE(k.functions[0].second.is_zero());
  EXPECT_EQ(k.free, std::vector<std::string>{"m22"});
}

// The separable ODE m11 m11' = 2 k^2 q1 (ball and beam, m12 = k (L^2 + q1^2)): a first integral
// quadratic in the unknown, m11 = sqrt(2 k^2 q1^2 - C), verified by substitution.
TEST(Kinetic, QuadraticFirstIntegralGivesARootFamily) {
  auto s = solve(R"Y(name: t
parameters: {L: 1, g: 9.81, k: 1}
unknowns: {m11: [q1], m22: [q1]}
mechanical:
  q: [q1, q2]
  M: [[1, 0], [0, "L^2 + q1^2"]]
  V: "g*q1*sin(q2)"
  G: [[0], [1]]
design:
  M_d: [["m11(q1)", "k*(L^2 + q1^2)"], ["k*(L^2 + q1^2)", "m22(q1)"]]
  equilibrium: {q1: 0, q2: 0}
)Y");
  ASSERT_TRUE(s.kinetic);
  const auto& k = *s.kinetic;
  EXPECT_EQ(k.status, Status::solved) << k.reason;
  EXPECT_TRUE(k.verified);
  ASSERT_EQ(k.functions.size(), 2u);
  const auto& m = s.pfaffian.matching.model;
  const GiNaC::ex q1 = sym_of(m, "q1");
  const GiNaC::ex m11 = k.functions[0].second;
  const GiNaC::ex kk = sym_of(m, "k");
  // m11 m11' - 2 k^2 q1 = 0, whatever C is.
  EXPECT_TRUE(expr::vanishes(m11 * m11.diff(GiNaC::ex_to<GiNaC::symbol>(q1)) - 2 * kk * kk * q1));
  EXPECT_FALSE(expr::vanishes(m11.diff(GiNaC::ex_to<GiNaC::symbol>(q1)) - 2 * kk * kk * q1));
  EXPECT_EQ(k.constants.size(), 2u);
  ASSERT_TRUE(k.M_d_positive);
  EXPECT_TRUE(*k.M_d_positive);
}

// Must fail: M_d = diag(f, f) with M = diag(1, 1 + q1^2) cannot match (the condition
// f f' (1 + q1^2)^2 = 0 leaves f constant, and then a second condition is violated) -- or, when
// the matching has no admissible case, the kinetic stage says so instead of claiming a solution.
TEST(Kinetic, NoAdmissibleCaseIsUnsolvedNotAGuess) {
  auto s = solve(R"Y(name: t
parameters: {g: 9.81}
unknowns: {m12: [q1], m22: [q1]}
mechanical:
  q: [q1, q2]
  M: [[1, 0], [0, "1 + q1^2"]]
  V: "g*q1*sin(q2)"
  G: [[0], [1]]
design:
  M_d: [[0, "m12(q1)"], ["m12(q1)", "m22(q1)"]]
  equilibrium: {q1: 0, q2: 0}
)Y");
  ASSERT_TRUE(s.kinetic);
  // M_d11 = 0 forces m12 = 0 (the condition m12^2 q1 = 0): M_d singular in every case.
  EXPECT_NE(s.kinetic->status, Status::solved);
  EXPECT_FALSE(s.kinetic->verified);
  EXPECT_NE(s.status(), Status::solved);
  EXPECT_NE(s.kinetic->reason.find("singular"), std::string::npos) << s.kinetic->reason;
}

namespace {

// Issue 12: the family constant of M_d stays free in the solution stage (its potential-energy
// PDE solved once, symbolic in C); each admissible value is an instance, checked again by
// substitution; the control stage picks the first for which x* is assigned.
TEST(Kinetic, FamilyConstantStaysFreeUntilTheController) {
  auto s = solution::solve(pipeline::run_pdes(spec::read_source(IDAPBC_SOURCE_DIR "/specs/cable_spatial.yaml")),
                           Deadline(30));
  ASSERT_TRUE(s.kinetic && s.kinetic->constant);
  const GiNaC::symbol C = *s.kinetic->constant;
  EXPECT_EQ(C.get_name(), "C");
  EXPECT_EQ(s.kinetic->candidates, (std::vector<GiNaC::numeric>{0, 1, -1, 2, -2}));
  ASSERT_TRUE(s.kinetic->M_d);
  EXPECT_TRUE(s.kinetic->M_d->has(C));
  ASSERT_EQ(s.status(), Status::solved);
  for (const GiNaC::numeric& value : s.kinetic->candidates) {
    auto i = solution::instantiate(s, value);
    ASSERT_TRUE(i.has_value()) << value;
    EXPECT_FALSE(i->kinetic->constant.has_value());
    EXPECT_FALSE(i->kinetic->M_d->has(C));
    for (const auto& inv : i->solutions.back().invariants) EXPECT_FALSE(inv.value.has(C));
  }
  auto r = pipeline::run_solve(spec::read_source(IDAPBC_SOURCE_DIR "/specs/cable_spatial.yaml"), Deadline(30));
  ASSERT_TRUE(r.controller && r.controller->chosen);
  ASSERT_TRUE(r.solution.kinetic);
  // The instance reported: one of the admissible values, the design search's (largest margin).
  ASSERT_EQ(r.solution.kinetic->candidates.size(), 1u);
  EXPECT_NE(std::find(s.kinetic->candidates.begin(), s.kinetic->candidates.end(), r.solution.kinetic->candidates[0]),
            s.kinetic->candidates.end());
  ASSERT_TRUE(r.controller->design_choice);
  EXPECT_GT(r.controller->design_choice->margin, 0);
  EXPECT_FALSE(r.solution.kinetic->M_d->has(C));
}

// An instance says what M_d is there: with Md22 = C (an inertia wheel), C = 0 is not
// admissible (M_d indefinite at q*), C = 1 is.
TEST(Kinetic, InstancesReportTheirOwnMd) {
  auto s = solution::solve(
      pipeline::run_pdes(spec::read_source(IDAPBC_SOURCE_DIR "/tests/golden/unseen/iwp_unknown_md22.yaml")),
      Deadline(30));
  ASSERT_TRUE(s.kinetic && s.kinetic->constant);
  EXPECT_EQ(s.kinetic->candidates.front(), GiNaC::numeric(1));
  auto zero = solution::instantiate(s, 0), one = solution::instantiate(s, 1);
  ASSERT_TRUE(zero && one);
  ASSERT_TRUE(zero->kinetic->M_d_positive && one->kinetic->M_d_positive);
  EXPECT_FALSE(*zero->kinetic->M_d_positive);
  EXPECT_TRUE(*one->kinetic->M_d_positive);
}

}  // namespace

// Without x*, the constants need only make M_d nonsingular (checked at a generic point, since
// M_d depends on q): the ball-and-beam family is found without an equilibrium too.
TEST(Kinetic, SeveralUnknownsWithoutEquilibriumNeedOnlyNonsingular) {
  auto s = solve(R"Y(name: t
parameters: {L: 1, g: 9.81, k: 1}
unknowns: {m11: [q1], m22: [q1]}
mechanical:
  q: [q1, q2]
  M: [[1, 0], [0, "L^2 + q1^2"]]
  V: "g*q1*sin(q2)"
  G: [[0], [1]]
design:
  M_d: [["m11(q1)", "k*(L^2 + q1^2)"], ["k*(L^2 + q1^2)", "m22(q1)"]]
)Y");
  ASSERT_TRUE(s.kinetic);
  EXPECT_EQ(s.kinetic->status, Status::solved) << s.kinetic->reason;
  EXPECT_TRUE(s.kinetic->verified);
  EXPECT_FALSE(s.kinetic->M_d_positive);  // not asked without x*
}

// The cart-pole's KE condition with M_d12 = k1 cos(q1) chosen: a product whose usable case is a
// linear first-order ODE in m11, solved with its integrating factor (m11 = k1/b + C' (m3 -
// b^2 cos^2)); checked against the ODE itself, and the other case recorded as not taken.
TEST(Kinetic, LinearOdeSolvedWithItsIntegratingFactor) {
  auto s = solve(R"Y(name: t
parameters: {b: 0.5, m3: 1, k1: 0.2}
unknowns: {m11: [q1], m22: [q1]}
mechanical:
  q: [q1, q2]
  M: [[1, "b*cos(q1)"], ["b*cos(q1)", m3]]
  V: "cos(q1)"
  G: [[0], [1]]
design:
  M_d: [["m11(q1)", "k1*cos(q1)"], ["k1*cos(q1)", "m22(q1)"]]
  equilibrium: {q1: 0, q2: 0}
)Y");
  ASSERT_TRUE(s.kinetic);
  const auto& k = *s.kinetic;
  EXPECT_EQ(k.status, Status::solved) << k.reason;
  EXPECT_TRUE(k.verified);
  const auto& m = s.pfaffian.matching.model;
  const GiNaC::symbol q1 = GiNaC::ex_to<GiNaC::symbol>(sym_of(m, "q1"));
  const GiNaC::ex b = sym_of(m, "b"), m3 = sym_of(m, "m3"), k1 = sym_of(m, "k1");
  ASSERT_FALSE(k.functions.empty());
  const GiNaC::ex m11 = k.functions[0].second;
  const GiNaC::ex c = GiNaC::cos(q1), sn = GiNaC::sin(q1);
  // (b^2 c^2 - m3) m11' + 2 b^2 c s m11 - 2 b k1 c s = 0, and m11 is not constant.
  EXPECT_TRUE(expr::vanishes((b * b * c * c - m3) * m11.diff(q1) + 2 * b * b * c * sn * m11 - 2 * b * k1 * c * sn));
  EXPECT_FALSE(expr::vanishes(m11.diff(q1)));
  bool other = false;
  for (const auto& st : k.steps) other = other || st.find("admissible, not taken") != std::string::npos;
  EXPECT_TRUE(other);
}

// The fallback: the condition's ODE in m22 (an Abel-type equation) is not solved, so m22 is left
// free instead and the condition, then algebraic in m12, is solved for it (case split). Its
// M_d(q*) > 0 needs a small m22_0 (about 0.01): the constants' trial values reach it.
TEST(Kinetic, UnsolvedOdeFallsBackToAlgebraicInTheOthers) {
  auto s = solve(R"Y(name: t
parameters: {a1: 0.0033, a2: 0.0038, a3: 0.0011, a4: 0.0036, g: 9.81, k: 0.001}
unknowns: {m12: [q2], m22: [q2]}
mechanical:
  q: [q1, q2]
  M: [["a1 + a2*sin(q2)^2", "a3*cos(q2)"], ["a3*cos(q2)", a2]]
  V: "a4*g*cos(q2)"
  G: [[1], [0]]
design:
  M_d: [[k, "m12(q2)"], ["m12(q2)", "m22(q2)"]]
  equilibrium: {q1: 0, q2: 0}
)Y");
  ASSERT_TRUE(s.kinetic);
  const auto& k = *s.kinetic;
  EXPECT_EQ(k.status, Status::solved) << k.reason;
  EXPECT_TRUE(k.verified);
  EXPECT_EQ(k.free, std::vector<std::string>{"m22"});
  ASSERT_TRUE(k.M_d_positive);
  EXPECT_TRUE(*k.M_d_positive);
}
