// The words for Status, Evidence and Stage: every value has one, and they are the ones
// SPEC.md and the goldens show.
#include <set>
#include <string>

#include "helpers.hpp"
#include "idapbc/emit/names.hpp"

using namespace idapbc;

TEST(Names, EveryStatus) {
  EXPECT_EQ(emit::name(Status::derived), "derived");
  EXPECT_EQ(emit::name(Status::solved), "solved");
  EXPECT_EQ(emit::name(Status::partial), "partial");
  EXPECT_EQ(emit::name(Status::incompatible), "incompatible");
  EXPECT_EQ(emit::name(Status::unsolved), "unsolved");
}

TEST(Names, EveryEvidence) {
  EXPECT_EQ(emit::name(Evidence::none), "none");
  EXPECT_EQ(emit::name(Evidence::symbolic), "symbolic");
  EXPECT_EQ(emit::name(Evidence::numeric), "numeric");
  EXPECT_EQ(emit::name(Evidence::numeric_at_values), "numeric at the parameter values");
}

TEST(Names, EveryStage) {
  std::set<std::string> seen;
  for (Stage s : {Stage::none, Stage::kinetic, Stage::solve, Stage::controller, Stage::simulate}) {
    const std::string n(emit::name(s));
    EXPECT_NE(n, "unknown");
    EXPECT_TRUE(seen.insert(n).second) << n << " twice";
  }
  EXPECT_EQ(emit::name(Stage::controller), "controller");
}

TEST(Names, WeakestEvidence) {
  EXPECT_EQ(weakest(Evidence::symbolic, Evidence::numeric), Evidence::numeric);
  EXPECT_EQ(weakest(Evidence::numeric_at_values, Evidence::symbolic), Evidence::numeric_at_values);
  EXPECT_EQ(weakest(Evidence::none, Evidence::symbolic), Evidence::symbolic);
}
