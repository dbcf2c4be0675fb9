#include "planner/terms/robot_goal_acceleration_term.h"

#include <gtest/gtest.h>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

TEST(RobotGoalAccelerationTerm, UsesTheGoalVelocity) {
  RobotGoalAccelerationTerm t(0.3, 0.4, 0.05);
  const Blocks last_pair{{0, 0, 0}, {0.2, 0, 0}, {0.5}};  // v1 = 0.4 m/s
  // Stop at the goal: a = (0 - 0.4) / 0.5 = -0.8 -> 0.55.
  EXPECT_NEAR(Residual(t, last_pair, 0), 0.55, 1e-12);
  // Pass the goal at 0.4 m/s: zero.
  t.set_goal_velocity(0.4, 0.0);
  EXPECT_EQ(Residual(t, last_pair, 0), 0.0);
  // Pass it at 0.7 m/s: a = 0.3 / 0.5 = 0.6 -> 0.35.
  t.set_goal_velocity(0.7, 0.0);
  EXPECT_NEAR(Residual(t, last_pair, 0), 0.35, 1e-12);
  EXPECT_FALSE(testing::Eval(t, {{0, 0, 0}, {0, 0, 0}, {0.0}}).ok);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}, {0.3}});
}

TEST(RobotGoalAccelerationTerm, JacobianMatchesCentralDifferences) {
  RobotGoalAccelerationTerm t(0.3, 0.4, 0.05);
  t.set_goal_velocity(0.1, 0.2);
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p = testing::RandomPose(rng);
    return Blocks{p, testing::NextPose(rng, p, 0.4, 0.5), testing::RandomDt(rng)};
  });
  EXPECT_GT(s.active, 200);
}

}  // namespace
}  // namespace coopnav::planner
