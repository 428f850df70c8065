// cas_attempt: the computer algebra giving up is caught, everything else goes through.
#include <new>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "helpers.hpp"
#include "idapbc/core/deadline.hpp"
#include "idapbc/expr/gave_up.hpp"

using namespace idapbc;

namespace {

int throws_runtime_error() { throw std::runtime_error("heur_gcd: not an integer polynomial"); }

}  // namespace

// Correctness: give-ups are caught.
TEST(GaveUp, CatchesARuntimeError) {
  EXPECT_FALSE(expr::cas_attempt(throws_runtime_error));
  EXPECT_EQ(expr::cas_attempt(throws_runtime_error, [](const std::exception&) { return 7; }), 7);
}

TEST(GaveUp, CatchesTheStandardGiveUps) {
  EXPECT_FALSE(expr::cas_attempt([]() -> int { throw std::invalid_argument("lsolve(): system is not linear"); }));
  EXPECT_FALSE(expr::cas_attempt([]() -> int { throw std::domain_error("log(0)"); }));
  EXPECT_FALSE(expr::cas_attempt([]() -> int { throw std::overflow_error("floating point overflow"); }));
  EXPECT_FALSE(expr::cas_attempt([]() -> int { throw std::range_error("out of range"); }));
  EXPECT_FALSE(expr::cas_attempt([]() -> int { throw std::out_of_range("op()"); }));
}

TEST(GaveUp, CatchesWhatGiNaCThrowsAtAPole) {
  // numeric division by zero: GiNaC's pole_error. (Not pow(0, -1): GiNaC loses the power it
  // allocated when its evaluation throws, a leak inside GiNaC that LeakSanitizer reports.)
  const GiNaC::numeric zero = 0;
  EXPECT_FALSE(expr::cas_attempt([&] { return GiNaC::ex(GiNaC::numeric(1) / zero); }));
  EXPECT_FALSE(expr::cas_attempt([&] { return GiNaC::ex(GiNaC::tan(GiNaC::Pi / 2)); }));
  GiNaC::symbol x("x");
  EXPECT_FALSE(expr::cas_attempt([&] { return GiNaC::lsolve(GiNaC::lst{GiNaC::pow(x, 2) == 1}, GiNaC::lst{x}); }));
}

TEST(GaveUp, PassesResultsThrough) {
  EXPECT_EQ(expr::cas_attempt([] { return 3; }), std::optional<int>(3));
  // An f that returns an optional keeps it: giving up is one more way of finding nothing.
  auto found = expr::cas_attempt([] { return std::optional<int>(4); });
  static_assert(std::is_same_v<decltype(found), std::optional<int>>);
  EXPECT_EQ(found, std::optional<int>(4));
  EXPECT_FALSE(expr::cas_attempt([] { return std::optional<int>(); }));
  // A void f: whether it ran to the end.
  int runs = 0;
  EXPECT_TRUE(expr::cas_attempt([&] { ++runs; }));
  EXPECT_FALSE(expr::cas_attempt([&] {
    ++runs;
    throw std::runtime_error("gave up");
  }));
  EXPECT_EQ(runs, 2);
}

// Error: what is not a give-up propagates unchanged.
TEST(GaveUp, LetsBadAllocThrough) {
  EXPECT_THROW(expr::cas_attempt([]() -> int { throw std::bad_alloc(); }), std::bad_alloc);
  EXPECT_THROW(expr::cas_attempt([]() -> int { throw std::bad_alloc(); }, [](const std::exception&) { return 0; }),
               std::bad_alloc);
}

TEST(GaveUp, LetsInternalErrorThrough) {
  // An InternalError is a std::logic_error, and still a bug, not a give-up.
  EXPECT_THROW(expr::cas_attempt([] { IDAPBC_CHECK(false, "a planted bug"); }), InternalError);
  EXPECT_THROW(expr::cas_attempt([]() -> int { throw InternalError("a planted bug", __FILE__, __LINE__); },
                                 [](const std::exception&) { return 0; }),
               InternalError);
}

TEST(GaveUp, LetsUserErrorAndTimeoutThrough) {
  EXPECT_THROW(expr::cas_attempt([]() -> int { throw UserError("bad", {}, "planted"); }), UserError);
  EXPECT_THROW(expr::cas_attempt([]() -> int { throw Timeout(); }), Timeout);
}

TEST(GaveUp, ClassifiesExceptions) {
  EXPECT_TRUE(expr::is_cas_give_up(std::runtime_error("x")));
  EXPECT_TRUE(expr::is_cas_give_up(std::logic_error("x")));
  EXPECT_TRUE(expr::is_cas_give_up(GiNaC::pole_error("x", 1)));
  EXPECT_FALSE(expr::is_cas_give_up(std::bad_alloc()));
  EXPECT_FALSE(expr::is_cas_give_up(InternalError("x", __FILE__, __LINE__)));
  EXPECT_FALSE(expr::is_cas_give_up(UserError("x", {}, "y")));
}
