#include "planner/terms/human_nominal_speed_term.h"

#include <gtest/gtest.h>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

TEST(HumanNominalSpeedTerm, PullsTowardsThePaceFromBothSides) {
  HumanNominalSpeedTerm t(1.1);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.5, 0, 0}, {0.5}}), -0.1, 1e-12);  // 1.0 m/s: too slow
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0.6, 0}, {0.5}}), 0.1, 1e-12);   // 1.2 m/s: too fast
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.55, 0, 0}, {0.5}}), 0.0, 1e-12);  // at the pace
  // Faster than the pace but under the limit still costs: humans keep their pace, not the
  // fastest one.
  EXPECT_GT(Residual(t, {{0, 0, 0}, {0.6, 0, 0}, {0.5}}), 0.0);
  t.set_nominal_speed(0.0);  // a standing person: zero, finite, Jacobian finite
  EXPECT_EQ(Residual(t, {{1, 1, 0}, {1, 1, 0}, {0.5}}), 0.0);
  testing::ExpectJacobianFullyWritten(t, {{1, 1, 0}, {1, 1, 0}, {0.5}});
}

TEST(HumanNominalSpeedTerm, JacobianMatchesCentralDifferences) {
  const HumanNominalSpeedTerm t(1.1);
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p = testing::RandomPose(rng);
    return Blocks{p, testing::NextPose(rng, p), testing::RandomDt(rng)};
  });
  EXPECT_EQ(s.active, 1000);
}

}  // namespace
}  // namespace coopnav::planner
