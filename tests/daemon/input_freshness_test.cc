#include "daemon/input_freshness.h"

#include <gtest/gtest.h>

namespace coopnav::daemon {
namespace {

TEST(InputFreshness, NeverReceivedIsStale) {
  InputFreshness f(FreshnessOptions{});
  EXPECT_FALSE(f.AllFresh(Time::FromSeconds(10)));
  EXPECT_EQ(f.StaleReason(Time::FromSeconds(10)), "odometry never received");
}

TEST(InputFreshness, EachInputTimesOutOnItsOwn) {
  FreshnessOptions o;  // odom 0.25 s, scan 0.5 s, tracks 0.5 s
  InputFreshness f(o);
  const Time t0 = Time::FromSeconds(10);
  f.OdomArrived(t0);
  f.ScanArrived(t0);
  f.TracksArrived(t0);
  EXPECT_TRUE(f.AllFresh(t0 + Duration::FromSeconds(0.2)));
  EXPECT_EQ(f.StaleReason(t0 + Duration::FromSeconds(0.3)), "odometry stale (0.30 s old, timeout 0.25 s)");
  f.OdomArrived(t0 + Duration::FromSeconds(0.5));
  EXPECT_EQ(f.StaleReason(t0 + Duration::FromSeconds(0.6)), "laser scan stale (0.60 s old, timeout 0.50 s)");
}

TEST(InputFreshness, OptionalTracksDoNotStopTheRobot) {
  FreshnessOptions o;
  o.tracks_required = false;
  InputFreshness f(o);
  const Time t0 = Time::FromSeconds(1);
  f.OdomArrived(t0);
  f.ScanArrived(t0);
  EXPECT_TRUE(f.AllFresh(t0));
  EXPECT_EQ(f.StaleReason(t0), "");
}

}  // namespace
}  // namespace coopnav::daemon
