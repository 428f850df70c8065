// The spec reader: the three kinds, defaults, lets, unknowns, locations.
#include "helpers.hpp"

using namespace idapbc;

namespace {
const char* kPch = R"Y(name: osc
title: "A damped oscillator"
states: [q, p]
parameters: {k: 2, m: 0.5, b: null}
let:
  w: "k/m"
H: "k*q^2/2 + p^2/(2*m)"
J: [[0, 1], [-1, 0]]
R: [[0, 0], [0, b]]
g: [0, 1]
design:
  equilibrium: {q: 1, p: 0}
)Y";
}

TEST(ReadSpec, PchWithDefaults) {
  spec::Spec s = test::read(kPch);
  EXPECT_EQ(s.kind, spec::Kind::pch);
  EXPECT_EQ(s.name, "osc");
  EXPECT_EQ(s.title, "A damped oscillator");
  ASSERT_EQ(s.states.size(), 2u);
  ASSERT_EQ(s.parameters.size(), 3u);
  EXPECT_EQ(*s.parameters[0].value, GiNaC::numeric(2));
  EXPECT_EQ(*s.parameters[1].value, GiNaC::numeric(1, 2));
  EXPECT_FALSE(s.parameters[2].value.has_value());
  EXPECT_EQ(s.g.nrows(), 2u);  // a flat list is a column
  EXPECT_EQ(s.g.ncols(), 1u);
  EXPECT_FALSE(s.J_d.has_value());
  ASSERT_EQ(s.equilibrium.size(), 2u);
  EXPECT_EQ(s.H.where.line, 7);
  EXPECT_EQ(s.R.rows[1][1].where.path, "/R/1/1");
  EXPECT_EQ(s.R.rows[1][1].where.line, 9);
  EXPECT_EQ(s.R.rows[1][1].where.column, 17);
}

TEST(ReadSpec, LetsAreSubstituted) {
  spec::Spec s = test::read(R"Y(name: a
states: [x1, x2]
let: {a: "x1 + 1", b: "a^2"}
H: "b"
J: [[0, 1], [-1, 0]]
g: [[1], [0]]
)Y");
  GiNaC::ex x1 = test::sym(s, "x1");
  EXPECT_EQUIV(s.H.value, GiNaC::pow(x1 + 1, 2));
}

TEST(ReadSpec, JsonGivesTheSamePositions) {
  spec::Spec s = spec::read_spec({"t.json", R"Y({"name": "a", "states": ["x1", "x2"],
 "H": "x1^2", "J": [[0, 1], [-1, 0]], "g": [[1], [0]]})Y"});
  EXPECT_EQ(s.H.where.line, 2);
  EXPECT_EQ(s.H.where.column, 7);
  std::string e = test::error_of([] {
    spec::read_spec({"t.json", "{\"name\": \"a\", \"states\": [\"x1\"],\n \"H\": \"x1^2 + zz\", \"J\": [[0]], \"g\": [[1]]}"});
  });
  EXPECT_EQ(e, "t.json:2:15: error[unknown_symbol]: 'zz' is not declared (at /H)");
}

TEST(ReadSpec, Mechanical) {
  spec::Spec s = test::read(R"Y(name: pend
parameters: {a: 1, c: 2}
unknowns: {lam: [q2]}
mechanical:
  q: [q1, q2]
  M: [[a, 0], [0, c]]
  V: "cos(q1)"
  G: [[1], [0]]
design:
  Md_Minv: [[1, 0], ["lam(q2)", 1]]
)Y");
  EXPECT_EQ(s.kind, spec::Kind::mechanical);
  ASSERT_EQ(s.p.size(), 2u);
  EXPECT_EQ(s.p[0].get_name(), "p1");
  ASSERT_EQ(s.unknowns.size(), 1u);
  EXPECT_TRUE(s.Md_Minv.has_value());
}

TEST(ReadSpec, PdeKindQuasiLinear) {
  spec::Spec s = test::read(R"Y(name: q
pde:
  variables: [x, y]
  unknown: w
  equations:
    - coefficients: ["w", "1"]
      rhs: "0"
)Y");
  EXPECT_EQ(s.kind, spec::Kind::pde);
  EXPECT_EQ(s.unknown.get_name(), "w");
  EXPECT_TRUE(s.equations[0].coefficients[0].value.has(s.unknown));
}

TEST(ReadSpec, StructureErrors) {
  EXPECT_EQ(test::error_of([] { test::read("name: a\nstates: [x]\nH: x\nJ: [[0]]\ng: [[1]]\nfoo: 1\n"); }),
            "t.yaml:6:1: error[unknown_key]: unknown key 'foo' (at /foo)");
  EXPECT_EQ(test::error_of([] { test::read("name: a\nstates: [x]\nJ: [[0]]\ng: [[1]]\n"); }),
            "t.yaml:1:1: error[missing_key]: missing required key 'H' (at /)");
  EXPECT_EQ(test::error_of([] { test::read("name: a\nstates: x\nH: x\nJ: [[0]]\ng: [[1]]\n"); }),
            "t.yaml:2:9: error[wrong_type]: 'states' must be a list of names, not a scalar (at /states)");
  EXPECT_EQ(test::error_of([] { test::read("name: a\nH: x\n"); }),
            "t.yaml:1:1: error[missing_kind]: the spec must give one problem: 'states' (port-Hamiltonian), "
            "'mechanical' or 'pde' (at /)");
}

// Issue 6 (fuzzing): YAML aliases repeat a node without repeating its text,
// so a 10 kB spec asked for millions of parses (tests/fuzz/spec/alias_*).
TEST(ReadSpec, Issue6AliasesCannotMultiplyTheWork) {
  std::string row = "[&r [x";
  for (int i = 1; i < 1000; ++i) row += ", x";
  row += "]";
  for (int i = 1; i < 1000; ++i) row += ", *r";
  row += "]";
  EXPECT_EQ(test::error_of([&] { test::read("name: a\nstates: [x]\nH: x\nJ: " + row + "\ng: [[1]]\n"); }),
            "t.yaml:4:867: error[input_too_large]: the expressions of the spec, with YAML aliases "
            "expanded, are longer than 1048576 characters (at /J/524/286)");
  // Without aliases the same entries are read (and refused by shape later).
  EXPECT_NO_THROW(test::read("name: a\nstates: [x]\nH: x\nJ: [[x, x], [x, x]]\ng: [[1]]\n"));
}

// Issue 6 (fuzzing): a value beyond CLN's floats made evalf throw
// cln::runtime_exception, an internal error (tests/fuzz/spec/*_overflow.yaml).
TEST(ReadSpec, Issue6ValuesTooLargeToEvaluate) {
  const std::string head = "name: a\nstates: [x]\nH: x\nJ: [[0]]\ng: [[1]]\n";
  EXPECT_EQ(test::error_of([&] { test::read(head + "parameters: {k: \"exp(exp(exp(100)))\"}\n"); }),
            "t.yaml:6:17: error[bad_value]: the value of parameter 'k' is too large to evaluate "
            "(at /parameters/k)");
  EXPECT_EQ(test::error_of([&] { test::read(head + "design: {equilibrium: {x: \"exp(exp(exp(100)))\"}}\n"); }),
            "t.yaml:6:27: error[bad_value]: the equilibrium value of 'x' is too large to evaluate "
            "(at /design/equilibrium/x)");
}

// Issue 15: a .json file is strict JSON with a located error; a tab in YAML indentation and a
// Unicode minus in an expression are named, with the fix.
TEST(ReadSpec, JsonIsStrictTabsAndUnicodeMinusAreNamed) {
  auto read_as = [](const std::string& file, const std::string& text) {
    return test::error_of([&] { spec::read_spec({file, text}); });
  };
  const std::string json = "{\"name\": \"a\", \"states\": [\"x\"], \"H\": \"x^2\",\n \"J\": [[0]], \"g\": [[1]],}\n";
  EXPECT_EQ(read_as("t.json", json),
            "t.json:2:25: error[syntax]: invalid JSON (a .json file is read as strict JSON): syntax error while "
            "parsing object key - unexpected '}'; expected string literal");
  EXPECT_EQ(read_as("t.yaml", json), "");  // as YAML (a flow map) the trailing comma is allowed
  std::string ok = json;
  ok.erase(ok.rfind(','), 1);
  EXPECT_EQ(read_as("t.json", ok), "");
  EXPECT_EQ(read_as("t.yaml", "name: a\nstates: [x]\n\tH: x\nJ: [[0]]\ng: [[1]]\n"),
            "t.yaml:3:1: error[syntax]: a tab in the indentation: YAML indents with spaces only; replace the tab "
            "with spaces");
  EXPECT_EQ(read_as("t.yaml", "name: a\nstates: [x]\nH: \"x\xe2\x88\x92" "2\"\nJ: [[0]]\ng: [[1]]\n"),
            "t.yaml:3:6: error[expression_syntax]: '\xe2\x88\x92' (U+2212 MINUS SIGN) in expression: write '-' (at /H)");
}
