#include "planner/terms/penalties.h"

#include <gtest/gtest.h>

#include <random>

namespace coopnav::planner {
namespace {

TEST(Penalties, BelowAboveIntervalHandValues) {
  double d = 0.0;
  EXPECT_DOUBLE_EQ(PenaltyBelow(0.3, 0.5, 0.1, &d), 0.3);  // 0.6 - 0.3
  EXPECT_EQ(d, -1.0);
  EXPECT_EQ(PenaltyBelow(0.7, 0.5, 0.1, &d), 0.0);
  EXPECT_EQ(d, 0.0);
  EXPECT_DOUBLE_EQ(PenaltyAbove(1.0, 0.7, 0.05, &d), 0.35);  // 1.0 - 0.65
  EXPECT_EQ(d, 1.0);
  EXPECT_EQ(PenaltyAbove(0.6, 0.7, 0.05, &d), 0.0);
  EXPECT_DOUBLE_EQ(PenaltyInterval(-0.5, -0.4, 0.7, 0.05, &d), 0.15);  // -0.35 - (-0.5)
  EXPECT_EQ(d, -1.0);
  EXPECT_DOUBLE_EQ(PenaltyInterval(1.0, -0.4, 0.7, 0.05, &d), 0.35);
  EXPECT_EQ(d, 1.0);
  EXPECT_EQ(PenaltyInterval(0.2, -0.4, 0.7, 0.05, &d), 0.0);
  EXPECT_EQ(d, 0.0);
}

TEST(Penalties, ObstacleEq3HandValuesAndContinuity) {
  double d = 0.0;
  // d_o = 0.2, eps = 0.05, S = 1: bound 0.25.
  EXPECT_EQ(PenaltyObstacle(0.3, 0.2, 0.05, 1.0, &d), 0.0);
  EXPECT_NEAR(PenaltyObstacle(0.2, 0.2, 0.05, 1.0, &d), 0.05 / 1.2, 1e-15);
  EXPECT_NEAR(PenaltyObstacle(-0.2, 0.2, 0.05, 1.0, &d), 0.45, 1e-15);
  EXPECT_EQ(d, -1.0);
  // Continuous at d = 0 and at the bound.
  EXPECT_NEAR(PenaltyObstacle(1e-12, 0.2, 0.05, 3.0, &d),
              PenaltyObstacle(-1e-12, 0.2, 0.05, 3.0, &d), 1e-10);
  EXPECT_NEAR(PenaltyObstacle(0.25 - 1e-12, 0.2, 0.05, 3.0, &d), 0.0, 1e-10);
  // S > 0 costs less than the plain hinge between 0 and the bound; S = 0 is the plain hinge.
  double dh = 0.0;
  EXPECT_LT(PenaltyObstacle(0.1, 0.2, 0.05, 2.0, &d), PenaltyBelow(0.1, 0.2, 0.05, &dh));
  EXPECT_DOUBLE_EQ(PenaltyObstacle(0.1, 0.2, 0.05, 0.0, &d), PenaltyBelow(0.1, 0.2, 0.05, &dh));
}

TEST(Penalties, DerivativesMatchCentralDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x_dist(-1.0, 1.0);
  const double h = 1e-7;
  for (int i = 0; i < 2000; ++i) {
    const double x = x_dist(rng);
    double d = 0.0;
    double unused = 0.0;
    PenaltyBelow(x, 0.1, 0.05, &d);
    EXPECT_NEAR(
        d,
        (PenaltyBelow(x + h, 0.1, 0.05, &unused) - PenaltyBelow(x - h, 0.1, 0.05, &unused)) /
            (2 * h),
        1e-6);
    PenaltyAbove(x, 0.1, 0.05, &d);
    EXPECT_NEAR(
        d,
        (PenaltyAbove(x + h, 0.1, 0.05, &unused) - PenaltyAbove(x - h, 0.1, 0.05, &unused)) /
            (2 * h),
        1e-6);
    PenaltyInterval(x, -0.3, 0.4, 0.05, &d);
    EXPECT_NEAR(d,
                (PenaltyInterval(x + h, -0.3, 0.4, 0.05, &unused) -
                 PenaltyInterval(x - h, -0.3, 0.4, 0.05, &unused)) /
                    (2 * h),
                1e-6);
    PenaltyObstacle(x, 0.3, 0.05, 2.5, &d);
    EXPECT_NEAR(d,
                (PenaltyObstacle(x + h, 0.3, 0.05, 2.5, &unused) -
                 PenaltyObstacle(x - h, 0.3, 0.05, 2.5, &unused)) /
                    (2 * h),
                1e-6)
        << x;
  }
}

}  // namespace
}  // namespace coopnav::planner
