#include <gtest/gtest.h>

#include "idapbc/core/errors.hpp"

using namespace idapbc;

TEST(UserError, FormatHasPositionIdPathAndHint) {
  UserError e = errors::unknown_symbol({"specs/cart.yaml", 14, 7, "/design/J_d/2/0"}, "thta", "theta");
  EXPECT_EQ(e.format(),
            "specs/cart.yaml:14:7: error[unknown_symbol]: 'thta' is not declared "
            "(at /design/J_d/2/0); did you mean 'theta'?");
}

TEST(UserError, NoHintNoPath) {
  UserError e = errors::empty_spec({"a.yaml", 1, 1, ""});
  EXPECT_EQ(e.format(), "a.yaml:1:1: error[empty_spec]: the spec is empty");
}

// Issue 6 (fuzzing): a YAML key spanning lines made a diagnostic of several
// lines (tests/fuzz/spec/multiline_key.yaml).
TEST(UserError, Issue6ControlCharactersAreEscapedToOneLine) {
  UserError e = errors::unknown_key({"a.yaml", 5, 1, "/a\nb"}, "a\nb\tc\x01", "");
  EXPECT_EQ(e.format(), "a.yaml:5:1: error[unknown_key]: unknown key 'a\\nb\\tc\\x01' (at /a\\nb)");
}

TEST(Warning, Format) {
  Warning w{"psd_undecided", {"a.yaml", 3, 4, "/R"}, "not checked"};
  EXPECT_EQ(w.format(), "a.yaml:3:4: warning[psd_undecided]: not checked (at /R)");
}
