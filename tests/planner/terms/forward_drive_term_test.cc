#include "planner/terms/forward_drive_term.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

TEST(ForwardDriveTerm, PenalisesBackwardMotionOnly) {
  const ForwardDriveTerm t(0.0);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {-0.3, 0, 0}}), 0.3, 1e-12);
  EXPECT_EQ(Residual(t, {{0, 0, 0}, {0.3, 0, 0}}), 0.0);
  // Heading 90 degrees, moving -y: backwards by 0.4.
  EXPECT_NEAR(Residual(t, {{1, 1, M_PI / 2}, {1, 0.6, M_PI / 2}}), 0.4, 1e-12);
  // Sideways motion is not backwards (kinematics handles it).
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0.5, 0}}), 0.0, 1e-12);
  // With eps > 0 a margin is required: 0.05 forward still costs 0.1 - 0.05.
  EXPECT_NEAR(Residual(ForwardDriveTerm(0.1), {{0, 0, 0}, {0.05, 0, 0}}), 0.05, 1e-12);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}});
}

TEST(ForwardDriveTerm, JacobianMatchesCentralDifferences) {
  const ForwardDriveTerm t(0.0);
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p = testing::RandomPose(rng);
    return Blocks{p, testing::NextPose(rng, p)};
  });
  EXPECT_GT(s.active, 300);
}

}  // namespace
}  // namespace coopnav::planner
