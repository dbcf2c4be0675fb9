#include "planner/terms/robot_obstacle_term.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/terms/human_robot_safety_term.h"
#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using social::RobotFootprint;
using testing::Blocks;
using testing::Residual;

const RobotFootprint kCircle = RobotFootprint::Circle(0.3);
const RobotFootprint kSquare =
    RobotFootprint::Polygon({{0.3, 0.3}, {-0.3, 0.3}, {-0.3, -0.3}, {0.3, -0.3}});

TEST(RobotObstacleTerm, CircleFootprintEq3HandValues) {
  // d_o = 0.2, eps = 0.05, S = 1; robot radius 0.3.
  RobotObstacleTerm t(&kCircle, 0.2, 1.0, 0.05);
  t.set_obstacle({0.6, 0.0});  // d = 0.3 >= 0.25
  EXPECT_EQ(Residual(t, {{0, 0, 0}}), 0.0);
  t.set_obstacle({0.5, 0.0});  // d = 0.2: (0.25 - 0.2) / (0.2 + 1)
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), 0.05 / 1.2, 1e-12);
  t.set_obstacle({0.1, 0.0});  // inside: d = -0.2 -> 0.45
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), 0.45, 1e-12);
  t.set_obstacle({0.0, 0.0});  // at the centre: finite, d = -0.3 -> 0.55
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), 0.55, 1e-12);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}});
}

// Behind the surface the robot's depth counts (d = sd - 2 |c - o|): a circle of radius 0.3 whose
// centre is 0.1 past the point has d = -0.4 - ... = -0.1 - 0.3, not the 0.1 - 0.3 of the free
// side; and both agree at the point.
TEST(RobotObstacleTerm, BehindTheSurfaceTheCostGrowsWithTheDepth) {
  RobotObstacleTerm t(&kCircle, 0.2, 1.0, 0.05);
  t.set_obstacle({0.1, 0.0}, /*behind=*/true);  // d = -0.2 - 0.2 = -0.4 -> 0.65
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), 0.65, 1e-12);
  t.set_obstacle({0.5, 0.0}, true);  // d = 0.2 - 1.0 = -0.8 -> 1.05 (free side: 0.05 / 1.2)
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), 1.05, 1e-12);
  t.set_obstacle({1e-9, 0.0}, true);
  const double behind = Residual(t, {{0, 0, 0}});
  t.set_obstacle({1e-9, 0.0}, false);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), behind, 1e-8);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}});
}

TEST(RobotObstacleTerm, JacobianMatchesCentralDifferencesBehind) {
  const RobotFootprint pentagon =
      RobotFootprint::Polygon({{0.5, 0.0}, {0.1, -0.3}, {-0.3, -0.25}, {-0.3, 0.25}, {0.1, 0.3}});
  for (const RobotFootprint* f : {&kCircle, &pentagon}) {
    RobotObstacleTerm t(f, 0.3, 2.0, 0.05);
    std::mt19937 obstacle_rng(7);
    const auto s = testing::CheckJacobianAtRandomStates(t, [&](std::mt19937& rng) {
      t.set_obstacle(
          {testing::Uniform(obstacle_rng, -1, 1), testing::Uniform(obstacle_rng, -1, 1)}, true);
      return Blocks{testing::RandomPose(rng, 0.8)};
    });
    EXPECT_GT(s.active, 300);
  }
}

TEST(RobotObstacleTerm, PolygonFootprintFollowsTheHeading) {
  RobotObstacleTerm t(&kSquare, 0.2, 1.0, 0.05);
  t.set_obstacle({0.5, 0.0});
  // Facing +x: the front edge is at 0.3, d = 0.2 -> 0.05 / 1.2.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), 0.05 / 1.2, 1e-12);
  // Rotated 45 degrees: a corner points at the obstacle, d = 0.5 - 0.3 sqrt 2.
  const double d = 0.5 - 0.3 * std::sqrt(2.0);
  EXPECT_NEAR(Residual(t, {{0, 0, M_PI / 4}}), (0.25 - d) / (d + 1.0), 1e-12);
  // Inside the polygon: signed distance -0.2 -> 0.45.
  t.set_obstacle({0.1, 0.0});
  // Rotated 0.2 rad: the nearest edge is the front one, at 0.3 - 0.1 cos 0.2.
  EXPECT_NEAR(Residual(t, {{0, 0, 0.2}}), 0.25 + 0.3 - 0.1 * std::cos(0.2), 1e-12);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}}), 0.45, 1e-12);
}

TEST(RobotObstacleTerm, WallsCostLessThanPeopleAtTheSameDistance) {
  // The point of S: with the same clearance bound a wall at 0.1 m costs less than a person's
  // surface at 0.1 m (safety: plain hinge), so the robot leans towards the wall.
  RobotObstacleTerm obstacle(&kCircle, 0.6, 2.0, 0.05);
  obstacle.set_obstacle({0.4, 0.0});  // d = 0.1
  HumanRobotSafetyTerm safety(&kCircle, 0.3, 0.6, 0.05);
  const double wall = Residual(obstacle, {{0, 0, 0}});
  const double person = Residual(safety, {{0, 0, 0}, {0.7, 0, 0}});  // surface distance 0.1
  EXPECT_NEAR(person, 0.55, 1e-12);
  EXPECT_NEAR(wall, 0.55 / 1.2, 1e-12);
  EXPECT_LT(wall, person);
}

TEST(RobotObstacleTerm, JacobianMatchesCentralDifferencesCircle) {
  RobotObstacleTerm t(&kCircle, 0.3, 2.0, 0.05);
  std::mt19937 obstacle_rng(3);
  const auto s = testing::CheckJacobianAtRandomStates(t, [&](std::mt19937& rng) {
    t.set_obstacle({testing::Uniform(obstacle_rng, -1, 1), testing::Uniform(obstacle_rng, -1, 1)});
    auto p = testing::RandomPose(rng, 1.0);
    return Blocks{p};
  });
  EXPECT_GT(s.active, 200);
}

TEST(RobotObstacleTerm, JacobianMatchesCentralDifferencesPolygon) {
  // A non-symmetric pentagon (the reference point off-centre), clockwise on purpose.
  const RobotFootprint pentagon =
      RobotFootprint::Polygon({{0.5, 0.0}, {0.1, -0.3}, {-0.3, -0.25}, {-0.3, 0.25}, {0.1, 0.3}});
  RobotObstacleTerm t(&pentagon, 0.3, 2.0, 0.05);
  std::mt19937 obstacle_rng(4);
  const auto s = testing::CheckJacobianAtRandomStates(t, [&](std::mt19937& rng) {
    t.set_obstacle({testing::Uniform(obstacle_rng, -1, 1), testing::Uniform(obstacle_rng, -1, 1)});
    return Blocks{testing::RandomPose(rng, 0.8)};
  });
  EXPECT_GT(s.active, 300);
}

}  // namespace
}  // namespace coopnav::planner
