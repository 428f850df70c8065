// The kinetic-energy ODEs a substitution makes linear (lib/solution/src/ke_system.hpp,
// ode_by_substitution): each family returned is checked by substitution into its ODE, for a
// symbolic constant; ODEs outside the classes give nothing.
#include "ke_system.hpp"

#include "helpers.hpp"

using namespace idapbc;
using GiNaC::ex;
using GiNaC::symbol;

namespace {

// P u' = R(u) as the PDE record the kinetic stage builds.
matching::Pde ode(const symbol& x, const symbol& u, const ex& P, const ex& R) {
  matching::Pde p;
  p.unknown = u;
  p.variables = {x};
  p.coefficients = {P};
  p.rhs = R;
  return p;
}

// The family's value solves P u' = R(u) for every constant C (and both branches).
void expect_solves(const matching::Pde& p, const symbol& u, const solution::ke::FamilyForm& f) {
  const symbol C("C");
  const symbol& x = p.variables.front();
  for (int sign : {1, -1}) {
    const ex v = solution::ke::family_value(f, C, sign);
    EXPECT_FALSE(v.has(u));
    const ex residual = p.coefficients.front() * v.diff(x) - p.rhs.subs(u == v);
    EXPECT_TRUE(expr::vanishes(residual)) << v << " in " << p.coefficients.front() << " u' = " << p.rhs;
  }
}

}  // namespace

TEST(KineticOde, LinearWithItsIntegratingFactor) {
  symbol x("x"), u("u");
  const auto p = ode(x, u, x, 2 * u + x * x * x);  // x u' = 2 u + x^3
  const auto f = solution::ke::ode_by_substitution(p, u);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->power, 1);
  expect_solves(p, u, *f);
}

TEST(KineticOde, BernoulliBecomesLinear) {
  symbol x("x"), u("u");
  const auto p2 = ode(x, u, 1, u + x * u * u);  // u' = u + x u^2 (n = 2: v = 1/u)
  const auto f2 = solution::ke::ode_by_substitution(p2, u);
  ASSERT_TRUE(f2);
  EXPECT_EQ(f2->power, -1);
  expect_solves(p2, u, *f2);
  const auto p3 = ode(x, u, x, u + GiNaC::pow(u, 3) * GiNaC::cos(x));  // x u' = u + cos(x) u^3 (by parts)
  const auto f3 = solution::ke::ode_by_substitution(p3, u);
  ASSERT_TRUE(f3);
  expect_solves(p3, u, *f3);
  const auto q3 = ode(x, u, x, u - x * x * GiNaC::pow(u, 3));  // x u' = u - x^2 u^3 (n = 3: v = u^-2)
  const auto g3 = solution::ke::ode_by_substitution(q3, u);
  ASSERT_TRUE(g3);
  EXPECT_EQ(g3->power, -2);
  expect_solves(q3, u, *g3);
  const auto m = ode(x, u, GiNaC::pow(GiNaC::cos(x), 2), GiNaC::sin(x) / u);  // cos^2 u' = sin/u (n = -1)
  const auto fm = solution::ke::ode_by_substitution(m, u);
  ASSERT_TRUE(fm);
  EXPECT_EQ(fm->power, 2);
  expect_solves(m, u, *fm);
}

TEST(KineticOde, RiccatiWithAConstantSolution) {
  symbol x("x"), u("u"), a("a");
  const auto p = ode(x, u, x, u * u - a * a);  // x u' = u^2 - a^2: u = a solves it
  const auto f = solution::ke::ode_by_substitution(p, u);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->power, -1);
  EXPECT_FALSE(f->shift.is_zero());
  expect_solves(p, u, *f);
}

// Not in the classes: a Riccati equation without a known solution (Airy's), a non-polynomial
// right side, and a coefficient of u' that holds u.
TEST(KineticOde, OutsideTheClassesNothingIsReturned) {
  symbol x("x"), u("u");
  EXPECT_FALSE(solution::ke::ode_by_substitution(ode(x, u, 1, u * u + x), u));
  EXPECT_FALSE(solution::ke::ode_by_substitution(ode(x, u, 1, GiNaC::sin(u)), u));
  EXPECT_FALSE(solution::ke::ode_by_substitution(ode(x, u, u, x), u));
  EXPECT_FALSE(solution::ke::ode_by_substitution(ode(x, u, 1, 1 / (1 + u)), u));
}

// A first-order linear system of kinetic-energy ODEs in two unknowns (solve_system directly,
// on the model of a spec whose M_d holds them): solved by the first integrals of its
// characteristic PDE, each condition verified by substitution.
namespace {

struct SystemCase {
  model::Model model;
  std::vector<solution::ke::Unknown> unknowns;
};

SystemCase two_unknowns() {
  const std::string yaml = R"Y(
name: two_unknowns
parameters: {g: 1}
unknowns: {m11: [q2], m12: [q2]}
mechanical:
  q: [q1, q2]
  M: [[1, 0], [0, 1]]
  V: "g*cos(q2)"
  G: [[1], [0]]
design:
  M_d: [["m11(q2)", "m12(q2)"], ["m12(q2)", "1"]]
  equilibrium: {q1: 0, q2: 0}
)Y";
  SystemCase c{pipeline::run_pdes({"t.yaml", yaml}).matching.model, {}};
  for (const auto& name : {"m11", "m12"})
    for (const ex& call : expr::unknown_function_calls(c.model.M_d(0, 1) + c.model.M_d(0, 0)))
      if (GiNaC::ex_to<GiNaC::function>(call).get_name() == name) {
        solution::ke::Unknown u{call, name, {}};
        u.args.push_back(GiNaC::ex_to<symbol>(call.op(0)));
        c.unknowns.push_back(u);
      }
  return c;
}

ex d(const ex& call) { return call.diff(GiNaC::ex_to<symbol>(call.op(0))); }

}  // namespace

TEST(KineticOde, FirstOrderLinearSystemInTwoUnknowns) {
  SystemCase c = two_unknowns();
  ASSERT_EQ(c.unknowns.size(), 2u);
  const ex m11 = c.unknowns[0].call, m12 = c.unknowns[1].call;
  const symbol q2 = c.unknowns[0].args.front();
  // Coupled: m11' = m12 + m11 and m12' = m11 - m12 (neither condition holds one unknown alone).
  const std::vector<ex> conditions{d(m11) - m12 - m11, d(m12) - m11 + m12};
  expr::SymbolTable table = c.model.spec.symbols;
  const auto sys = solution::ke::solve_system(conditions, c.unknowns, c.model, table, Deadline(30));
  ASSERT_TRUE(sys.reason.empty()) << sys.reason;
  ASSERT_EQ(sys.values.size(), 2u);
  for (const auto& cond : conditions)
    EXPECT_TRUE(expr::vanishes(cond.subs(sys.substitution, GiNaC::subs_options::no_pattern)));
  for (const auto& [name, v] : sys.values) EXPECT_TRUE(expr::unknown_function_calls(v).empty()) << name << " = " << v;
  EXPECT_TRUE(sys.free.empty());  // both determined (up to the constants), none left free
  EXPECT_GE(sys.constants.size(), 2u);
}

// A system whose first integrals are not solvable for the unknowns step by step stays honest:
// either solved and verified, or a reason, never a wrong claim.
TEST(KineticOde, NonlinearSystemIsSolvedOrHonestlyNot) {
  SystemCase c = two_unknowns();
  const ex m11 = c.unknowns[0].call, m12 = c.unknowns[1].call;
  const std::vector<ex> conditions{d(m11) - m12 * m12, d(m12) - m11 * m12};
  expr::SymbolTable table = c.model.spec.symbols;
  const auto sys = solution::ke::solve_system(conditions, c.unknowns, c.model, table, Deadline(30));
  if (sys.reason.empty()) {
    for (const auto& cond : conditions)
      EXPECT_TRUE(expr::vanishes(cond.subs(sys.substitution, GiNaC::subs_options::no_pattern)));
  }
}

// An exact equation whose first integral is quadratic in the unknown (with a linear term):
// (2 x m11 + 1) + (x^2 + 2 m11) m11' = 0 has x^2 m11 + x + m11^2 = C; both roots are tried.
TEST(KineticOde, ExactEquationWithAQuadraticIntegral) {
  SystemCase c = two_unknowns();
  const ex m11 = c.unknowns[0].call;
  const symbol q2 = c.unknowns[0].args.front();
  const std::vector<ex> conditions{(2 * q2 * m11 + 1) + (q2 * q2 + 2 * m11) * d(m11)};
  expr::SymbolTable table = c.model.spec.symbols;
  const auto sys = solution::ke::solve_system(conditions, c.unknowns, c.model, table, Deadline(30));
  ASSERT_TRUE(sys.reason.empty()) << sys.reason;
  EXPECT_TRUE(expr::vanishes(conditions.front().subs(sys.substitution, GiNaC::subs_options::no_pattern)));
  EXPECT_EQ(sys.free, std::vector<std::string>{"m12"});
}

// A repeated eigenvalue with a full eigenspace (A = a I, a diagonal system) gives both first
// integrals from the left eigenspace's basis; a Jordan block (m11' = m12, m12' = 0 has A
// nilpotent) is left to the general machinery, and either way the result is verified.
TEST(KineticOde, RepeatedEigenvalueAndJordanBlock) {
  SystemCase c = two_unknowns();
  const ex m11 = c.unknowns[0].call, m12 = c.unknowns[1].call;
  for (const auto& conditions : {std::vector<ex>{d(m11) - 2 * m11, d(m12) - 2 * m12},
                                 std::vector<ex>{d(m11) - m12, d(m12)}}) {
    expr::SymbolTable table = c.model.spec.symbols;
    const auto sys = solution::ke::solve_system(conditions, c.unknowns, c.model, table, Deadline(30));
    ASSERT_TRUE(sys.reason.empty()) << sys.reason;
    for (const auto& cond : conditions)
      EXPECT_TRUE(expr::vanishes(cond.subs(sys.substitution, GiNaC::subs_options::no_pattern)));
    EXPECT_TRUE(sys.free.empty());
  }
}
