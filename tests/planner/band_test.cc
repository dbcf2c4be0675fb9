#include "planner/band.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace coopnav::planner {
namespace {

TEST(BandSetTest, RobotBandIsAStraightLineDrivenAtCruiseSpeed) {
  BandSet bands(3, 50);
  bands.InitializeRobot({0.0, 0.0, 0.3}, {3.0, 0.0, 0.0}, 0.5, 0.3, 3);
  // 3 m at 0.5 m/s in 0.3 s steps: 0.15 m per step, 20 intervals, 21 poses.
  ASSERT_EQ(bands.num_poses(), 21);
  EXPECT_NEAR(bands.duration_s(), 6.0, 1e-12);
  for (int i = 0; i + 1 < bands.num_poses(); ++i) EXPECT_NEAR(bands.dt_value(i), 0.3, 1e-12);
  EXPECT_NEAR(bands.pose(0, 10)[0], 1.5, 1e-12);
  EXPECT_EQ(bands.pose(0, 0)[2], 0.3);   // measured heading kept
  EXPECT_EQ(bands.pose(0, 10)[2], 0.0);  // along the line
}

TEST(BandSetTest, RobotBandIsClampedToCapacityWithLongerIntervals) {
  BandSet bands(1, 10);
  bands.InitializeRobot({0.0, 0.0, 0.0}, {9.0, 0.0, 0.0}, 0.5, 0.3, 3);
  EXPECT_EQ(bands.num_poses(), 10);
  EXPECT_NEAR(bands.duration_s(), 18.0, 1e-12);  // still 9 m at 0.5 m/s
}

TEST(BandSetTest, HumanBandSamplesThePredictionAtTheSharedGridTimes) {
  BandSet bands(2, 50);
  bands.InitializeRobot({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, 0.5, 0.3, 3);
  bands.SetNumHumans(1);
  // Walking at (-1, 0.5) m/s from (5, 0), predicted every 0.5 s for 5 s.
  std::vector<PredictedSample> path;
  for (int k = 1; k <= 10; ++k) path.push_back({0.5 * k, {5.0 - 0.5 * k, 0.25 * k}});
  bands.InitializeHuman(1, {5.0, 0.0, M_PI}, path, 100.0);
  ASSERT_EQ(bands.num_poses(1), bands.num_poses());  // horizon beyond the grid: whole grid
  double t = 0.0;
  for (int i = 0; i < bands.num_poses(); ++i) {
    const double tc = std::min(t, 5.0);  // held at the last sample
    EXPECT_NEAR(bands.pose(1, i)[0], 5.0 - tc, 1e-9) << i;
    EXPECT_NEAR(bands.pose(1, i)[1], 0.5 * tc, 1e-9) << i;
    if (i + 1 < bands.num_poses()) t += bands.dt_value(i);
  }
  EXPECT_NEAR(bands.pose(1, 3)[2], std::atan2(0.5, -1.0), 1e-9);  // heading along the motion
}

TEST(BandSetTest, ResizeSplitsLongIntervalsInEveryBandAndKeepsTheDuration) {
  BandSet bands(2, 50);
  bands.InitializeRobot({0.0, 0.0, 0.0}, {1.2, 0.0, 0.0}, 1.0, 0.3, 3);  // 5 poses, dt 0.3
  bands.SetNumHumans(1);
  for (int i = 0; i < bands.num_poses(); ++i) bands.SetPose(1, i, {5.0, 1.0 * i, 0.0});
  *bands.dt(1) = 0.9;  // between poses 1 and 2
  const double duration = bands.duration_s();
  ASSERT_TRUE(bands.Resize(0.3, 0.1, 3));
  EXPECT_EQ(bands.num_poses(), 6);
  EXPECT_NEAR(bands.duration_s(), duration, 1e-12);
  EXPECT_NEAR(bands.dt_value(1), 0.45, 1e-12);
  EXPECT_NEAR(bands.dt_value(2), 0.45, 1e-12);
  // The new pose 2 is the midpoint in the robot band and in the human band alike.
  EXPECT_NEAR(bands.pose(0, 2)[0], 0.45, 1e-12);
  EXPECT_NEAR(bands.pose(1, 2)[1], 1.5, 1e-12);
  EXPECT_NEAR(bands.pose(1, 3)[1], 2.0, 1e-12);  // old pose 2 moved to index 3
  // 0.45 > 0.4: a second pass splits again.
  EXPECT_TRUE(bands.Resize(0.3, 0.1, 3));
  EXPECT_EQ(bands.num_poses(), 8);
  for (int i = 0; i + 1 < bands.num_poses(); ++i) EXPECT_LE(bands.dt_value(i), 0.4) << i;
}

TEST(BandSetTest, ResizeMergesShortIntervalsButKeepsFirstAndLastPose) {
  BandSet bands(2, 50);
  bands.InitializeRobot({0.0, 0.0, 0.0}, {2.4, 0.0, 0.0}, 1.0, 0.3, 3);  // 9 poses
  bands.SetNumHumans(1);
  for (int i = 0; i < bands.num_poses(); ++i) bands.SetPose(1, i, {0.0, 1.0 * i, 0.0});
  for (int i = 0; i + 1 < bands.num_poses(); ++i) *bands.dt(i) = 0.1;
  const double duration = bands.duration_s();
  ASSERT_TRUE(bands.Resize(0.3, 0.1, 3));
  EXPECT_LT(bands.num_poses(), 9);
  EXPECT_GE(bands.num_poses(), 3);
  EXPECT_NEAR(bands.duration_s(), duration, 1e-12);
  EXPECT_EQ(bands.pose(0, 0)[0], 0.0);
  EXPECT_NEAR(bands.pose(0, bands.num_poses() - 1)[0], 2.4, 1e-12);  // goal kept
  EXPECT_EQ(bands.pose(1, bands.num_poses() - 1)[1], 8.0);           // human end kept
  EXPECT_FALSE(BandSet(bands).Resize(0.3, 10.0, 3));                 // inside hysteresis
}

TEST(BandSetTest, ResizeReportsASplitAndAMergeThatKeepTheCount) {
  BandSet bands(2, 50);
  bands.InitializeRobot({0.0, 0.0, 0.0}, {1.8, 0.0, 0.0}, 1.0, 0.3, 3);  // 7 poses, dt 0.3
  bands.SetNumHumans(1);
  for (int i = 0; i < bands.num_poses(); ++i) bands.SetPose(1, i, {5.0, 1.0 * i, 0.0});
  *bands.dt(0) = 0.6;   // split: a pose inserted after pose 0
  *bands.dt(4) = 0.05;  // merge: a pose removed further on
  const double moved = bands.pose(0, 1)[0];
  ASSERT_TRUE(bands.Resize(0.3, 0.1, 3));
  EXPECT_EQ(bands.num_poses(), 7);  // the same count, but poses moved to other indices
  EXPECT_NE(bands.pose(0, 1)[0], moved);
  EXPECT_NEAR(bands.pose(0, 1)[0], 0.5 * moved, 1e-12);
}

TEST(BandSetTest, PruneDropsTheElapsedPosesFromEveryBand) {
  BandSet bands(2, 50);
  bands.InitializeRobot({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, 0.5, 0.3, 3);  // 21 poses
  bands.SetNumHumans(1);
  for (int i = 0; i < bands.num_poses(); ++i) bands.SetPose(1, i, {10.0 - i, 0.0, 0.0});
  // t = 0.3 and 0.6 have passed; the robot followed the plan (0.5 m/s: at x = 0.325).
  ASSERT_TRUE(bands.PrunePassed(0.65, 3, {0.325, 0.0}));
  EXPECT_EQ(bands.num_poses(), 19);
  EXPECT_NEAR(bands.pose(0, 0)[0], 0.3, 1e-12);
  EXPECT_EQ(bands.pose(1, 0)[0], 8.0);
  // 0.05 s into the third interval: it keeps only what is left of it (pose 0 becomes the
  // measured pose part-way along it; with the whole 0.3 s the first interval's velocity, the
  // command, would drop by the consumed fraction every cycle).
  EXPECT_NEAR(bands.dt_value(0), 0.25, 1e-12);
  EXPECT_NEAR(bands.dt_value(1), 0.3, 1e-12);
  bands.SetPose(0, 0, {0.325, 0.0, 0.0});
  // No pose passed: the first interval shrinks to what is left at the planned speed.
  EXPECT_FALSE(bands.PrunePassed(0.2, 3, {0.425, 0.0}));
  EXPECT_NEAR(bands.dt_value(0), 0.05, 1e-12);
  EXPECT_TRUE(bands.PrunePassed(100.0, 3, {3.0, 0.0}));  // never below min_poses
  EXPECT_EQ(bands.num_poses(), 3);
}

// A robot that did not move (it waited, or its base lagged) is not asked to catch up: the first
// interval keeps the planned speed, i.e. its whole duration for the whole distance.
TEST(BandSetTest, PruneKeepsThePlannedSpeedOfARobotThatDidNotMove) {
  BandSet bands(1, 50);
  bands.InitializeRobot({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, 0.5, 0.3, 3);  // 0.15 m per 0.3 s
  EXPECT_FALSE(bands.PrunePassed(0.1, 3, {0.0, 0.0}));
  EXPECT_NEAR(bands.dt_value(0), 0.3, 1e-12);
  // Half-way along the first interval after 0.1 s (ahead of the plan): 0.15 s left at 0.5 m/s.
  bands.SetPose(0, 0, {0.0, 0.0, 0.0});
  EXPECT_FALSE(bands.PrunePassed(0.1, 3, {0.075, 0.0}));
  EXPECT_NEAR(bands.dt_value(0), 0.15, 1e-12);
}

TEST(BandSetTest, BulgeRightShiftsInteriorPosesToTheRightOfTheChord) {
  BandSet bands(1, 30);
  bands.InitializeRobot({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, 0.5, 0.3, 3);  // 21 poses along +x
  bands.BulgeRight(0, 0.4);
  const int n = bands.num_poses();
  EXPECT_EQ(bands.pose(0, 0)[1], 0.0);      // the ends stay
  EXPECT_EQ(bands.pose(0, n - 1)[1], 0.0);
  EXPECT_NEAR(bands.pose(0, n / 2)[1], -0.4, 1e-9);  // right of +x is -y
  for (int i = 1; i + 1 < n; ++i) EXPECT_LT(bands.pose(0, i)[1], 0.0);
}

TEST(BandSetTest, HumanBandCoversOnlyItsHorizonAndFollowsTheGridThroughResizes) {
  BandSet bands(2, 60);
  bands.InitializeRobot({0.0, 0.0, 0.0}, {6.0, 0.0, 0.0}, 1.0, 0.3, 3);  // 21 poses, dt 0.3
  bands.SetNumHumans(1);
  const std::vector<PredictedSample> path = {{10.0, {-10.0, 5.0}}};  // (-1, 0.5) m/s from (0, 0)
  bands.InitializeHuman(1, {0.0, 0.0, 0.0}, path, 1.5);
  EXPECT_EQ(bands.num_poses(1), 6);  // t = 0, 0.3, ..., 1.5
  EXPECT_NEAR(bands.pose(1, 5)[0], -1.5, 1e-9);
  // A split inside the human band lengthens it; one after its end does not.
  *bands.dt(1) = 0.9;
  *bands.dt(15) = 0.9;
  ASSERT_TRUE(bands.Resize(0.3, 0.1, 3));
  EXPECT_EQ(bands.num_poses(), 23);
  EXPECT_EQ(bands.num_poses(1), 7);
  EXPECT_NEAR(bands.pose(1, 2)[0], -0.45, 1e-9);  // midpoint of -0.3 and -0.6
  EXPECT_NEAR(bands.pose(1, 6)[0], -1.5, 1e-9);   // the old last pose, one index later
  // Pruning 0.75 s (= 0.3 + 0.45) drops two poses from both bands; extending to a 2 s horizon
  // re-grows the human band along the (new) prediction at the grid times.
  ASSERT_TRUE(bands.PrunePassed(0.75, 3, bands.pose2d(0, 2).Position()));
  EXPECT_EQ(bands.num_poses(), 21);
  EXPECT_EQ(bands.num_poses(1), 5);
  const std::vector<PredictedSample> standing = {{10.0, {-1.0, 0.5}}};
  EXPECT_TRUE(bands.ExtendHuman(1, standing, 2.0));
  double t = 0.0;
  int within = 1;
  while (within < bands.num_poses() && t + bands.dt_value(within - 1) <= 2.0 + 1e-9) {
    t += bands.dt_value(within - 1);
    ++within;
  }
  EXPECT_EQ(within, 7);  // t = 0, 0.45, 0.75, 1.05, 1.35, 1.65, 1.95
  EXPECT_EQ(bands.num_poses(1), within);
  for (int i = 0; i < bands.num_poses(1); ++i) EXPECT_TRUE(std::isfinite(bands.pose(1, i)[0]));
  EXPECT_FALSE(bands.ExtendHuman(1, standing, 2.0));
}

}  // namespace
}  // namespace coopnav::planner
