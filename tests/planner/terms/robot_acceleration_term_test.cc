#include "planner/terms/robot_acceleration_term.h"

#include <gtest/gtest.h>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

// linear 0.3, angular 0.4, eps 0.05.
RobotAccelerationTerm MakeTerm() { return RobotAccelerationTerm(0.3, 0.4, 0.05); }

TEST(RobotAccelerationTerm, HandComputedValues) {
  const RobotAccelerationTerm t = MakeTerm();
  // v1 = 0.4, v2 = 0.8, dt 0.5 + 0.5: a = 2 * 0.4 / 1 = 0.8 > 0.25 -> 0.55.
  const Blocks speeding_up{{0, 0, 0}, {0.2, 0, 0}, {0.6, 0, 0}, {0.5}, {0.5}};
  EXPECT_NEAR(Residual(t, speeding_up, 0), 0.55, 1e-12);
  EXPECT_EQ(Residual(t, speeding_up, 1), 0.0);
  // Braking from 0.8 to 0.4 m/s over dt 1 + 1: a = 2 (0.4 - 0.8) / 2 = -0.4 -> 0.15.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.8, 0, 0}, {1.2, 0, 0}, {1.0}, {1.0}}, 0), 0.15, 1e-12);
  // Angular: w1 = 0, w2 = 1 rad/s, dt 0.5 + 0.5: alpha = 2 -> 2 - 0.35 = 1.65.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0.5}, {0.5}, {0.5}}, 1), 1.65, 1e-12);
}

TEST(RobotAccelerationTerm, ZeroAtConstantVelocity) {
  const RobotAccelerationTerm t = MakeTerm();
  const auto e = testing::Eval(t, {{0, 0, 0.1}, {0.3, 0, 0.2}, {0.6, 0, 0.3}, {0.5}, {0.5}});
  ASSERT_TRUE(e.ok);
  // Same turn rate on both pairs; speeds differ only by the mean-heading projection (a = -0.024).
  EXPECT_EQ(e.residuals[0], 0.0);
  EXPECT_EQ(e.residuals[1], 0.0);
  EXPECT_EQ(testing::Residual(t, {{0, 0, 0}, {0.3, 0, 0}, {0.6, 0, 0}, {0.5}, {0.5}}, 0), 0.0);
  EXPECT_FALSE(testing::Eval(t, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0.5}, {0.0}}).ok);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0.5}, {0.5}});
}

TEST(RobotAccelerationTerm, JacobianMatchesCentralDifferences) {
  const RobotAccelerationTerm t = MakeTerm();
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
