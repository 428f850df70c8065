// The code emitters' output is run, not read: C compiled with gcc -Wall
// -Werror -std=c99, Python with NumPy, MATLAB with GNU Octave (when
// installed), each evaluated at random points near x* and compared with
// the library's own evaluation of u and H_d.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "helpers.hpp"
#include "idapbc/emit/code.hpp"

namespace idapbc {
namespace {

namespace fs = std::filesystem;

struct Case {
  pipeline::Solved solved;
  std::string id;
  std::vector<GiNaC::symbol> x;
  std::vector<spec::Parameter> p;
  std::vector<std::vector<double>> points;  // x then p
  std::vector<std::vector<double>> expected;  // u then H_d
};

Case make_case(const std::string& file) {
  Case c{pipeline::run_solve(spec::read_source(std::string(IDAPBC_SOURCE_DIR) + "/" + file), Deadline(60)), "", {}, {}, {}, {}};
  const auto& m = c.solved.solution.pfaffian.matching.model;
  c.id = emit::identifier(m.spec.name);
  c.x = m.coordinates;
  if (m.spec.kind == spec::Kind::mechanical) c.x.insert(c.x.end(), m.spec.p.begin(), m.spec.p.end());
  c.p = m.spec.parameters;
  const auto& ctl = c.solved.controller;
  if (!ctl || !ctl->chosen) return c;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  for (int k = 0; k < 10; ++k) {
    std::vector<double> pt;
    GiNaC::exmap at;
    for (const auto& s : c.x) {
      auto it = ctl->equilibrium.point.find(s);
      double v = (it == ctl->equilibrium.point.end() ? 0.0 : *expr::evaluate(it->second, m.parameter_values)) + d(rng);
      pt.push_back(v);
      at[s] = v;
    }
    for (const auto& p : c.p) {
      double v = *expr::evaluate(*p.value, {});
      pt.push_back(v);
      at[p.symbol] = v;
    }
    std::vector<double> want;
    for (const auto& u : ctl->chosen->u) want.push_back(*expr::evaluate(u, at));
    want.push_back(*expr::evaluate(ctl->chosen->H_d, at));
    c.points.push_back(pt);
    c.expected.push_back(want);
  }
  return c;
}

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("idapbc_code_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& f, const std::string& text) { std::ofstream(f) << text; }

std::string points_text(const Case& c) {
  std::ostringstream os;
  os.precision(17);
  for (const auto& pt : c.points) {
    for (double v : pt) os << v << " ";
    os << "\n";
  }
  return os.str();
}

void compare(const Case& c, const fs::path& out) {
  std::ifstream in(out);
  for (std::size_t k = 0; k < c.expected.size(); ++k)
    for (std::size_t i = 0; i < c.expected[k].size(); ++i) {
      double got = 0;
      ASSERT_TRUE(in >> got) << "missing output " << k << "," << i;
      double want = c.expected[k][i];
      EXPECT_NEAR(got, want, 1e-9 * std::max(1.0, std::abs(want))) << c.id << " point " << k << " output " << i;
    }
}

int run(const std::string& cmd) { return std::system(cmd.c_str()); }

class Code : public ::testing::TestWithParam<std::string> {};

TEST_P(Code, C) {
  Case c = make_case(GetParam());
  ASSERT_TRUE(c.solved.controller && c.solved.controller->chosen);
  fs::path d = scratch(c.id + "_c");
  write(d / "ctl.c", emit::controller_code(c.solved.solution, *c.solved.controller, emit::Language::c));
  std::ostringstream main;
  main << "#include <stdio.h>\n"
       << "void " << c.id << "_u(const double *x, const double *p, double *u);\n"
       << "double " << c.id << "_H_d(const double *x, const double *p);\n"
       << "int main(void) {\n  double x[" << c.x.size() << "], p[" << c.p.size() + 1 << "], u["
       << c.solved.controller->chosen->u.size() << "];\n"
       << "  for (;;) {\n"
       << "    for (int i = 0; i < " << c.x.size() << "; ++i) if (scanf(\"%lf\", &x[i]) != 1) return 0;\n"
       << "    for (int i = 0; i < " << c.p.size() << "; ++i) if (scanf(\"%lf\", &p[i]) != 1) return 1;\n"
       << "    " << c.id << "_u(x, p, u);\n"
       << "    for (int i = 0; i < " << c.solved.controller->chosen->u.size() << "; ++i) printf(\"%.17g \", u[i]);\n"
       << "    printf(\"%.17g\\n\", " << c.id << "_H_d(x, p));\n  }\n}\n";
  write(d / "main.c", main.str());
  write(d / "points.txt", points_text(c));
  ASSERT_EQ(run("cd " + d.string() + " && gcc -std=c99 -Wall -Werror -O1 ctl.c main.c -lm -o drv 2> gcc.log"), 0)
      << "gcc failed; see " << (d / "gcc.log");
  ASSERT_EQ(run("cd " + d.string() + " && ./drv < points.txt > out.txt"), 0);
  compare(c, d / "out.txt");
  fs::remove_all(d);
}

TEST_P(Code, Python) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  Case c = make_case(GetParam());
  ASSERT_TRUE(c.solved.controller && c.solved.controller->chosen);
  fs::path d = scratch(c.id + "_py");
  write(d / (c.id + ".py"), emit::controller_code(c.solved.solution, *c.solved.controller, emit::Language::python));
  std::ostringstream drv;
  drv << "import sys\nfrom " << c.id << " import " << c.id << "_u, " << c.id << "_H_d\n"
      << "for line in open('points.txt'):\n    v = [float(t) for t in line.split()]\n"
      << "    x, p = v[:" << c.x.size() << "], v[" << c.x.size() << ":]\n"
      << "    u = " << c.id << "_u(x, p)\n"
      << "    print(' '.join(repr(float(t)) for t in u), repr(float(" << c.id << "_H_d(x, p))))\n";
  write(d / "drv.py", drv.str());
  write(d / "points.txt", points_text(c));
  ASSERT_EQ(run("cd " + d.string() + " && /usr/bin/python3 -W error drv.py > out.txt 2> err.txt"), 0)
      << "python failed; see " << (d / "err.txt");
  compare(c, d / "out.txt");
  fs::remove_all(d);
}

TEST_P(Code, Matlab) {
  if (run("command -v octave > /dev/null 2>&1") != 0) GTEST_SKIP() << "GNU Octave is not installed";
  Case c = make_case(GetParam());
  ASSERT_TRUE(c.solved.controller && c.solved.controller->chosen);
  fs::path d = scratch(c.id + "_m");
  write(d / (c.id + "_u.m"), emit::controller_code(c.solved.solution, *c.solved.controller, emit::Language::matlab));
  std::ostringstream script;
  script << "P = load('points.txt');\nfor k = 1:rows(P)\n  x = P(k, 1:" << c.x.size() << ")';\n  p = P(k, "
         << c.x.size() + 1 << ":end)';\n  [u, H_d] = " << c.id << "_u(x, p);\n  fprintf('%.17g ', u);\n"
         << "  fprintf('%.17g\\n', H_d);\nend\n";
  write(d / "drv.m", script.str());
  write(d / "points.txt", points_text(c));
  ASSERT_EQ(run("cd " + d.string() + " && octave --no-gui --no-window-system -q drv.m > out.txt 2> err.txt"), 0)
      << "octave failed; see " << (d / "err.txt");
  compare(c, d / "out.txt");
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(ShippedSpecs, Code,
                         ::testing::Values("specs/cable_planar.yaml", "specs/mems_switch.yaml",
                                           "specs/cable_spatial_pe.yaml"),
                         [](const auto& info) {
                           std::string n = fs::path(info.param).stem().string();
                           return n;
                         });

}  // namespace
}  // namespace idapbc
