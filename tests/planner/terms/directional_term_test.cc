#include "planner/terms/directional_term.h"

#include <gtest/gtest.h>

#include "planner/terms/penalties.h"
#include "tests/planner/terms/social_blocks.h"

namespace coopnav::planner {
namespace {

using testing::PairBlocks;
using testing::Residual;

// Robot at the origin moving +x at 1 m/s; human 2 m ahead at 1 m/s, three ways.
const testing::Blocks kHeadOn = PairBlocks(0, 0, 1, 0, 2, 0, -1, 0);     // c_dir = 2*2/4 = 1
const testing::Blocks kCrossing = PairBlocks(0, 0, 1, 0, 2, 0, 0, 1);    // c_dir = 2/4 = 0.5
const testing::Blocks kDiverging = PairBlocks(0, 0, -1, 0, 2, 0, 1, 0);  // c_dir = -4/4 = -1

TEST(DirectionalTerm, HeadOnCostsMoreThanCrossingMoreThanDiverging) {
  const DirectionalTerm t(0.2, 0.05);  // bound from above at 0.2 - 0.05
  const double head_on = Residual(t, kHeadOn);
  const double crossing = Residual(t, kCrossing);
  const double diverging = Residual(t, kDiverging);
  EXPECT_NEAR(head_on, 0.85, 1e-12);
  EXPECT_NEAR(crossing, 0.35, 1e-12);
  EXPECT_EQ(diverging, 0.0);
  EXPECT_GT(head_on, crossing);
  EXPECT_GT(crossing, diverging);
  // The printed eq. 6, (threshold + eps) - c_dir when c_dir < threshold + eps, orders them the
  // other way round: it charges only the diverging pair. That is why we bound from above.
  double unused = 0.0;
  EXPECT_EQ(PenaltyBelow(1.0, 0.2, 0.05, &unused), 0.0);
  EXPECT_EQ(PenaltyBelow(0.5, 0.2, 0.05, &unused), 0.0);
  EXPECT_NEAR(PenaltyBelow(-1.0, 0.2, 0.05, &unused), 1.25, 1e-12);
}

TEST(DirectionalTerm, CloserAndFasterCostMore) {
  const DirectionalTerm t(0.2, 0.05);
  const double at_2m = Residual(t, kHeadOn);
  const double at_1m = Residual(t, PairBlocks(0, 0, 1, 0, 1, 0, -1, 0));     // c_dir = 2 -> 1.85
  const double fast = Residual(t, PairBlocks(0, 0, 1.5, 0, 2, 0, -1.5, 0));  // c_dir = 1.5
  EXPECT_NEAR(at_1m, 1.85, 1e-12);
  EXPECT_NEAR(fast, 1.35, 1e-12);
  EXPECT_GT(at_1m, at_2m);
  EXPECT_GT(fast, at_2m);
}

TEST(DirectionalTerm, DefaultThresholdOnlyChargesCloseFastApproaches) {
  const DirectionalTerm t(5.0, 0.05);
  EXPECT_EQ(Residual(t, kHeadOn), 0.0);
  // 0.35 m apart closing at 2 m/s: c_dir = 2 / 0.35 = 5.714 -> 0.764.
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 1, 0, 0.35, 0, -1, 0)), 2.0 / 0.35 - 4.95, 1e-12);
  // Coincident centres: finite.
  const auto e = testing::Eval(t, PairBlocks(0, 0, 1, 0, 0, 0, -1, 0));
  EXPECT_TRUE(e.ok);
  EXPECT_TRUE(testing::AllFinite(e.residuals));
  testing::ExpectJacobianFullyWritten(t, PairBlocks(0, 0, 1, 0, 0, 0, -1, 0));
}

TEST(DirectionalTerm, JacobianMatchesCentralDifferences) {
  const DirectionalTerm t(0.5, 0.05);
  const auto s = testing::CheckJacobianAtRandomStates(t, testing::RandomPairBlocks);
  EXPECT_GT(s.active, 150);
}

}  // namespace
}  // namespace coopnav::planner
