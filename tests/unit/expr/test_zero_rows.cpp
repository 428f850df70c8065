// Zero tests of many rows at once (zero_rows.hpp): the evidence of zero_evidence, row by row.
#include "helpers.hpp"
#include "idapbc/expr/zero_rows.hpp"

using namespace idapbc;
using GiNaC::ex;

namespace {
GiNaC::symbol x("x"), y("y"), a("a");
}

TEST(ZeroRows, SameEvidenceAsZeroEvidence) {
  const ex big = GiNaC::pow(x + y + 1, 12).expand();  // large: numeric evidence only
  std::vector<ex> rows = {
      0,
      (x + 1) * (x - 1) - x * x + 1,                                            // symbolic
      GiNaC::sin(x) * GiNaC::sin(x) + GiNaC::cos(x) * GiNaC::cos(x) - 1,        // symbolic (trig)
      GiNaC::sqrt(x * x) - GiNaC::sqrt(x) * GiNaC::sqrt(x) + x - x,             // numeric (radicals)
      x - y,                                                                    // not zero
      big - GiNaC::pow(x + y + 1, 12) + a * 0,                                  // big, zero
      big - GiNaC::pow(x + y + 1, 12) + GiNaC::numeric(1, 1000000),             // big, not zero
  };
  auto ev = expr::rows_zero_evidence(rows, 2000, false);
  ASSERT_EQ(ev.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::optional<Evidence> old = expr::tree_size(rows[i], 2000) < 2000
                                      ? expr::zero_evidence(rows[i])
                                      : (expr::numerically_zero(rows[i]) ? std::optional(Evidence::numeric) : std::nullopt);
    EXPECT_EQ(ev[i], old) << "row " << i << ": " << rows[i];
  }
  EXPECT_EQ(ev[1], Evidence::symbolic);
  EXPECT_FALSE(ev[4].has_value());
  EXPECT_FALSE(ev[6].has_value());
}

TEST(ZeroRows, UnknownFunctionCallsAreInputs) {
  GiNaC::function_options opts("F_zero_rows", 1);
  const unsigned F = GiNaC::function::register_new(opts);
  const ex f1 = GiNaC::function(F, GiNaC::exvector{x + y});
  const ex f2 = GiNaC::function(F, GiNaC::exvector{y + x + 0 * a});
  const ex big = GiNaC::pow(x + 2, 6).expand();
  const ex zero = f1 * big - f2 * GiNaC::pow(x + 2, 6);
  ASSERT_GE(expr::tree_size(zero), 10u);
  auto ev = expr::rows_zero_evidence({zero, f1 - x}, 10, false);
  EXPECT_TRUE(expr::numerically_zero(zero));
  EXPECT_EQ(ev[0], Evidence::numeric);
  EXPECT_FALSE(ev[1].has_value());
}

TEST(ZeroRows, OneNonzeroRowEndsTheTest) {
  auto ev = expr::rows_zero_evidence({x - y, x - x}, 2000, true);
  EXPECT_FALSE(ev[0].has_value());
}

TEST(ZeroRows, ConstantsInThePointsPrecision) {
  // Zero only if Pi is evaluated to the 50 digits of the points (a 17-digit Pi leaves 1e-16).
  const long digits = GiNaC::Digits;
  GiNaC::Digits = 64;  // the literal read to all of its digits
  const ex pi50 = GiNaC::numeric("3.1415926535897932384626433832795028841971693993751058209749445923");
  GiNaC::Digits = digits;
  const ex row = (GiNaC::Pi - pi50) * GiNaC::pow(x + y + 1, 4).expand() + GiNaC::sqrt(x) * (GiNaC::Pi - pi50);
  ASSERT_GE(expr::tree_size(row), 10u);
  auto ev = expr::rows_zero_evidence({row, row + GiNaC::numeric(1, 1000000) * x}, 10, false);
  EXPECT_EQ(ev[0], Evidence::numeric);
  EXPECT_FALSE(ev[1].has_value());
}
