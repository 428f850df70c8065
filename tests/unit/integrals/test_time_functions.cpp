// Time functions (X tau = 1): angles and radii of rotations, eigen-directions of nodes, the
// sign of the discriminant judged at the parameters' values, and the invariants and
// particular solutions they give.
#include "helpers.hpp"
#include "idapbc/integrals/ansatz.hpp"
#include "idapbc/integrals/first_integrals.hpp"
#include "idapbc/integrals/time_functions.hpp"

using namespace idapbc;
using GiNaC::ex;

namespace {
GiNaC::symbol x("x"), y("y"), z("z"), n("n"), a("a"), B("B"), k("k");
const std::vector<GiNaC::symbol> xyz{x, y, z};

bool has_function(const std::vector<integrals::TimeFunction>& ts, const std::string& name) {
  for (const auto& t : ts)
    for (GiNaC::const_preorder_iterator it = t.psi.preorder_begin(); it != t.psi.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::function>(*it) && GiNaC::ex_to<GiNaC::function>(*it).get_name() == name)
        return true;
  return false;
}

// Every time function returned satisfies X psi = rate, X rate = 0, rate != 0.
void expect_checked(const integrals::Operator& op, const std::vector<integrals::TimeFunction>& ts) {
  for (const auto& t : ts) {
    EXPECT_TRUE(expr::vanishes(integrals::apply(op, t.psi, xyz) - t.rate)) << t.psi;
    EXPECT_TRUE(expr::vanishes(integrals::apply(op, t.rate, xyz))) << t.rate;
    EXPECT_FALSE(expr::vanishes(t.rate)) << t.psi;
    EXPECT_TRUE(expr::vanishes(integrals::apply(op, t.tau(), xyz) - 1)) << t.psi;
  }
}
}  // namespace

TEST(TimeFunctions, ShiftedRotationWithDriftGivesAnAngleInvariant) {
  // The characteristics are helices around x = -a, y = 0; the second invariant needs the angle.
  const integrals::Operator op{{-n * y, n * (x + a), -B}};
  const Deadline none;
  const auto ts = integrals::time_functions(op, xyz, none);
  expect_checked(op, ts);
  EXPECT_TRUE(has_function(ts, "atan"));
  bool found = false;
  for (const auto& inv : integrals::time_invariants(ts)) {
    if (!inv.value.has(z)) continue;
    EXPECT_TRUE(expr::vanishes(integrals::apply(op, inv.value, xyz))) << inv.value;
    found = true;
  }
  EXPECT_TRUE(found);
  const auto all = integrals::first_integrals({op}, xyz, 2, none);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(integrals::jacobian_rank({all[0].value, all[1].value}, xyz), 2u);
}

TEST(TimeFunctions, FocusGivesAngleAndRadius) {
  // alpha = -1, beta = 2: log of the radius grows at -2, the angle turns at a constant rate.
  const integrals::Operator op{{-x - 2 * y, 2 * x - y, 0}};
  const auto ts = integrals::time_functions(op, xyz, Deadline());
  expect_checked(op, ts);
  EXPECT_TRUE(has_function(ts, "atan"));
  EXPECT_TRUE(has_function(ts, "log"));
  bool found = false;
  for (const auto& inv : integrals::time_invariants(ts))
    if (inv.value.has(x) && inv.value.has(y)) {
      EXPECT_TRUE(expr::vanishes(integrals::apply(op, inv.value, xyz))) << inv.value;
      found = true;
    }
  EXPECT_TRUE(found);
}

TEST(TimeFunctions, NodeGivesEigenDirections) {
  // Eigenvalues 3 and 1, left eigenvectors (1, 1) and (1, -1): log(x + y)/3, log(x - y).
  const integrals::Operator op{{2 * x + y, x + 2 * y, 0}};
  const auto ts = integrals::time_functions(op, xyz, Deadline());
  expect_checked(op, ts);
  EXPECT_TRUE(has_function(ts, "log"));
  EXPECT_FALSE(has_function(ts, "atan"));
}

TEST(TimeFunctions, DiscriminantSignAtTheParameterValues) {
  // y d/dx + k x d/dy: a saddle for k > 0 (logarithms), a centre for k < 0 (an angle).
  const integrals::Operator op{{y, k * x, 0}};
  const std::vector<integrals::Operator> ops{op};
  auto atoms_have = [&](const GiNaC::exmap& values, const std::string& name) {
    for (const auto& e : integrals::time_atoms(ops, xyz, Deadline(), values))
      if (GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == name) return true;
    return false;
  };
  EXPECT_TRUE(atoms_have({}, "log"));  // random positive k
  EXPECT_FALSE(atoms_have({}, "atan"));
  EXPECT_TRUE(atoms_have({{k, -4}}, "atan"));
  EXPECT_FALSE(atoms_have({{k, 4}}, "atan"));
  expect_checked(op, integrals::time_functions(op, xyz, Deadline(), {{k, -4}}));
}

TEST(TimeFunctions, NoAffinePairNoAngles) {
  const integrals::Operator op{{x * y, y * y, 1}};
  const auto ts = integrals::time_functions(op, xyz, Deadline());
  expect_checked(op, ts);
  EXPECT_FALSE(has_function(ts, "atan"));
}

TEST(Ansatz, ArctangentAtom) {
  // x u_x + y u_y = atan(y/x): u = atan(y/x) log(x) (atan(y/x) is an invariant of the Euler field).
  const std::vector<integrals::Operator> ops{{{x, y, 0}}};
  const ex th = GiNaC::atan(y / x);
  auto u = integrals::ansatz_particular(ops, {th}, xyz, 2, Deadline(), true, {th, GiNaC::log(x)});
  ASSERT_TRUE(u);
  EXPECT_TRUE(expr::vanishes(integrals::apply(ops[0], *u, xyz) - th)) << *u;
}
