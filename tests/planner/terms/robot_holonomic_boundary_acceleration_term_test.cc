#include "planner/terms/robot_holonomic_boundary_acceleration_term.h"

#include <gtest/gtest.h>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;
using Boundary = RobotHolonomicBoundaryAccelerationTerm::Boundary;

TEST(RobotHolonomicBoundaryAccelerationTerm, StartUsesTheMeasuredVelocity) {
  RobotHolonomicBoundaryAccelerationTerm t(Boundary::kStart, 0.3, 0.4, 0.05);
  const Blocks first_pair{{0, 0, 0}, {0.1, 0.1, 0}, {0.5}};  // vx = vy = 0.2 m/s
  // At rest: a_x = a_y = 0.4 -> 0.15 each.
  EXPECT_NEAR(Residual(t, first_pair, 0), 0.15, 1e-12);
  EXPECT_NEAR(Residual(t, first_pair, 1), 0.15, 1e-12);
  // Measured strafing left at 0.5 m/s: a_y = (0.2 - 0.5) / 0.5 = -0.6 -> 0.35.
  t.set_reference_velocity({0.2, 0.5, 0.0});
  EXPECT_NEAR(Residual(t, first_pair, 0), 0.0, 1e-12);
  EXPECT_NEAR(Residual(t, first_pair, 1), 0.35, 1e-12);
  EXPECT_EQ(Residual(t, first_pair, 2), 0.0);
}

TEST(RobotHolonomicBoundaryAccelerationTerm, GoalUsesTheGoalVelocity) {
  RobotHolonomicBoundaryAccelerationTerm t(Boundary::kGoal, 0.3, 0.4, 0.05);
  const Blocks last_pair{{0, 0, 0}, {0.2, 0, 0}, {0.5}};  // vx = 0.4 m/s
  EXPECT_NEAR(Residual(t, last_pair, 0), 0.55, 1e-12);    // stop: (0 - 0.4) / 0.5 = -0.8
  t.set_reference_velocity({0.4, 0.0, 0.0});
  EXPECT_NEAR(Residual(t, last_pair, 0), 0.0, 1e-12);
  EXPECT_FALSE(testing::Eval(t, {{0, 0, 0}, {0, 0, 0}, {0.0}}).ok);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}, {0.3}});
}

TEST(RobotHolonomicBoundaryAccelerationTerm, JacobianMatchesCentralDifferences) {
  for (Boundary b : {Boundary::kStart, Boundary::kGoal}) {
    RobotHolonomicBoundaryAccelerationTerm t(b, 0.3, 0.4, 0.05);
    t.set_reference_velocity({0.3, -0.2, 0.4});
    const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
      const auto p = testing::RandomPose(rng);
      return Blocks{p, testing::NextPose(rng, p, 0.4, 0.5), testing::RandomDt(rng)};
    });
    EXPECT_GT(s.active, 200);
  }
}

}  // namespace
}  // namespace coopnav::planner
