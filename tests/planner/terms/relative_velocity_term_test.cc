#include "planner/terms/relative_velocity_term.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/terms/social_blocks.h"

namespace coopnav::planner {
namespace {

using testing::PairBlocks;
using testing::Residual;

TEST(RelativeVelocityTerm, HandComputedValues) {
  const RelativeVelocityTerm t(1.5, 0.05);
  // Head-on 2 m apart, 1 m/s each: (V.C = 4 + |v_R| = 1 + 1) / 2 = 3 (|v_R| smooth: 0.99005).
  const double speed = std::sqrt(1.0 + 1e-4) - 0.01;
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 1, 0, 2, 0, -1, 0)), (4.0 + speed + 1.0) / 2.0 - 1.45,
              1e-12);
  // Robot standing, human walking away 2 m off: (0 + 0 + 1) / 2 = 0.5 -> 0.
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 0, 0, 2, 0, 1, 0)), 0.0);
  // Robot standing 0.5 m from a human: 1 / 0.5 = 2 -> 0.55 (being close costs by itself).
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 0, 0, 0.5, 0, 0, 0)), 0.55, 1e-12);
  // Coincident: finite.
  const auto e = testing::Eval(t, PairBlocks(0, 0, 0, 0, 0, 0, 0, 0));
  EXPECT_TRUE(e.ok);
  EXPECT_TRUE(testing::AllFinite(e.residuals));
  testing::ExpectJacobianFullyWritten(t, PairBlocks(0, 0, 0, 0, 0, 0, 0, 0));
}

TEST(RelativeVelocityTerm, JacobianMatchesCentralDifferences) {
  const RelativeVelocityTerm t(1.5, 0.05);
  const auto s = testing::CheckJacobianAtRandomStates(t, testing::RandomPairBlocks);
  EXPECT_GT(s.active, 150);
}

}  // namespace
}  // namespace coopnav::planner
