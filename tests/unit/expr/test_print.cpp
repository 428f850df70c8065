// The canonical printer: round trip through the parser, stable order, LaTeX.
#include "helpers.hpp"
#include "idapbc/expr/parse.hpp"
#include "idapbc/expr/print.hpp"

using namespace idapbc;

namespace {
struct Print : ::testing::Test {
  expr::SymbolTable t;
  void SetUp() override {
    SourceLocation w{"t", 1, 1, ""};
    for (const char* n : {"x", "y", "x2", "x10", "theta", "k"}) t.declare_symbol(n, expr::NameKind::state, w);
    t.declare_function("lam", 1, w);
  }
  GiNaC::ex p(const std::string& s) { return expr::parse(s, t, {"t", 1, 1, ""}); }
};
}  // namespace

TEST_F(Print, RoundTripsThroughTheParser) {
  for (const char* s : {"x^2 + 2*x*y - 1/3", "-x/(2*k)", "sqrt(x^2 + y^2)/(x - y)^3",
                        "sin(theta)^2*cos(theta) - exp(-x)", "x^(1/3) + x^(-2)", "lam(x^2)/lam(y)",
                        "-(x + y)*(x - y)^2", "3/2*Pi*k", "log(x)*atan(y)", "(-2)^x"}) {
    GiNaC::ex e = p(s);
    std::string out = expr::print(e);
    EXPECT_EQUIV(p(out), e) << s << " printed as " << out;
  }
}

TEST_F(Print, CanonicalOrder) {
  EXPECT_EQ(expr::print(p("1 + y + x^2")), "x^2 + y + 1");
  EXPECT_EQ(expr::print(p("x10 + x2")), "x2 + x10");
  EXPECT_EQ(expr::print(p("y*x*3")), "3*x*y");
  EXPECT_EQ(expr::print(p("-x/(2*k)")), "-x/(2*k)");
  EXPECT_TRUE(expr::leading_minus(p("-x + y^2 - 3")) == false);
  EXPECT_TRUE(expr::leading_minus(p("-x^2 + y")));
}

TEST_F(Print, Latex) {
  EXPECT_EQ(expr::print(p("sin(theta)^2"), expr::Style::latex), "\\sin^{2}\\left(\\theta\\right)");
  EXPECT_EQ(expr::print(p("x2/k"), expr::Style::latex), "\\frac{x_{2}}{k}");
  EXPECT_EQ(expr::print(p("sqrt(x)"), expr::Style::latex), "\\sqrt{x}");
  EXPECT_EQ(expr::print(p("exp(x)"), expr::Style::latex), "e^{x}");
}

// Issue 12: the sign GiNaC keeps inside a sum factor follows its term order (x - y or -y + x,
// so (x - y)*z or -(y - x)*z), which follows the symbols' serials. The printer gives every
// sum its canonical sign and accounts for it outside, so the printed form is the same
// whichever symbol was made first; and it still means the same expression.
TEST(PrintSigns, SumFactorsHaveTheirCanonicalSign) {
  for (int order = 0; order < 2; ++order) {
    GiNaC::symbol first(order ? "b" : "a"), second(order ? "a" : "b");
    const GiNaC::symbol& a = order ? second : first;
    const GiNaC::symbol& b = order ? first : second;
    GiNaC::symbol x("x");
    EXPECT_EQ(expr::print((b - a) * x), "-(a - b)*x");
    EXPECT_EQ(expr::print(GiNaC::pow(b - a, 2) * x), "(a - b)^2*x");
    EXPECT_EQ(expr::print(GiNaC::pow(b - a, 3)), "-(a - b)^3");
    EXPECT_EQ(expr::print(x / (b - a)), "-x/(a - b)");
    EXPECT_EQ(expr::print(x * GiNaC::log(x) * (b - a) + 1), "-(a - b)*log(x)*x + 1");
    EXPECT_EQ(expr::print((b - a) / (x - a)), "(a - b)/(a - x)");
    EXPECT_TRUE(expr::leading_minus((b - a) * x));
    EXPECT_FALSE(expr::leading_minus((a - b) * (a - x)));
  }
}

TEST_F(Print, SignedFactorsRoundTrip) {
  for (const char* s : {"(y - x)*k", "-(y - x)^3", "k/(y - x)^3", "(y - x)^2/(k - x)", "2*(y - x)*(k - y)",
                        "(y - x)*log(k) + 1", "-(y - x)*(k - x)*(k - y)"}) {
    GiNaC::ex e = p(s);
    for (auto style : {expr::Style::input}) {
      std::string out = expr::print(e, style);
      EXPECT_EQUIV(p(out), e) << s << " printed as " << out;
    }
  }
}

// Issue 15: multi-letter names in a product do not run together in LaTeX; one-letter ones do
// not get a space they do not need.
TEST(PrintLatex, MultiLetterNamesAreSeparated) {
  expr::SymbolTable t;
  SourceLocation w{"t", 1, 1, ""};
  for (const char* n : {"xdp", "xd", "a", "b"}) t.declare_symbol(n, expr::NameKind::state, w);
  auto p = [&](const std::string& s) { return expr::parse(s, t, {"t", 1, 1, ""}); };
  EXPECT_EQ(expr::print(p("xdp*xd"), expr::Style::latex), "\\mathit{xdp}\\, \\mathit{xd}");
  EXPECT_EQ(expr::print(p("a*b"), expr::Style::latex), "a b");
  EXPECT_EQ(expr::print(p("a*xd"), expr::Style::latex), "\\mathit{xd}\\, a");
  EXPECT_EQ(expr::print(p("xdp*xd")), "xd*xdp");
}
