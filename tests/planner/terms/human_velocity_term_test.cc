#include "planner/terms/human_velocity_term.h"

#include <gtest/gtest.h>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

// max speed 1.3, max angular 1.1, eps 0.05.
HumanVelocityTerm MakeTerm() { return HumanVelocityTerm(1.3, 1.1, 0.05); }

TEST(HumanVelocityTerm, HandComputedValues) {
  const HumanVelocityTerm t = MakeTerm();
  // 1 m in 0.5 s: 2 m/s > 1.25 -> 0.75, whatever the direction (people side-step).
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {1, 0, 0}, {0.5}}, 0), 0.75, 1e-12);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, -1, 0}, {0.5}}, 0), 0.75, 1e-12);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {-0.6, 0.8, 0}, {0.5}}, 0), 0.75, 1e-12);
  // 1 rad in 0.5 s: 2 > 1.05 -> 0.95.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0, 1.0}, {0.5}}, 1), 0.95, 1e-12);
}

TEST(HumanVelocityTerm, ZeroWhenWithinLimitsAndFiniteWhenStanding) {
  const HumanVelocityTerm t = MakeTerm();
  const auto e = testing::Eval(t, {{0, 0, 0}, {1.0, 0, 0.5}, {1.0}});
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.residuals[0], 0.0);
  EXPECT_EQ(e.residuals[1], 0.0);
  testing::ExpectJacobianFullyWritten(t, {{1, 1, 0}, {1, 1, 0}, {0.3}});
  EXPECT_FALSE(testing::Eval(t, {{0, 0, 0}, {1, 0, 0}, {0.0}}).ok);
}

TEST(HumanVelocityTerm, JacobianMatchesCentralDifferences) {
  const HumanVelocityTerm t = MakeTerm();
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p = testing::RandomPose(rng);
    return Blocks{p, testing::NextPose(rng, p), testing::RandomDt(rng)};
  });
  EXPECT_GT(s.active, 200);
}

}  // namespace
}  // namespace coopnav::planner
