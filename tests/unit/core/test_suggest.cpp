#include <gtest/gtest.h>

#include "idapbc/core/suggest.hpp"

using idapbc::closest;
using idapbc::edit_distance;

TEST(EditDistance, Basics) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("theta", "thta"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(Closest, SuggestsNearNames) {
  EXPECT_EQ(closest("thta", {"theta", "x1", "alpha"}), "theta");
  EXPECT_EQ(closest("Jd", {"J_d", "R_d", "M_d"}), "J_d");
  EXPECT_EQ(closest("H", {"h", "x"}), "h");  // case-insensitive match wins
}

TEST(Closest, NothingWhenFar) {
  EXPECT_EQ(closest("completely", {"x1", "x2"}), "");
  EXPECT_EQ(closest("x1", {"x1"}), "");  // itself is not a suggestion
  EXPECT_EQ(closest("y", {"x", "z"}), "");  // one letter is no misspelling of another
  EXPECT_EQ(closest("x3", {"x1", "x2"}), "x1");
}
