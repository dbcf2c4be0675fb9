#include "planner/terms/human_robot_safety_term.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using social::RobotFootprint;
using testing::Blocks;
using testing::Residual;

const RobotFootprint kCircle = RobotFootprint::Circle(0.34);
const RobotFootprint kRectangle =
    RobotFootprint::Polygon({{0.4, 0.25}, {-0.2, 0.25}, {-0.2, -0.25}, {0.4, -0.25}});

TEST(HumanRobotSafetyTerm, CircleRobotEq4HandValues) {
  // Robot radius 0.34, human radius 0.3, d_s = 0.6, eps 0.05.
  const HumanRobotSafetyTerm t(&kCircle, 0.3, 0.6, 0.05);
  EXPECT_EQ(Residual(t, {{0, 0, 0}, {1.5, 0, 0}}), 0.0);                     // d = 0.86
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {1.0, 0, 2.0}}), 0.65 - 0.36, 1e-12);  // d = 0.36
  EXPECT_NEAR(Residual(t, {{1, 1, 0}, {1.6, 1.8, 0}}), 0.65 - 0.36, 1e-12);  // |C| = 1
  // Overlap: d = 0.2 - 0.64 = -0.44 -> 1.09, and the gradient pushes the human away.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.2, 0, 0}}), 1.09, 1e-12);
  // Coincident centres: finite.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0, 0}}), 1.29, 1e-12);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}});
}

TEST(HumanRobotSafetyTerm, PolygonRobotUsesTheSurfaceDistance) {
  const HumanRobotSafetyTerm t(&kRectangle, 0.3, 0.6, 0.05);
  // In front: surface 1.0 - 0.4 - 0.3 = 0.3 -> 0.35. Behind: 1.0 - 0.2 - 0.3 = 0.5 -> 0.15.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {1.0, 0, 0}}), 0.35, 1e-12);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {-1.0, 0, 0}}), 0.15, 1e-12);
  // Turned by 90 degrees the side (0.25) faces the human: 1.0 - 0.25 - 0.3 = 0.45 -> 0.2.
  EXPECT_NEAR(Residual(t, {{0, 0, M_PI / 2}, {1.0, 0, 0}}), 0.2, 1e-12);
  // Diagonal: nearest is the corner (0.4, 0.25).
  const double d = std::hypot(0.8 - 0.4, 0.6 - 0.25) - 0.3;
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.8, 0.6, 0}}), 0.65 - d, 1e-12);
}

TEST(HumanRobotSafetyTerm, SetHumanRadius) {
  HumanRobotSafetyTerm t(&kCircle, 0.3, 0.6, 0.05);
  t.set_human_radius(0.2);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {1.0, 0, 0}}), 0.65 - 0.46, 1e-12);
}

TEST(HumanRobotSafetyTerm, JacobianMatchesCentralDifferences) {
  for (const RobotFootprint* f : {&kCircle, &kRectangle}) {
    const HumanRobotSafetyTerm t(f, 0.3, 0.6, 0.05);
    const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
      return Blocks{testing::RandomPose(rng, 1.0), testing::RandomPose(rng, 1.0)};
    });
    EXPECT_GT(s.active, 300);
  }
}

}  // namespace
}  // namespace coopnav::planner
