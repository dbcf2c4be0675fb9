#include "planner/terms/human_obstacle_term.h"

#include <gtest/gtest.h>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

TEST(HumanObstacleTerm, HandComputedValues) {
  // Human radius 0.3, d_o 0.2, eps 0.05, S = 0 (plain hinge).
  HumanObstacleTerm t(0.3, 0.2, 0.0, 0.05);
  t.set_obstacle({0.7, 0.0});  // d = 0.4
  EXPECT_EQ(Residual(t, {{0, 0, 1.0}}), 0.0);
  t.set_obstacle({0.5, 0.0});  // d = 0.2 -> 0.05
  EXPECT_NEAR(Residual(t, {{0, 0, 1.0}}), 0.05, 1e-12);
  t.set_obstacle({0.0, 0.3});  // d = 0 -> 0.25
  EXPECT_NEAR(Residual(t, {{0, 0, 1.0}}), 0.25, 1e-12);
  t.set_obstacle({0.0, 0.0});  // at the centre: finite, d = -0.3 -> 0.55
  EXPECT_NEAR(Residual(t, {{0, 0, 1.0}}), 0.55, 1e-12);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}});
  // With S = 1: (0.25 - 0.2) / 1.2.
  HumanObstacleTerm soft(0.3, 0.2, 1.0, 0.05);
  soft.set_obstacle({0.5, 0.0});
  EXPECT_NEAR(Residual(soft, {{0, 0, 0}}), 0.05 / 1.2, 1e-12);
  soft.set_human_radius(0.1);  // d = 0.4
  EXPECT_EQ(Residual(soft, {{0, 0, 0}}), 0.0);
}

// Behind the surface (the band crossed a wall's row of points) the depth counts: the cost grows
// as the pose goes deeper instead of falling, and at the point both forms agree.
TEST(HumanObstacleTerm, BehindTheSurfaceTheCostGrowsWithTheDepth) {
  HumanObstacleTerm t(0.3, 0.2, 0.0, 0.05);
  t.set_obstacle({0.0, 0.1}, /*behind=*/true);  // 0.1 past it: d = -0.1 - 0.3 -> 0.65
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), 0.65, 1e-12);
  t.set_obstacle({0.0, 0.3}, true);  // d = -0.6 -> 0.85
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), 0.85, 1e-12);
  t.set_obstacle({0.0, 0.3}, false);  // the same point on the free side: d = 0 -> 0.25
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), 0.25, 1e-12);
  t.set_obstacle({0.0, 1e-9}, true);  // continuous at the point: -r_H either way
  const double behind = Residual(t, {{0, 0, 0}});
  t.set_obstacle({0.0, 1e-9}, false);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), behind, 1e-8);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}});
}

TEST(HumanObstacleTerm, JacobianMatchesCentralDifferencesBehind) {
  HumanObstacleTerm t(0.3, 0.3, 1.5, 0.05);
  std::mt19937 obstacle_rng(6);
  const auto s = testing::CheckJacobianAtRandomStates(t, [&](std::mt19937& rng) {
    t.set_obstacle({testing::Uniform(obstacle_rng, -1, 1), testing::Uniform(obstacle_rng, -1, 1)},
                   true);
    return Blocks{testing::RandomPose(rng, 1.0)};
  });
  EXPECT_GT(s.active, 200);
}

TEST(HumanObstacleTerm, JacobianMatchesCentralDifferences) {
  HumanObstacleTerm t(0.3, 0.3, 1.5, 0.05);
  std::mt19937 obstacle_rng(5);
  const auto s = testing::CheckJacobianAtRandomStates(t, [&](std::mt19937& rng) {
    t.set_obstacle({testing::Uniform(obstacle_rng, -1, 1), testing::Uniform(obstacle_rng, -1, 1)});
    return Blocks{testing::RandomPose(rng, 1.0)};
  });
  EXPECT_GT(s.active, 200);
}

}  // namespace
}  // namespace coopnav::planner
