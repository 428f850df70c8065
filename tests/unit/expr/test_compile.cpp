// The compiled evaluator and common subexpressions against GiNaC's own
// evaluation.
#include <gtest/gtest.h>

#include <random>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/compile.hpp"
#include "idapbc/expr/cse.hpp"

namespace idapbc::expr {
namespace {

using GiNaC::ex;

TEST(Compile, AgreesWithGinacAtRandomPoints) {
  GiNaC::symbol x("x"), y("y"), z("z");
  std::vector<ex> outs = {
      GiNaC::sin(x * y) * GiNaC::exp(-z) + GiNaC::pow(x + y, 3) / (1 + z * z),
      GiNaC::sqrt(x * x + y * y + 1) - GiNaC::log(2 + GiNaC::cos(z)) * GiNaC::Pi,
      GiNaC::pow(x * x + 1, GiNaC::numeric(1, 3)) + GiNaC::atan(y) - GiNaC::pow(y * y + 2, -2) * x,
      GiNaC::tanh(x) * GiNaC::abs(y - z) + GiNaC::pow(2 + GiNaC::sin(x), z) + GiNaC::numeric(7, 3)};
  Compiled f(outs, {x, y, z});
  ASSERT_EQ(f.size(), outs.size());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int k = 0; k < 50; ++k) {
    double in[3] = {d(rng), d(rng), d(rng)}, out[4];
    f(in, out);
    GiNaC::exmap at{{x, in[0]}, {y, in[1]}, {z, in[2]}};
    for (std::size_t i = 0; i < outs.size(); ++i) {
      double want = *evaluate(outs[i], at);
      EXPECT_NEAR(out[i], want, 1e-12 * std::max(1.0, std::abs(want))) << i;
    }
  }
}

TEST(Compile, RefusesUnboundSymbols) {
  GiNaC::symbol x("x"), k("k");
  EXPECT_THROW(Compiled({k * x}, {x}), std::invalid_argument);
}

TEST(CommonSubexpressions, SharesRepeatedParts) {
  GiNaC::symbol x("x"), y("y"), t1("t1");
  ex s = GiNaC::sin(x + y);
  Program p = common_subexpressions({s * s + x, GiNaC::cos(s) + t1}, {"t1"});
  // sin(x + y) (and x + y inside it, once) computed once; the name t1 is taken.
  ASSERT_EQ(p.temporaries.size(), 1u);
  EXPECT_NE(p.temporaries[0].first.get_name(), "t1");
  GiNaC::exmap back{{p.temporaries[0].first, p.temporaries[0].second}};
  EXPECT_TRUE(equal(p.outputs[0].subs(back), s * s + x));
  EXPECT_TRUE(equal(p.outputs[1].subs(back), GiNaC::cos(s) + t1));
}

}  // namespace
}  // namespace idapbc::expr
