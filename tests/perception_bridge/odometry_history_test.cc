#include "perception_bridge/odometry_history.h"

#include <gtest/gtest.h>

#include <numbers>

namespace coopnav::perception {
namespace {

TEST(OdometryHistory, InterpolatesPositionAndHeadingAcrossPi) {
  OdometryHistory h(OdometryHistoryOptions{});
  ASSERT_EQ(h.Add(Time::FromSeconds(1.0), {0.0, 0.0, 3.0}), CycleStatus::kOk);
  ASSERT_EQ(h.Add(Time::FromSeconds(1.1), {1.0, 2.0, -3.0}), CycleStatus::kOk);
  const auto p = h.PoseAt(Time::FromSeconds(1.025));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 0.25, 1e-9);
  EXPECT_NEAR(p->y, 0.5, 1e-9);
  // Shortest arc from 3.0 to -3.0 goes through pi: +0.283 rad in total, a quarter of it.
  EXPECT_NEAR(p->theta, 3.0 + 0.25 * (2 * std::numbers::pi - 6.0), 1e-9);
}

TEST(OdometryHistory, ExtrapolatesOnlyALittleAndNeverBeforeTheOldest) {
  OdometryHistory h(OdometryHistoryOptions{});  // 0.05 s
  h.Add(Time::FromSeconds(1.0), {0.0, 0.0, 0.0});
  h.Add(Time::FromSeconds(1.1), {0.1, 0.0, 0.0});
  const auto p = h.PoseAt(Time::FromSeconds(1.14));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 0.14, 1e-9);
  EXPECT_FALSE(h.PoseAt(Time::FromSeconds(1.16)));
  EXPECT_FALSE(h.PoseAt(Time::FromSeconds(0.99)));
  EXPECT_EQ(h.counters().lookups_failed, 2u);
}

TEST(OdometryHistory, RejectsBadSamplesAndRefusesLongGaps) {
  OdometryHistory h(OdometryHistoryOptions{});  // gap 0.5 s
  h.Add(Time::FromSeconds(1.0), {0.0, 0.0, 0.0});
  EXPECT_EQ(h.Add(Time::FromSeconds(1.0), {1.0, 0.0, 0.0}), CycleStatus::kInvalidInput);
  // 0.1 s older than the newest: a late sample (a step back would be > 0.25 s), dropped.
  EXPECT_EQ(h.Add(Time::FromSeconds(0.9), {1.0, 0.0, 0.0}), CycleStatus::kInvalidInput);
  EXPECT_EQ(h.Add(Time::FromSeconds(2.0), {std::nan(""), 0.0, 0.0}), CycleStatus::kInvalidInput);
  EXPECT_EQ(h.counters().out_of_order, 2u);
  EXPECT_EQ(h.counters().non_finite, 1u);
  h.Add(Time::FromSeconds(2.0), {1.0, 0.0, 0.0});
  EXPECT_FALSE(h.PoseAt(Time::FromSeconds(1.5)));
  EXPECT_TRUE(h.PoseAt(Time::FromSeconds(2.0)));
}

// The stamp clock steps back 10 s: the first sample on the new time base restarts the history
// (else it would reject samples for 10 s), the old poses are gone, the new ones interpolate.
TEST(OdometryHistory, StepBackBeyondTheResetAgeRestartsTheHistory) {
  OdometryHistory h(OdometryHistoryOptions{});  // reset if older by > 0.25 s
  for (int i = 0; i <= 10; ++i) h.Add(Time::FromSeconds(100.0 + 0.02 * i), {0.02 * i, 0.0, 0.0});
  ASSERT_EQ(h.size(), 11u);
  EXPECT_EQ(h.Add(Time::FromSeconds(90.2), {5.0, 1.0, 0.0}), CycleStatus::kOk);
  EXPECT_EQ(h.counters().resets, 1u);
  EXPECT_EQ(h.size(), 1u);
  EXPECT_EQ(h.Add(Time::FromSeconds(90.3), {5.1, 1.0, 0.0}), CycleStatus::kOk);
  ASSERT_TRUE(h.PoseAt(Time::FromSeconds(90.25)));
  EXPECT_NEAR(h.PoseAt(Time::FromSeconds(90.25))->x, 5.05, 1e-9);
  EXPECT_FALSE(h.PoseAt(Time::FromSeconds(100.1)));  // the old time base is gone
  EXPECT_EQ(h.counters().out_of_order, 0u);
}

// SetResetAge (the daemon's run-time odometry timeout) moves the boundary; the samples stay.
TEST(OdometryHistory, SetResetAgeMovesTheRestartBoundary) {
  OdometryHistory h(OdometryHistoryOptions{});  // 0.25 s
  for (int i = 0; i <= 10; ++i) h.Add(Time::FromSeconds(100.0 + 0.1 * i), {0.1 * i, 0.0, 0.0});
  h.SetResetAge(1.0);
  EXPECT_EQ(h.size(), 11u);
  EXPECT_EQ(h.Add(Time::FromSeconds(100.5), {9.0, 0.0, 0.0}), CycleStatus::kInvalidInput);
  EXPECT_EQ(h.counters().resets, 0u);
  EXPECT_EQ(h.size(), 11u);
  h.SetResetAge(0.1);
  EXPECT_EQ(h.Add(Time::FromSeconds(100.8), {9.0, 0.0, 0.0}), CycleStatus::kOk);
  EXPECT_EQ(h.counters().resets, 1u);
  EXPECT_EQ(h.size(), 1u);
}

// Exactly at the reset age (and below) a sample is only late: dropped, the history kept.
TEST(OdometryHistory, LateSampleWithinTheResetAgeIsDroppedNotAReset) {
  OdometryHistoryOptions o;
  o.reset_if_older_by_s = 0.25;
  OdometryHistory h(o);
  h.Add(Time::FromSeconds(10.0), {0.0, 0.0, 0.0});
  h.Add(Time::FromSeconds(10.5), {0.5, 0.0, 0.0});
  EXPECT_EQ(h.Add(Time::FromSeconds(10.25), {9.0, 0.0, 0.0}), CycleStatus::kInvalidInput);
  EXPECT_EQ(h.Add(Time::FromSeconds(10.3), {9.0, 0.0, 0.0}), CycleStatus::kInvalidInput);
  EXPECT_EQ(h.counters().out_of_order, 2u);
  EXPECT_EQ(h.counters().resets, 0u);
  EXPECT_EQ(h.size(), 2u);
  EXPECT_NEAR(h.Newest()->x, 0.5, 1e-12);
  // 0.26 s older: a step back.
  EXPECT_EQ(h.Add(Time::FromSeconds(10.24), {9.0, 0.0, 0.0}), CycleStatus::kOk);
  EXPECT_EQ(h.counters().resets, 1u);
  EXPECT_NEAR(h.Newest()->x, 9.0, 1e-12);
}

// A non-finite sample never resets, whatever its stamp.
TEST(OdometryHistory, NonFiniteSampleNeverResets) {
  OdometryHistory h(OdometryHistoryOptions{});
  h.Add(Time::FromSeconds(10.0), {1.0, 0.0, 0.0});
  EXPECT_EQ(h.Add(Time::FromSeconds(1.0), {std::nan(""), 0.0, 0.0}), CycleStatus::kInvalidInput);
  EXPECT_EQ(h.counters().resets, 0u);
  EXPECT_EQ(h.size(), 1u);
}

TEST(OdometryHistory, RingKeepsTheNewestCapacitySamples) {
  OdometryHistoryOptions o;
  o.capacity = 10;
  OdometryHistory h(o);
  for (int i = 0; i < 25; ++i) h.Add(Time::FromSeconds(0.01 * i), {0.01 * i, 0.0, 0.0});
  EXPECT_EQ(h.size(), 10u);
  EXPECT_FALSE(h.PoseAt(Time::FromSeconds(0.145)));
  ASSERT_TRUE(h.PoseAt(Time::FromSeconds(0.155)));
  EXPECT_NEAR(h.PoseAt(Time::FromSeconds(0.155))->x, 0.155, 1e-9);
}

}  // namespace
}  // namespace coopnav::perception
