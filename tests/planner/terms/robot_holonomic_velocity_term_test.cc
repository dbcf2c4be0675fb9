#include "planner/terms/robot_holonomic_velocity_term.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

// forward 0.7, backward 0.4, lateral 0.4, angular 1.2, eps 0.05.
RobotHolonomicVelocityTerm MakeTerm() {
  return RobotHolonomicVelocityTerm(0.7, 0.4, 0.4, 1.2, 0.05);
}

TEST(RobotHolonomicVelocityTerm, HandComputedValues) {
  const RobotHolonomicVelocityTerm t = MakeTerm();
  // Sideways left 0.5 m in 0.5 s: vy = 1 > 0.35 -> 0.65; vx = 0.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0.5, 0}, {0.5}}, 1), 0.65, 1e-12);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0.5, 0}, {0.5}}, 0), 0.0, 1e-12);
  // Heading +90 degrees, moving +x in the map is moving to the robot's right: vy = -1 -> 0.65.
  EXPECT_NEAR(Residual(t, {{0, 0, M_PI / 2}, {1, 0, M_PI / 2}, {1.0}}, 1), 0.65, 1e-12);
  EXPECT_NEAR(Residual(t, {{0, 0, M_PI / 2}, {1, 0, M_PI / 2}, {1.0}}, 0), 0.0, 1e-12);
  // Forward 1 m/s -> 0.35; angular 2 rad/s -> 0.85.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {1, 0, 0}, {1.0}}, 0), 0.35, 1e-12);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0, 1.0}, {0.5}}, 2), 0.85, 1e-12);
}

TEST(RobotHolonomicVelocityTerm, ZeroWhenWithinLimits) {
  const RobotHolonomicVelocityTerm t = MakeTerm();
  const auto e = testing::Eval(t, {{0, 0, 0.3}, {0.2, -0.2, 0.5}, {1.0}});
  ASSERT_TRUE(e.ok);
  for (double r : e.residuals) EXPECT_EQ(r, 0.0);
  EXPECT_FALSE(testing::Eval(t, {{0, 0, 0}, {0, 0, 0}, {0.0}}).ok);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}, {0.3}});
}

TEST(RobotHolonomicVelocityTerm, JacobianMatchesCentralDifferences) {
  const RobotHolonomicVelocityTerm t = MakeTerm();
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p = testing::RandomPose(rng);
    return Blocks{p, testing::NextPose(rng, p), testing::RandomDt(rng)};
  });
  EXPECT_GT(s.active, 200);
}

}  // namespace
}  // namespace coopnav::planner
