// Characteristic systems and the curl test.
#include "helpers.hpp"

using namespace idapbc;

TEST(CurlTest, IntegrableAndNot) {
  GiNaC::symbol x("x"), y("y"), z("z");
  // Exact form d(xyz): integrable.
  EXPECT_TRUE(expr::vanishes(pfaffian::curl_test({y * z, x * z, x * y}, {x, y, z})));
  // y dx + z dy + dz... classic non-integrable: X = (y, z, 1)? X.curl X = -1*... != 0
  EXPECT_FALSE(expr::vanishes(pfaffian::curl_test({-y, x, 1}, {x, y, z})));
  // mu * exact form is integrable: (yz dx + xz dy + xy dz) * exp(x)
  GiNaC::ex mu = GiNaC::exp(x);
  EXPECT_TRUE(expr::vanishes(pfaffian::curl_test({mu * y * z, mu * x * z, mu * x * y}, {x, y, z})));
}

TEST(Characteristic, RatiosFollowThePde) {
  matching::Pde p;
  GiNaC::symbol x("x"), y("y"), u("u");
  p.unknown = u;
  p.variables = {x, y};
  p.coefficients = {1, x};
  p.rhs = y;
  pfaffian::System s = pfaffian::characteristic_system(p);
  ASSERT_EQ(s.differentials.size(), 3u);
  EXPECT_EQ(s.differentials[2], u);
  EXPECT_EQUIV(s.denominators[1], x);
  EXPECT_EQUIV(s.denominators[2], y);
}
