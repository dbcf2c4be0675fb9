#include "planner/terms/human_acceleration_term.h"

#include <gtest/gtest.h>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

// linear 0.6, angular 0.8, eps 0.05.
HumanAccelerationTerm MakeTerm() { return HumanAccelerationTerm(0.6, 0.8, 0.05); }

TEST(HumanAccelerationTerm, HandComputedValues) {
  const HumanAccelerationTerm t = MakeTerm();
  // v1 = 0.4 (along x), v2 = 1.2 (along y): a = 2 * 0.8 / 1 = 1.6 > 0.55 -> 1.05.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.2, 0, 0}, {0.2, 0.6, 0}, {0.5}, {0.5}}, 0), 1.05, 1e-12);
  // Stopping from 1.2 m/s in dt 0.5 + 0.5: a = -2.4 -> 1.85.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.6, 0, 0}, {0.6, 0, 0}, {0.5}, {0.5}}, 0), 1.85, 1e-12);
  // Angular: 0 then 1 rad/s: alpha = 2 -> 1.25.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0.5}, {0.5}, {0.5}}, 1), 1.25, 1e-12);
}

TEST(HumanAccelerationTerm, ZeroAtConstantSpeed) {
  const HumanAccelerationTerm t = MakeTerm();
  const auto e = testing::Eval(t, {{0, 0, 0}, {0.5, 0, 0}, {0.5, 0.5, 0}, {0.5}, {0.5}});
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.residuals[0], 0.0);
  EXPECT_EQ(e.residuals[1], 0.0);
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0.5}, {0.5}});
}

TEST(HumanAccelerationTerm, JacobianMatchesCentralDifferences) {
  const HumanAccelerationTerm t = MakeTerm();
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p0 = testing::RandomPose(rng);
    const auto p1 = testing::NextPose(rng, p0, 0.5, 0.5);
    const auto p2 = testing::NextPose(rng, p1, 0.5, 0.5);
    return Blocks{p0, p1, p2, testing::RandomDt(rng), testing::RandomDt(rng)};
  });
  EXPECT_GT(s.active, 200);
}

}  // namespace
}  // namespace coopnav::planner
