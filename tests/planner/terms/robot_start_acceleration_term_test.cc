#include "planner/terms/robot_start_acceleration_term.h"

#include <gtest/gtest.h>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

TEST(RobotStartAccelerationTerm, UsesTheMeasuredStartVelocity) {
  RobotStartAccelerationTerm t(0.3, 0.4, 0.05);
  const Blocks slow_first_pair{{0, 0, 0}, {0.1, 0, 0}, {0.5}};  // v1 = 0.2 m/s, w1 = 0
  // At rest: a = 0.2 / 0.5 = 0.4 > 0.25 -> 0.15.
  EXPECT_NEAR(Residual(t, slow_first_pair, 0), 0.15, 1e-12);
  // Moving at 0.5 m/s: a = (0.2 - 0.5) / 0.5 = -0.6 < -0.25 -> 0.35.
  t.set_start_velocity(0.5, 0.0);
  EXPECT_NEAR(Residual(t, slow_first_pair, 0), 0.35, 1e-12);
  // Moving at 0.2 m/s already: zero.
  t.set_start_velocity(0.2, 0.0);
  EXPECT_EQ(Residual(t, slow_first_pair, 0), 0.0);
  // Turning at 1 rad/s and the band stops turning: alpha = -1 / 0.5 = -2 -> 1.65.
  t.set_start_velocity(0.2, 1.0);
  EXPECT_NEAR(Residual(t, slow_first_pair, 1), 1.65, 1e-12);
  EXPECT_FALSE(testing::Eval(t, {{0, 0, 0}, {0, 0, 0}, {-1.0}}).ok);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}, {0.3}});
}

TEST(RobotStartAccelerationTerm, JacobianMatchesCentralDifferences) {
  RobotStartAccelerationTerm t(0.3, 0.4, 0.05);
  t.set_start_velocity(0.4, -0.3);
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p = testing::RandomPose(rng);
    return Blocks{p, testing::NextPose(rng, p, 0.4, 0.5), testing::RandomDt(rng)};
  });
  EXPECT_GT(s.active, 200);
}

}  // namespace
}  // namespace coopnav::planner
