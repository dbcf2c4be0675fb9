#include "planner/terms/via_point_term.h"

#include <gtest/gtest.h>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

TEST(ViaPointTerm, ResidualIsTheOffsetToTheViaPoint) {
  ViaPointTerm t;
  t.set_via_point({0.5, 1.0});
  const auto e = testing::Eval(t, {{1.0, 2.0, 0.3}});
  ASSERT_TRUE(e.ok);
  EXPECT_DOUBLE_EQ(e.residuals[0], 0.5);
  EXPECT_DOUBLE_EQ(e.residuals[1], 1.0);
  // Cost weight * |r|^2 = weight * distance^2 = 1.25 weight.
  EXPECT_DOUBLE_EQ(e.residuals[0] * e.residuals[0] + e.residuals[1] * e.residuals[1], 1.25);
  const auto at = testing::Eval(t, {{0.5, 1.0, -2.0}});
  EXPECT_EQ(at.residuals[0], 0.0);
  EXPECT_EQ(at.residuals[1], 0.0);
  EXPECT_STREQ(ViaPointTerm("human_via_point").name(), "human_via_point");
}

TEST(ViaPointTerm, JacobianMatchesCentralDifferences) {
  ViaPointTerm t;
  t.set_via_point({-0.7, 2.1});
  const auto s = testing::CheckJacobianAtRandomStates(
      t, [](std::mt19937& rng) { return testing::Blocks{testing::RandomPose(rng)}; });
  EXPECT_EQ(s.active, 1000);
}

}  // namespace
}  // namespace coopnav::planner
