#include "planner/terms/passing_speed_term.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/terms/social_blocks.h"

namespace coopnav::planner {
namespace {

using testing::PairBlocks;
using testing::Residual;

// Robot radius 0.25, human 0.3 (reach 0.55); limit 0.3 m/s within 0.45 m of the person,
// 0.7 m/s beyond 1.2 m; eps 0.05.
PassingSpeedTerm Term() { return PassingSpeedTerm(0.25, 0.3, 0.45, 1.2, 0.3, 0.7, 0.05); }

// |v| with the term's smoothing (delta 0.01 m/s).
double SmoothSpeed(double v) { return std::sqrt(v * v + 1e-4) - 0.01; }

TEST(PassingSpeedTerm, AllowedSpeedRampsSmoothlyFromNearToFar) {
  const PassingSpeedTerm t = Term();
  double slope = 0.0;
  EXPECT_DOUBLE_EQ(t.AllowedSpeed(0.2, &slope), 0.3);
  EXPECT_EQ(slope, 0.0);
  EXPECT_DOUBLE_EQ(t.AllowedSpeed(2.0, &slope), 0.7);
  EXPECT_EQ(slope, 0.0);
  // Half way (0.825 m): smoothstep 0.5 -> 0.5, slope 0.4 * 1.5 / 0.75 = 0.8 per metre.
  EXPECT_NEAR(t.AllowedSpeed(0.825, &slope), 0.5, 1e-12);
  EXPECT_NEAR(slope, 0.8, 1e-12);
}

TEST(PassingSpeedTerm, HandComputedValues) {
  const PassingSpeedTerm t = Term();
  // Person 1.0 m ahead (surface 0.45): robot at 0.7 m/s -> limit 0.3, r = 0.7s - 0.25.
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 0.7, 0, 1.0, 0, -1, 0)), SmoothSpeed(0.7) - 0.25, 1e-12);
  // Same distance, robot at 0.2 m/s: below 0.3 - 0.05, zero.
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 0.2, 0, 1.0, 0, -1, 0)), 0.0);
  // Person 2 m to the side (surface 1.45, beyond far): full speed costs nothing.
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 0.64, 0, 0, 2.0, 0, 0)), 0.0);
  // Half way (centre 1.375 m, surface 0.825): limit 0.5, robot 0.6 -> 0.6s - 0.45.
  EXPECT_NEAR(Residual(t, PairBlocks(0, 0, 0, 0.6, 1.375, 0, 0, 0)), SmoothSpeed(0.6) - 0.45,
              1e-12);
  // The person's own velocity does not matter.
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 0.7, 0, 1.0, 0, -1, 0)),
            Residual(t, PairBlocks(0, 0, 0.7, 0, 1.0, 0, 1, 1)));
  // Standing robot next to a person, even overlapping: nothing to slow down.
  EXPECT_EQ(Residual(t, PairBlocks(0, 0, 0, 0, 0.3, 0, 1, 0)), 0.0);
  // Coincident centres, moving: finite, the speed part only.
  const auto e = testing::Eval(t, PairBlocks(0, 0, 0.5, 0, 0, 0, 0, 0));
  EXPECT_TRUE(e.ok);
  EXPECT_TRUE(testing::AllFinite(e.residuals));
  EXPECT_NEAR(e.residuals[0], SmoothSpeed(0.5) - 0.25, 1e-12);
  testing::ExpectJacobianFullyWritten(t, PairBlocks(0, 0, 0.5, 0, 0, 0, 0, 0));
}

TEST(PassingSpeedTerm, ClosingInWhileFastCostsMoreThanAtADistance) {
  const PassingSpeedTerm t = Term();
  const double near = Residual(t, PairBlocks(0, 0, 0.7, 0, 1.1, 0, 0, 0));
  const double mid = Residual(t, PairBlocks(0, 0, 0.7, 0, 1.4, 0, 0, 0));
  const double far = Residual(t, PairBlocks(0, 0, 0.7, 0, 1.7, 0, 0, 0));
  EXPECT_GT(near, mid);
  EXPECT_GT(mid, far);
}

TEST(PassingSpeedTerm, JacobianMatchesCentralDifferences) {
  const PassingSpeedTerm t = Term();
  const auto s = testing::CheckJacobianAtRandomStates(t, testing::RandomPairBlocks);
  EXPECT_GT(s.active, 150);
}

}  // namespace
}  // namespace coopnav::planner
