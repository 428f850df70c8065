// Kinetic-energy matching (placeholder until filled; see helper).
#include "helpers.hpp"
#include "idapbc/matching/kinetic.hpp"

TEST(Kinetic, ConstantInertiaNeedsNoCondition) {
  auto m = idapbc::model::build_model(idapbc::test::read(R"Y(name: t
mechanical:
  q: [q1, q2]
  M: [[2, 1], [1, 1]]
  V: "cos(q1)"
  G: [[1], [0]]
design:
  M_d: [[3, 1], [1, 2]]
)Y"));
  auto k = idapbc::matching::kinetic_matching(m);
  EXPECT_TRUE(k.conditions.empty());
}
