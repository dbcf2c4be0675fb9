#include "planner/terms/robot_holonomic_acceleration_term.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

// linear 0.3, angular 0.4, eps 0.05.
RobotHolonomicAccelerationTerm MakeTerm() { return RobotHolonomicAccelerationTerm(0.3, 0.4, 0.05); }

TEST(RobotHolonomicAccelerationTerm, HandComputedValues) {
  const RobotHolonomicAccelerationTerm t = MakeTerm();
  // Lateral speed 0.4 then 0.8 m/s, dt 0.5 + 0.5: a_y = 0.8 -> 0.55; forward and angular 0.
  const Blocks strafing{{0, 0, 0}, {0, 0.2, 0}, {0, 0.6, 0}, {0.5}, {0.5}};
  EXPECT_NEAR(Residual(t, strafing, 1), 0.55, 1e-12);
  EXPECT_NEAR(Residual(t, strafing, 0), 0.0, 1e-12);
  EXPECT_EQ(Residual(t, strafing, 2), 0.0);
  // Forward 0.4 then 0.8 m/s: a_x = 0.8 -> 0.55.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.2, 0, 0}, {0.6, 0, 0}, {0.5}, {0.5}}, 0), 0.55, 1e-12);
  // Heading 90 degrees, moving +x in the map = to the right: vy = -0.4 then -0.8 -> 0.55.
  EXPECT_NEAR(
      Residual(t, {{0, 0, M_PI / 2}, {0.2, 0, M_PI / 2}, {0.6, 0, M_PI / 2}, {0.5}, {0.5}}, 1),
      0.55, 1e-12);
  // Angular 0 then 1 rad/s: alpha = 2 -> 1.65.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0.5}, {0.5}, {0.5}}, 2), 1.65, 1e-12);
}

TEST(RobotHolonomicAccelerationTerm, ZeroAtConstantVelocity) {
  const RobotHolonomicAccelerationTerm t = MakeTerm();
  const auto e = testing::Eval(t, {{0, 0, 0.3}, {0.2, -0.1, 0.3}, {0.4, -0.2, 0.3}, {0.5}, {0.5}});
  ASSERT_TRUE(e.ok);
  for (double r : e.residuals) EXPECT_NEAR(r, 0.0, 1e-15);
  EXPECT_FALSE(testing::Eval(t, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0.0}, {0.5}}).ok);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0.5}, {0.5}});
}

TEST(RobotHolonomicAccelerationTerm, JacobianMatchesCentralDifferences) {
  const RobotHolonomicAccelerationTerm t = MakeTerm();
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p0 = testing::RandomPose(rng);
    const auto p1 = testing::NextPose(rng, p0, 0.4, 0.5);
    const auto p2 = testing::NextPose(rng, p1, 0.4, 0.5);
    return Blocks{p0, p1, p2, testing::RandomDt(rng), testing::RandomDt(rng)};
  });
  EXPECT_GT(s.active, 200);
}

}  // namespace
}  // namespace coopnav::planner
