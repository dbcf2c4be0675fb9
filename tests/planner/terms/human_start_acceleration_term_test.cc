#include "planner/terms/human_start_acceleration_term.h"

#include <gtest/gtest.h>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

TEST(HumanStartAccelerationTerm, UsesTheTrackedVelocity) {
  // linear 0.6, angular 0.8, eps 0.05.
  HumanStartAccelerationTerm t(0.6, 0.8, 0.05);
  const Blocks first_pair{{0, 0, 0}, {0, -0.6, 0}, {0.5}};  // 1.2 m/s sideways, w1 = 0
  // From rest: a = 1.2 / 0.5 = 2.4 > 0.55 -> 1.85.
  EXPECT_NEAR(Residual(t, first_pair, 0), 1.85, 1e-12);
  // Tracked at 1.2 m/s: zero (direction does not matter for a walking speed).
  t.set_start_velocity(1.2, 0.0);
  EXPECT_NEAR(Residual(t, first_pair, 0), 0.0, 1e-12);
  // Tracked at 1.5 m/s, the band slows to 1.2: a = -0.6 -> 0.05.
  t.set_start_velocity(1.5, 0.0);
  EXPECT_NEAR(Residual(t, first_pair, 0), 0.05, 1e-12);
  // Tracked turning at 1 rad/s, band not turning: alpha = -2 -> 1.25.
  t.set_start_velocity(1.2, 1.0);
  EXPECT_NEAR(Residual(t, first_pair, 1), 1.25, 1e-12);
  EXPECT_FALSE(testing::Eval(t, {{0, 0, 0}, {0, 0, 0}, {0.0}}).ok);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}, {0.3}});
}

TEST(HumanStartAccelerationTerm, JacobianMatchesCentralDifferences) {
  HumanStartAccelerationTerm t(0.6, 0.8, 0.05);
  t.set_start_velocity(1.0, 0.3);
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p = testing::RandomPose(rng);
    return Blocks{p, testing::NextPose(rng, p, 0.5, 0.5), testing::RandomDt(rng)};
  });
  EXPECT_GT(s.active, 200);
}

}  // namespace
}  // namespace coopnav::planner
