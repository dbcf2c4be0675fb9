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
  EXPECT_EQ(h.Add(Time::FromSeconds(0.5), {1.0, 0.0, 0.0}), CycleStatus::kInvalidInput);
  EXPECT_EQ(h.Add(Time::FromSeconds(2.0), {std::nan(""), 0.0, 0.0}), CycleStatus::kInvalidInput);
  EXPECT_EQ(h.counters().out_of_order, 2u);
  EXPECT_EQ(h.counters().non_finite, 1u);
  h.Add(Time::FromSeconds(2.0), {1.0, 0.0, 0.0});
  EXPECT_FALSE(h.PoseAt(Time::FromSeconds(1.5)));
  EXPECT_TRUE(h.PoseAt(Time::FromSeconds(2.0)));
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
