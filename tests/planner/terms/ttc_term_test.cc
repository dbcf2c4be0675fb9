#include "planner/terms/ttc_term.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/planner/terms/social_blocks.h"

namespace coopnav::planner {
namespace {

using testing::PairBlocks;
using testing::Residual;

// Robot radius 0.34, human radius 0.3 (R = 0.64), tau = 5 s, alpha = 1, graze band 0.1, eps 0.05.
TtcTerm MakeTerm(double alpha = 1.0, double graze_band = 0.1) {
  return TtcTerm(0.34, 0.3, 5.0, alpha, graze_band, 0.05);
}

TEST(TtcTerm, HeadOnHandValue) {
  const TtcTerm t = MakeTerm();
  // 5 m apart, closing at 2 m/s: ttc = (5 - 0.64) / 2 = 2.18 s; r = (5.05 - 2.18) / 25.
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 1, 0, 5, 0, -1, 0)), (5.05 - 2.18) / 25.0, 1e-12);
  // Same geometry with different dts (the velocities are what matters).
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 1, 0, 5, 0, -1, 0, 0.3, 0.7)), (5.05 - 2.18) / 25.0,
              1e-12);
  // alpha scales the cost.
  EXPECT_NEAR(Residual(MakeTerm(2.0), PairBlocks(0, 0, 1, 0, 5, 0, -1, 0)),
              2.0 * (5.05 - 2.18) / 25.0, 1e-12);
  // Only the robot moving, 3 m apart at 1 m/s: ttc = 2.36 s; r = (5.05 - 2.36) / 9.
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 0, 1, 0, 3, 0, 0)), (5.05 - 2.36) / 9.0, 1e-12);
}

TEST(TtcTerm, ZeroWhenNoCollisionAheadOrLaterThanTau) {
  const TtcTerm t = MakeTerm();
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, -1, 0, 5, 0, 1, 0)), 0.0);     // diverging
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 1, 0, 5, 2, -1, 0)), 0.0);     // passing 2 m apart
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 1, 0, 20, 0, -1, 0)), 0.0);    // ttc = 9.68 s > 5.05
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 0, 0, 5, 0, 0, 0)), 0.0);      // both standing
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 1e-12, 0, 5, 0, 0, 0)), 0.0);  // creeping: finite, 0
}

TEST(TtcTerm, OverlapCostsTheMostAndStaysFinite) {
  const TtcTerm t = MakeTerm();
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 1, 0, 0.5, 0, 0, 0)), 5.05 / 0.25, 1e-12);
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, -1, 0, 0.5, 0, 0, 0)), 5.05 / 0.25, 1e-12);
  const auto coincident = testing::Eval(t, PairBlocks(1, 1, 0, 0, 1, 1, 0, 0));
  EXPECT_TRUE(coincident.ok);
  EXPECT_TRUE(std::isfinite(coincident.residuals[0]));
  EXPECT_GT(coincident.residuals[0], 5.05 / 0.25);
  testing::ExpectJacobianFullyWritten(t, PairBlocks(1, 1, 0, 0, 1, 1, 0, 0));
  testing::ExpectJacobianFullyWritten(t, PairBlocks(0, 0, 1, 0, 0.5, 0, 0, 0));
  EXPECT_FALSE(testing::Eval(t, PairBlocks(0, 0, 1, 0, 5, 0, -1, 0, 0.0, 1.0)).ok);
}

TEST(TtcTerm, ContinuousThroughAGrazingPass) {
  // Sweep the human's lateral offset through R = 0.64 (collision -> near miss).
  const TtcTerm tapered = MakeTerm(1.0, 0.1);
  const TtcTerm printed = MakeTerm(1.0, 0.0);
  double max_step_tapered = 0.0;
  double max_step_printed = 0.0;
  double prev_t = Residual(tapered, PairBlocks(0, 0, 1, 0, 5, 0.5, -1, 0));
  double prev_p = Residual(printed, PairBlocks(0, 0, 1, 0, 5, 0.5, -1, 0));
  for (double y = 0.5; y <= 0.8; y += 1e-4) {
    const double rt = Residual(tapered, PairBlocks(0, 0, 1, 0, 5, y, -1, 0));
    const double rp = Residual(printed, PairBlocks(0, 0, 1, 0, 5, y, -1, 0));
    max_step_tapered = std::max(max_step_tapered, std::abs(rt - prev_t));
    max_step_printed = std::max(max_step_printed, std::abs(rp - prev_p));
    prev_t = rt;
    prev_p = rp;
  }
  EXPECT_EQ(prev_t, 0.0);
  EXPECT_LT(max_step_tapered, 1e-3);
  // The printed eq. 5 jumps by about (5.05 - 2.5) / 25.4 at the grazing point.
  EXPECT_GT(max_step_printed, 0.08);
  // Away from grazing the taper changes nothing.
  EXPECT_EQ(Residual(tapered, PairBlocks(0, 0, 1, 0, 5, 0.1, -1, 0)),
            Residual(printed, PairBlocks(0, 0, 1, 0, 5, 0.1, -1, 0)));
}

TEST(TtcTerm, JacobianMatchesCentralDifferences) {
  for (double graze_band : {0.1, 0.0}) {
    const TtcTerm t = MakeTerm(1.0, graze_band);
    const auto s = testing::CheckJacobianAtRandomStates(t, testing::RandomPairBlocks, 1500, 99,
                                                        graze_band > 0 ? 1e-5 : 1e-3);
    EXPECT_GT(s.active, 150);
  }
}

}  // namespace
}  // namespace coopnav::planner
