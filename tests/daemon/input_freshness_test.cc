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
  EXPECT_EQ(f.StaleReason(t0 + Duration::FromSeconds(0.3)),
            "odometry stale (0.30 s old, timeout 0.25 s)");
  f.OdomArrived(t0 + Duration::FromSeconds(0.5));
  EXPECT_EQ(f.StaleReason(t0 + Duration::FromSeconds(0.6)),
            "laser scan stale (0.60 s old, timeout 0.50 s)");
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

// The loop clock steps back 0.9 s right after the last arrival (period 0.1 s) and nothing
// arrives any more: the odometry must go stale 0.25 s after it arrived in loop time, not
// 0.9 + 0.25 s later when the clock has caught up.
TEST(InputFreshness, StepBackDoesNotExtendFreshness) {
  InputFreshness f(FreshnessOptions{});  // odometry 0.25 s
  const Time t0 = Time::FromSeconds(100);
  const Duration period = Duration::FromSeconds(0.1);
  for (int k = 0; k < 5; ++k) {
    const Time now = t0 + period * k;
    f.OdomArrived(now);
    f.ScanArrived(now);
    f.TracksArrived(now);
    ASSERT_TRUE(f.AllFresh(now));
  }
  const Time last = t0 + period * 4;
  const Time stepped = last - Duration::FromSeconds(0.9);
  // Checks 0.1, 0.2, 0.3 s after the last arrival (in loop time) on the stepped clock.
  EXPECT_TRUE(f.AllFresh(stepped + period));
  EXPECT_TRUE(f.AllFresh(stepped + period * 2));
  EXPECT_FALSE(f.AllFresh(stepped + period * 3));
  EXPECT_EQ(f.StaleReason(stepped + period * 3), "odometry stale (0.30 s old, timeout 0.25 s)");
  EXPECT_FALSE(f.AllFresh(stepped + period * 8));  // and stays stale when the clock catches up
  EXPECT_FALSE(f.AllFresh(last + Duration::FromSeconds(0.1)));
}

// After a step back, inputs on the new time base are fresh again at once, and age normally.
TEST(InputFreshness, InputsAfterAStepBackAreFreshAndAgeNormally) {
  InputFreshness f(FreshnessOptions{});
  const Time t0 = Time::FromSeconds(100);
  const Duration period = Duration::FromSeconds(0.1);
  f.OdomArrived(t0);
  f.ScanArrived(t0);
  f.TracksArrived(t0);
  ASSERT_TRUE(f.AllFresh(t0));
  ASSERT_TRUE(f.AllFresh(t0 + period));
  const Time stepped = t0 - Duration::FromSeconds(0.5);
  // The arrivals are what notices the step here (they come before the cycle's check).
  f.OdomArrived(stepped);
  f.ScanArrived(stepped);
  f.TracksArrived(stepped);
  EXPECT_TRUE(f.AllFresh(stepped));
  EXPECT_TRUE(f.AllFresh(stepped + Duration::FromSeconds(0.2)));
  EXPECT_EQ(f.StaleReason(stepped + Duration::FromSeconds(0.3)),
            "odometry stale (0.30 s old, timeout 0.25 s)");
}

// A step back of more than 1 s: every arrival from before it is stale at once.
TEST(InputFreshness, FarStepBackIsStaleAtOnce) {
  InputFreshness f(FreshnessOptions{});
  const Time t0 = Time::FromSeconds(100);
  f.OdomArrived(t0);
  f.ScanArrived(t0);
  f.TracksArrived(t0);
  ASSERT_TRUE(f.AllFresh(t0));
  const Time stepped = t0 - Duration::FromSeconds(10.0);
  EXPECT_FALSE(f.AllFresh(stepped));
  EXPECT_EQ(f.StaleReason(stepped), "odometry stale (arrived 10.00 s ahead of the loop clock)");
  f.OdomArrived(stepped + Duration::FromSeconds(0.05));
  EXPECT_EQ(f.StaleReason(stepped + Duration::FromSeconds(0.1)),
            "laser scan stale (arrived 9.90 s ahead of the loop clock)");
}

// The daemon reads the cycle's time before it drains the inputs, so an arrival slightly ahead
// of `now` without any clock step is normal: fresh, and its age counts from its arrival.
TEST(InputFreshness, ArrivalJustAfterTheCyclesTimeIsFresh) {
  InputFreshness f(FreshnessOptions{});
  const Time t0 = Time::FromSeconds(100);
  ASSERT_FALSE(f.AllFresh(t0));
  const Time arrival = t0 + Duration::FromSeconds(0.03);
  f.OdomArrived(arrival);
  f.ScanArrived(arrival);
  f.TracksArrived(arrival);
  EXPECT_TRUE(f.AllFresh(t0));
  EXPECT_TRUE(f.AllFresh(t0 + Duration::FromSeconds(0.27)));  // 0.24 s after it arrived
  EXPECT_FALSE(f.AllFresh(t0 + Duration::FromSeconds(0.29)));
}

// The daemon's order of events with fast scans: each cycle checks at its tick, then drains a
// scan that arrived 2 ms before the tick (the sleeper leaves it until after the publication),
// and odometry arrives every 20 ms. No clock stepped, so the loop time stays the clock's time,
// and ages are real: 60 s of this must not make 60 s look like 120 s (it did: every late scan
// counted as a step back and moved the loop time a period ahead).
TEST(InputFreshness, ScansDrainedAfterTheCheckAreNoClockStep) {
  InputFreshness f(FreshnessOptions{});
  const Time t0 = Time::FromSeconds(100);
  const Duration period = Duration::FromSeconds(0.1);
  const Duration odom_period = Duration::FromSeconds(0.02);
  for (int k = 0; k < 600; ++k) {
    const Time tick = t0 + period * k;
    if (k > 0) {
      ASSERT_TRUE(f.AllFresh(tick)) << k << ": " << f.StaleReason(tick);
      ASSERT_NEAR((f.LoopTime(tick) - tick).Seconds(), 0.0, 1e-9) << k;
    }
    f.ScanArrived(tick - Duration::FromMilliseconds(2));
    f.TracksArrived(tick - Duration::FromMilliseconds(30));  // a reader preempted for 30 ms
    for (int j = 0; j < 5; ++j) f.OdomArrived(tick + Duration::FromMilliseconds(1) + odom_period * j);
  }
  // And the tracks stop: stale 0.5 s after their last arrival, by the clock.
  const Time last_tracks = t0 + period * 599 - Duration::FromMilliseconds(30);
  const Time check = t0 + period * 604;
  f.OdomArrived(check - Duration::FromMilliseconds(1));
  f.ScanArrived(check - Duration::FromMilliseconds(1));
  ASSERT_NEAR((check - last_tracks).Seconds(), 0.53, 1e-9);
  EXPECT_EQ(f.StaleReason(check), "human tracks stale (0.53 s old, timeout 0.50 s)");
}

}  // namespace
}  // namespace coopnav::daemon
