// Emitters: JSON structure (SPEC.md), LaTeX symbol names, text.
#include "helpers.hpp"
#include "idapbc/expr/parse.hpp"

using namespace idapbc;

namespace {
const char* kSpec = R"Y(name: cart
states: [theta, lambda1]
parameters: {k: 2}
H: "k*theta^2 + lambda1^2"
J: [[0, 1], [-1, 0]]
g: [[0], [1]]
design:
  J_d: [[0, 2], [-2, 0]]
)Y";
}

TEST(EmitJson, HasTheContractKeysAndParsableExpressions) {
  auto r = pipeline::run_pdes({"t.yaml", kSpec});
  nlohmann::json j = emit::pdes_json(r);
  EXPECT_EQ(j["name"], "cart");
  EXPECT_EQ(j["kind"], "pch");
  EXPECT_EQ(j["status"], "derived");
  ASSERT_EQ(j["pdes"].size(), 1u);
  EXPECT_EQ(j["pdes"][0]["unknown"], "H_a");
  EXPECT_EQ(j["pdes"][0]["variables"][0], "theta");
  ASSERT_EQ(j["pfaffian"].size(), 1u);
  EXPECT_EQ(j["pfaffian"][0]["ratios"].size(), 3u);
  // The printed rhs parses back to the same expression (input syntax).
  const auto& s = r.matching.model.spec;
  GiNaC::ex back = expr::parse(j["pdes"][0]["rhs"].get<std::string>(), s.symbols, {"j", 1, 1, ""});
  EXPECT_EQUIV(back, r.matching.pdes[0].rhs);
}

TEST(EmitLatex, GreekAndSubscripts) {
  auto r = pipeline::run_pdes({"t.yaml", kSpec});
  std::string tex = emit::pdes_latex(r, false);
  EXPECT_NE(tex.find("\\begin{equation}"), std::string::npos);
  EXPECT_NE(tex.find("\\theta"), std::string::npos);
  EXPECT_NE(tex.find("\\lambda_{1}"), std::string::npos);
  EXPECT_NE(tex.find("\\frac{\\partial H_{a}}{\\partial \\lambda_{1}}"), std::string::npos);
  EXPECT_EQ(tex.find("\\documentclass"), std::string::npos);
  EXPECT_NE(emit::pdes_latex(r, true).find("\\documentclass"), std::string::npos);
}

TEST(EmitText, OneLinePerPde) {
  auto r = pipeline::run_pdes({"t.yaml", kSpec});
  std::string t = emit::pdes_text(r);
  EXPECT_NE(t.find("cart: 1 matching PDE in H_a(theta, lambda1)"), std::string::npos);
  EXPECT_NE(t.find("Pfaffian: dtheta/("), std::string::npos);
}
