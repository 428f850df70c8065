// The expression parser: values, precedence, and every error with its column.
#include "helpers.hpp"
#include "idapbc/expr/parse.hpp"

using namespace idapbc;

namespace {

struct Fixture : ::testing::Test {
  expr::SymbolTable t;
  GiNaC::symbol x, y, theta;
  void SetUp() override {
    SourceLocation w{"t.yaml", 1, 1, "/states"};
    x = t.declare_symbol("x", expr::NameKind::state, w);
    y = t.declare_symbol("y", expr::NameKind::state, w);
    theta = t.declare_symbol("theta", expr::NameKind::state, w);
    t.declare_function("lam", 1, w);
    t.declare_let("s", x + y, w);
  }
  // A second unknown function, of two arguments.
  void w2() { t.declare_function("F2", 2, {"t.yaml", 1, 1, "/unknowns"}); }
  GiNaC::ex p(const std::string& s) { return expr::parse(s, t, {"t.yaml", 5, 10, "/H"}); }
  std::string err(const std::string& s) {
    return test::error_of([&] { p(s); });
  }
};

}  // namespace

TEST_F(Fixture, PrecedenceAndAssociativity) {
  EXPECT_EQUIV(p("1 + 2*x^2"), 1 + 2 * GiNaC::pow(x, 2));
  EXPECT_EQUIV(p("-x^2"), -GiNaC::pow(x, 2));
  EXPECT_EQUIV(p("2^3^2"), GiNaC::numeric(512));
  EXPECT_EQUIV(p("x/y/2"), x / y / 2);
  EXPECT_EQUIV(p("x^-1"), 1 / x);
  EXPECT_EQUIV(p("(x+y)*(x-y)"), x * x - y * y);
}

TEST_F(Fixture, DecimalsAreExact) {
  EXPECT_EQ(p("0.1"), GiNaC::numeric(1, 10));
  EXPECT_EQ(p("9.81"), GiNaC::numeric(981, 100));
  EXPECT_EQ(p("1e-3"), GiNaC::numeric(1, 1000));
  EXPECT_EQ(p("2.5E2"), GiNaC::numeric(250));
}

TEST_F(Fixture, FunctionsConstantsLetsAndUnknowns) {
  EXPECT_EQUIV(p("sin(theta)^2 + cos(theta)^2"), GiNaC::ex(1));
  EXPECT_EQUIV(p("Pi"), GiNaC::Pi);
  EXPECT_EQUIV(p("s^2"), GiNaC::pow(x + y, 2));
  EXPECT_EQUIV(p("sqrt(4)"), GiNaC::ex(2));
  GiNaC::ex l = p("lam(x)");
  EXPECT_TRUE(GiNaC::is_a<GiNaC::function>(l));
  EXPECT_EQUIV(p("lam(x) - lam(x)"), GiNaC::ex(0));
  EXPECT_FALSE(expr::vanishes(p("lam(x) - lam(y)")));
}

TEST_F(Fixture, UnknownSymbolColumnAndSuggestion) {
  EXPECT_EQ(err("x + thta"),
            "t.yaml:5:14: error[unknown_symbol]: 'thta' is not declared (at /H); did you mean 'theta'?");
}

TEST_F(Fixture, SyntaxErrors) {
  EXPECT_EQ(err("x +"), "t.yaml:5:13: error[expression_syntax]: unexpected end of expression (at /H)");
  EXPECT_EQ(err("(x + y"), "t.yaml:5:10: error[expression_syntax]: unbalanced '(': missing ')' (at /H)");
  EXPECT_EQ(err("x ** 2"),
            "t.yaml:5:12: error[expression_syntax]: '**' is not an operator; write powers with '^' (at /H)");
  EXPECT_EQ(err("x $ 2"), "t.yaml:5:12: error[expression_syntax]: unexpected character '$' in expression (at /H)");
  EXPECT_EQ(err(""), "t.yaml:5:10: error[expression_syntax]: empty expression (at /H)");
  EXPECT_EQ(err("x y"), "t.yaml:5:12: error[expression_syntax]: unexpected 'y' (at /H)");
}

TEST_F(Fixture, FunctionErrors) {
  EXPECT_EQ(err("sinn(x)"), "t.yaml:5:10: error[unknown_function]: unknown function 'sinn' (at /H); did you mean 'sin'?");
  EXPECT_EQ(err("sin(x, y)"), "t.yaml:5:10: error[arity]: 'sin' takes 1 argument, got 2 (at /H)");
  EXPECT_EQ(err("lam(x, y)"), "t.yaml:5:10: error[arity]: 'lam' takes 1 argument, got 2 (at /H)");
  EXPECT_EQ(err("x(2)"), "t.yaml:5:10: error[not_a_function]: 'x' is not a function (at /H)");
  EXPECT_EQ(err("sin + 1"), "t.yaml:5:10: error[missing_arguments]: function 'sin' must be called with its arguments (at /H)");
}

TEST_F(Fixture, MathErrors) {
  EXPECT_EQ(err("1/(x - x)"), "t.yaml:5:11: error[division_by_zero]: division by zero (at /H)");
  EXPECT_EQ(err("0^(-1)"), "t.yaml:5:11: error[division_by_zero]: division by zero (at /H)");
  EXPECT_EQ(err("log(0)"), "t.yaml:5:10: error[undefined_value]: log(0) is undefined (at /H)");
}

TEST_F(Fixture, LimitsRefuseQuickly) {
  EXPECT_EQ(err("x^(10^10)"),
            "t.yaml:5:12: error[exponent_too_large]: the exponent 10000000000 is larger than the limit 100 (at /H)");
  std::string deep = std::string(5000, '(') + "x" + std::string(5000, ')');
  EXPECT_EQ(test::error_of([&] { p(deep); }).find("error[expression_too_deep]") != std::string::npos, true);
  EXPECT_NE(err(std::string(2000, '9')).find("error[number_too_long]"), std::string::npos);
}

// Issue 6 (fuzzing): nested numeric powers computed numbers of millions of
// digits before any limit looked (tests/fuzz/expr/nested_numeric_powers).
TEST_F(Fixture, Issue6NestedNumericPowersRefusedBeforeComputing) {
  EXPECT_EQ(err("((((99^100)^100)^100)^100)"),
            "t.yaml:5:21: error[number_too_long]: a number has more than 2000 digits (at /H)");
  EXPECT_EQ(err("(99^100*x)^100").find("error[number_too_long]") != std::string::npos, true);
  EXPECT_EQUIV(p("(2*x)^100"), GiNaC::pow(2, 100) * GiNaC::pow(x, 100));
  EXPECT_EQUIV(p("(99^100)^(1/2)"), GiNaC::pow(99, 50));
  // Products multiply numbers too (tests/fuzz/expr/product_of_big_powers).
  EXPECT_EQ(err("9999999999^100*(x + 9999999999^100)*10^100"),
            "t.yaml:5:45: error[number_too_long]: a number has more than 2000 digits (at /H)");
  const std::string nines(1000, '9');
  EXPECT_EQUIV(p(nines + "e1000*x/" + nines), GiNaC::pow(10, 1000) * x);
  EXPECT_EQUIV(p("(9999999999^100)^2/9999999999^100/9999999999^100"), GiNaC::ex(1));
}

TEST(SymbolTable, DuplicatesAndReserved) {
  expr::SymbolTable t;
  t.declare_symbol("x", expr::NameKind::state, {"t.yaml", 2, 3, "/states/0"});
  EXPECT_EQ(test::error_of([&] { t.declare_symbol("x", expr::NameKind::parameter, {"t.yaml", 4, 5, "/parameters/x"}); }),
            "t.yaml:4:5: error[duplicate_name]: 'x' is already declared as a state (line 2) (at /parameters/x)");
  EXPECT_EQ(test::error_of([&] { t.declare_symbol("sin", expr::NameKind::parameter, {"t.yaml", 1, 1, "/p"}); }),
            "t.yaml:1:1: error[reserved_name]: 'sin' is a built-in function or constant and cannot be declared (at /p)");
  GiNaC::symbol h = t.internal_symbol("x");
  EXPECT_NE(h.get_name(), "x");  // renamed, never shadows a user name
}

// Issue 15: derivatives of unknown functions print in the input syntax and parse back.
TEST_F(Fixture, DerivativesPrintInTheInputSyntaxAndParseBack) {
  w2();
  const GiNaC::ex lam_x = p("lam(x)");
  const GiNaC::ex d = lam_x.diff(x);
  EXPECT_EQ(expr::print(d), "diff(lam, 1)(x)");
  EXPECT_EQUIV(p(expr::print(d)), d);
  const GiNaC::ex f = p("F2(x^2, y)");
  const GiNaC::ex dd = f.diff(x).diff(y);
  EXPECT_EQUIV(p(expr::print(dd)), dd);
  EXPECT_EQUIV(p("diff(F2, 2, 1)(x, y)"), p("F2(x, y)").diff(x).diff(y));
  EXPECT_EQ(expr::print(p("lam(x)").diff(x).diff(x), expr::Style::latex), "\\mathit{lam}''\\left(x\\right)");
  EXPECT_EQ(expr::print(p("F2(x, y)").diff(y), expr::Style::latex).substr(0, 5), "D_{2}");
  EXPECT_EQ(err("diff(x, 1)(x)"), "t.yaml:5:10: error[expression_syntax]: diff(f, i, ...)(args) needs an unknown function as its first argument (at /H)");
  EXPECT_EQ(err("diff(lam, 2)(x)"), "t.yaml:5:10: error[expression_syntax]: diff(f, i, ...)(args) 'lam' has 1 argument(s), not 2 (at /H)");
  EXPECT_EQ(err("diff(lam)(x)"), "t.yaml:5:10: error[expression_syntax]: diff(f, i, ...)(args) needs at least one argument position (at /H)");
  EXPECT_EQ(err("diff(lam, 1)"), "t.yaml:5:10: error[expression_syntax]: diff(f, i, ...)(args) needs the arguments: diff(f, 1)(x) (at /H)");
  EXPECT_FALSE(err("diff").empty());
}
