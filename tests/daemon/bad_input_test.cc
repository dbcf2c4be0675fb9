// Bad input, one case at a time (issue 9, "Bad input and faults"): the Navigator in lockstep
// (ManualClock, synchronous global planner) gets a well-formed world until the robot is under
// way, then one kind of bad input. Each test names the expected cycle status, state or reason
// and the command: finite, within the profile's limits, and zero where safety demands it.
// (navigator_property_test covers random mixtures of these; this file pins each case down.)
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <string>

#include "daemon/config_loader.h"
#include "daemon/navigator.h"
#include "tests/daemon/lockstep_scene.h"

namespace coopnav::daemon {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

NavigatorOptions TestOptions() {
  NavigatorOptions o = testing::LockstepOptions(11);
  o.daemon.loop.status_summary_hz = 10.0;  // a status every cycle: each reason is visible
  return o;
}

// A 12 x 8 m room (0.1 m cells, origin (-6, -4)) with walls and a 1 x 1 m pillar at (2..3, 2..3).
OccupancyGridMsg Room() {
  OccupancyGridMsg m = testing::WalledRoom();
  for (uint32_t y = 60; y < 70; ++y) {
    for (uint32_t x = 80; x < 90; ++x) m.data[y * m.width + x] = 100;
  }
  return m;
}

bool IsZero(const Twist2D& t) { return t.vx == 0.0 && t.vy == 0.0 && t.omega == 0.0; }

double ResidentMb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

// A Navigator plus a robot that does what it is told, with switches for each input.
class BadInput : public ::testing::Test {
 protected:
  BadInput()
      : options_(TestOptions()),
        clock_(Time::FromSeconds(1000.0)),
        nav_(options_, &clock_, /*worker_threaded=*/false) {}

  OdometryMsg GoodOdom(Time now) const {
    OdometryMsg o;
    o.header = {now, "map"};
    o.child_frame_id = "base_link";
    o.pose = robot_;
    o.twist = last_;
    return o;
  }
  LaserScanMsg GoodScan(Time now, size_t beams = 360) const {
    LaserScanMsg s;
    s.header = {now, "base_laser"};
    s.angle_min_rad = -3.1f;
    s.angle_increment_rad = 6.2f / static_cast<float>(beams - 1);
    s.angle_max_rad = 3.1f;
    s.range_min_m = 0.05f;
    s.range_max_m = 10.0f;
    s.ranges_m.assign(beams, INFINITY);
    return s;
  }
  TrackedHumansMsg GoodTracks(Time now) const {
    TrackedHumansMsg t;
    t.header = {now, "map"};
    return t;
  }

  // Advances 0.1 s, moves the robot by the last command, sends the enabled inputs, ticks and
  // checks the invariants that hold for any input.
  const TickOutput& Cycle() {
    clock_.Advance(Duration::FromSeconds(0.1));
    return CycleAt(clock_.Now());
  }
  // `extra` sends the case's bad input after the good ones (a scan needs odometry at its stamp).
  const TickOutput& CycleAt(Time now, const std::function<void(Time)>& extra = {}) {
    const double dt = 0.1;
    const double c = std::cos(robot_.theta), s = std::sin(robot_.theta);
    robot_.x += (c * last_.vx - s * last_.vy) * dt;
    robot_.y += (s * last_.vx + c * last_.vy) * dt;
    robot_.theta = NormalizeAngle(robot_.theta + last_.omega * dt);
    if (send_odom_) nav_.OnOdometry(GoodOdom(now), now);
    if (send_scan_) nav_.OnScan(GoodScan(now), now);
    if (send_tracks_) nav_.OnTrackedHumans(GoodTracks(now), now);
    if (extra) extra(now);
    const TickOutput& out = nav_.Tick(now);
    CheckLimits(out.command);
    last_ = out.command;
    return out;
  }
  void CheckLimits(const Twist2D& cmd) const {
    const VelocityLimits& lim = options_.daemon.robot.limits;
    ASSERT_TRUE(IsFinite(cmd));
    EXPECT_LE(cmd.vx, lim.max_forward_mps + 1e-9);
    EXPECT_GE(cmd.vx, -lim.max_backward_mps - 1e-9);
    EXPECT_LE(std::abs(cmd.vy), lim.max_lateral_mps + 1e-9);
    EXPECT_LE(std::abs(cmd.omega), lim.max_angular_radps + 1e-9);
  }

  // Map, goal at (4, 0) from (-4, 0), good inputs until the command moves the robot.
  void StartMoving(Pose2D goal = {4.0, 0.0, 0.0}) {
    nav_.OnMap(Room());
    nav_.OnGoal(PoseStampedMsg{{clock_.Now(), "map"}, goal});
    for (int k = 0; k < 100 && !Moving(); ++k) Cycle();
    ASSERT_TRUE(Moving()) << "not under way: " << nav_.reason();
    ASSERT_EQ(nav_.state(), NavState::kNavigating);
  }
  bool Moving() const { return std::abs(last_.vx) + std::abs(last_.omega) > 0.02; }

  NavigatorOptions options_;
  ManualClock clock_;
  Navigator nav_;
  Pose2D robot_{-4.0, 0.0, 0.0};
  Twist2D last_;
  bool send_odom_ = true, send_scan_ = true, send_tracks_ = true;
};

// Odometry with NaN or Inf anywhere is dropped: the robot keeps moving on the good samples that
// still arrive ... and stops within one cycle of the timeout once only bad ones arrive.
TEST_F(BadInput, NonFiniteOdometryIsDroppedThenStale) {
  StartMoving();
  send_odom_ = false;
  const double fields[] = {kNaN, kInf, -kInf};
  int k = 0;
  for (; k < 6; ++k) {
    clock_.Advance(Duration::FromSeconds(0.1));
    const Time now = clock_.Now();
    OdometryMsg o = GoodOdom(now);
    if (k % 2 == 0)
      o.pose.theta = fields[k % 3];
    else
      o.twist.vx = fields[(k + 1) % 3];
    nav_.OnOdometry(o, now);
    const TickOutput& out = CycleAt(now);
    ASSERT_TRUE(IsFinite(*nav_.perception().odometry().Newest()));
    // Last good sample at t0; odom_timeout_s 0.25: cycles at t0 + 0.1, 0.2 may move, from
    // t0 + 0.3 the command is zero with status stale_input.
    if (k >= 2) {
      EXPECT_EQ(out.cycle_status, CycleStatus::kStaleInput) << "cycle " << k;
      EXPECT_TRUE(IsZero(out.command)) << "cycle " << k;
      EXPECT_NE(out.status.reason.find("odometry stale"), std::string::npos) << out.status.reason;
    }
  }
  EXPECT_EQ(nav_.state(), NavState::kNavigating);  // stale is a stop, not a failure
  send_odom_ = true;                               // good odometry again: moving again
  for (k = 0; k < 30 && !Moving(); ++k) Cycle();
  EXPECT_TRUE(Moving());
}

// A scan whose geometry is non-finite is rejected (not fresh); NaN, Inf, negative, below
// range_min and absurd (1e30) ranges in a well-formed scan are beams, not a reason to stop.
TEST_F(BadInput, ScanGeometryGarbageIsStaleButBadRangesAreTolerated) {
  StartMoving();
  send_scan_ = false;
  for (int k = 0; k < 8; ++k) {
    clock_.Advance(Duration::FromSeconds(0.1));
    const Time now = clock_.Now();
    LaserScanMsg s = GoodScan(now);
    const float ranges[] = {NAN, INFINITY, -INFINITY, -3.0f, 0.01f, 1e30f, -0.0f, 5.0f};
    for (size_t i = 0; i < s.ranges_m.size(); ++i) s.ranges_m[i] = ranges[i % 8];
    const TickOutput& out = CycleAt(now, [&](Time at) { nav_.OnScan(s, at); });
    EXPECT_NE(out.cycle_status, CycleStatus::kStaleInput) << out.status.reason;
  }
  EXPECT_TRUE(Moving());
  const uint64_t rejected_before = nav_.perception().counters().obstacle_map.scans_rejected;
  for (int k = 0; k < 8; ++k) {
    clock_.Advance(Duration::FromSeconds(0.1));
    const Time now = clock_.Now();
    LaserScanMsg s = GoodScan(now);
    switch (k % 4) {
      case 0:
        s.angle_increment_rad = NAN;
        break;
      case 1:
        s.angle_min_rad = INFINITY;
        break;
      case 2:
        s.range_max_m = -1.0f;
        break;
      default:
        s.range_min_m = NAN;
        break;
    }
    const TickOutput& out = CycleAt(now, [&](Time at) { nav_.OnScan(s, at); });
    // scan_timeout_s 0.5: from the 5th cycle (0.5 s < age) on, zero.
    if (k >= 5) {
      EXPECT_EQ(out.cycle_status, CycleStatus::kStaleInput);
      EXPECT_TRUE(IsZero(out.command));
      EXPECT_NE(out.status.reason.find("laser scan stale"), std::string::npos) << out.status.reason;
    }
  }
  EXPECT_EQ(nav_.perception().counters().obstacle_map.scans_rejected, rejected_before + 8);
}

// 100 000 beams in one scan: accepted (a valid scan), the cycle stays finite and bounded.
TEST_F(BadInput, HundredThousandBeamScan) {
  StartMoving();
  send_scan_ = false;
  for (int k = 0; k < 5; ++k) {
    clock_.Advance(Duration::FromSeconds(0.1));
    const Time now = clock_.Now();
    LaserScanMsg s = GoodScan(now, 100000);
    for (size_t i = 0; i < s.ranges_m.size(); ++i) {
      s.ranges_m[i] = i % 7 == 0 ? NAN : 3.0f + static_cast<float>(i % 100) * 0.05f;
    }
    double insert_ms = 0.0;
    const TickOutput& out = CycleAt(now, [&](Time at) {
      const auto t0 = std::chrono::steady_clock::now();
      nav_.OnScan(s, at);
      insert_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    });
    std::printf("100000-beam scan inserted in %.1f ms, cycle status %s\n", insert_ms,
                std::string(ToString(out.cycle_status)).c_str());
    EXPECT_NE(out.cycle_status, CycleStatus::kStaleInput) << out.status.reason;
    EXPECT_LT(insert_ms, 5000.0);  // generous: a loaded 2-core machine, RelWithDebInfo
  }
}

// 200 people at 1 kHz (100 messages per 0.1 s cycle): the track filter keeps at most
// perception.track_filter.max_humans (32), the planner bands at most max_humans_in_band, and
// neither the process's memory nor the cycle's wall time grows with the flood.
TEST_F(BadInput, ThousandHertzTracksWithTwoHundredPeopleAreBounded) {
  StartMoving();
  send_tracks_ = false;
  const size_t cap = options_.perception.track_filter.max_humans;
  const size_t band_cap = static_cast<size_t>(options_.planner.cycle.max_humans_in_band);
  size_t max_tracks_seen = 0;
  size_t& max_tracks = max_tracks_seen;
  auto flood = [&](int cycles, double* max_tick_ms) {
    for (int k = 0; k < cycles; ++k) {
      const Time start = clock_.Now();
      for (int m = 1; m <= 100; ++m) {
        const Time stamp = start + Duration::FromMilliseconds(m);
        TrackedHumansMsg t;
        t.header = {stamp, "map"};
        for (int h = 0; h < 200; ++h) {
          HumanTrack ht;
          ht.id = static_cast<uint64_t>(h + 1);
          ht.pose = {-5.5 + 0.55 * (h % 20), -3.5 + 0.7 * (h / 20), 0.0};
          ht.velocity = {0.3, 0.0, 0.0};
          ht.pose.x += 0.3 * (stamp - Time::FromSeconds(1000.0)).Seconds();
          t.humans.push_back(ht);
        }
        nav_.OnTrackedHumans(t, stamp);
      }
      const auto t0 = std::chrono::steady_clock::now();
      const TickOutput& out = Cycle();
      *max_tick_ms = std::max(
          *max_tick_ms,
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      // max_humans caps each message (the nearest are kept); people dropped from later messages
      // stay until lost_timeout_s, so the total is bounded by the ids seen within that time.
      size_t updated = 0;
      Time newest;
      for (const auto& t : nav_.perception().tracks()) newest = std::max(newest, t.stamp);
      for (const auto& t : nav_.perception().tracks()) updated += t.stamp == newest ? 1 : 0;
      EXPECT_LE(updated, cap);
      max_tracks = std::max(max_tracks, nav_.perception().tracks().size());
      EXPECT_LE(nav_.perception().tracks().size(), 2 * cap);
      EXPECT_LE(nav_.predictions().size(), 2 * cap);
      if (out.publish_local_plan) {
        EXPECT_LE(out.local_plan.humans.size(), band_cap + 1);
      }
      EXPECT_NE(out.cycle_status, CycleStatus::kStaleInput) << out.status.reason;
    }
  };
  double warm_ms = 0.0, max_ms = 0.0;
  flood(20, &warm_ms);
  const double rss_before = ResidentMb();
  flood(40, &max_ms);
  const double rss_after = ResidentMb();
  std::printf(
      "tracks flood: max cycle %.1f ms, RSS %.1f -> %.1f MB, tracks max %zu, over "
      "capacity %llu\n",
      max_ms, rss_before, rss_after, max_tracks_seen,
      static_cast<unsigned long long>(nav_.perception().counters().tracks.over_capacity));
  EXPECT_GE(nav_.perception().tracks().size(), cap);
  // Every message had 200 - 32 too many (a few fewer when one stood inside the robot).
  EXPECT_GE(nav_.perception().counters().tracks.over_capacity, 60u * 100u * (200u - cap) * 9 / 10);
  EXPECT_LT(rss_after - rss_before, 16.0);
  EXPECT_LT(max_ms, 5000.0);
}

// The same id twice in one message: the second is dropped and counted, one track remains.
TEST_F(BadInput, DuplicateTrackIdsKeepTheFirst) {
  StartMoving();
  send_tracks_ = false;
  for (int k = 0; k < 5; ++k) {
    clock_.Advance(Duration::FromSeconds(0.1));
    const Time now = clock_.Now();
    TrackedHumansMsg t = GoodTracks(now);
    HumanTrack a;
    a.id = 7;
    a.pose = {2.0, -2.0, 0.0};
    HumanTrack b = a;
    b.pose = {-1.0, 3.0, 0.0};
    t.humans = {a, b};
    nav_.OnTrackedHumans(t, now);
    const TickOutput& out = CycleAt(now);
    EXPECT_NE(out.cycle_status, CycleStatus::kStaleInput);
  }
  ASSERT_EQ(nav_.perception().tracks().size(), 1u);
  EXPECT_NEAR(nav_.perception().tracks()[0].pose.x, 2.0, 0.05);
  EXPECT_EQ(nav_.perception().counters().tracks.duplicate_id, 5u);
}

// Stamps: out of order, 1 h in the future, 1 day in the past. None refreshes its input, so
// with only such samples every input goes stale and the robot stops.
TEST_F(BadInput, BadStampsNeverRefreshAnInput) {
  StartMoving();
  send_odom_ = send_scan_ = send_tracks_ = false;
  const Time last_good = clock_.Now();
  for (int k = 0; k < 8; ++k) {
    clock_.Advance(Duration::FromSeconds(0.1));
    const Time now = clock_.Now();
    const Time stamps[] = {last_good - Duration::FromSeconds(1.0),
                           now + Duration::FromSeconds(3600.0),
                           now - Duration::FromSeconds(86400.0)};
    const Time stamp = stamps[k % 3];
    OdometryMsg o = GoodOdom(now);
    o.header.stamp = stamp;
    nav_.OnOdometry(o, now);
    LaserScanMsg s = GoodScan(now);
    s.header.stamp = stamp;
    nav_.OnScan(s, now);
    TrackedHumansMsg t = GoodTracks(now);
    t.header.stamp = stamp;
    nav_.OnTrackedHumans(t, now);
    const TickOutput& out = CycleAt(now);
    if (k >= 2) {  // odom_timeout_s 0.25
      EXPECT_EQ(out.cycle_status, CycleStatus::kStaleInput);
      EXPECT_TRUE(IsZero(out.command));
    }
  }
  // The future sample did not lock good odometry out of the history.
  ASSERT_TRUE(nav_.perception().odometry().Newest().has_value());
  send_odom_ = send_scan_ = send_tracks_ = true;
  for (int k = 0; k < 30 && !Moving(); ++k) Cycle();
  EXPECT_TRUE(Moving());
}

// The stamp clock jumps 1 h forward: every input is stale (zero command); fresh inputs on
// the new time base make it move again.
TEST_F(BadInput, ClockJumpForwardStopsThenRecovers) {
  StartMoving();
  clock_.Advance(Duration::FromSeconds(3600.0));
  send_odom_ = send_scan_ = send_tracks_ = false;
  const TickOutput& out = CycleAt(clock_.Now());
  EXPECT_EQ(out.cycle_status, CycleStatus::kStaleInput);
  EXPECT_TRUE(IsZero(out.command));
  send_odom_ = send_scan_ = send_tracks_ = true;
  int k = 0;
  for (; k < 30 && !Moving(); ++k) Cycle();
  EXPECT_TRUE(Moving());
}

// The stamp clock jumps 10 s backwards and the inputs stop: every arrival is now 10 s "in the
// future", which InputFreshness treats as stale (more than 1 s ahead): zero at once, and zero
// as long as nothing arrives on the new time base.
TEST_F(BadInput, ClockJumpFarBackwardsStops) {
  StartMoving();
  clock_.Set(clock_.Now() - Duration::FromSeconds(10.0));
  send_odom_ = send_scan_ = send_tracks_ = false;
  for (int k = 0; k < 20; ++k) {
    const TickOutput& out = Cycle();
    EXPECT_EQ(out.cycle_status, CycleStatus::kStaleInput) << "cycle " << k;
    EXPECT_TRUE(IsZero(out.command)) << "cycle " << k;
  }
}

// The status summary is scheduled on the monotone loop time, not the stamp clock: after a 10 s
// step back with the inputs stopped, the 1 Hz summary (and the stale_input it reports) goes on
// every 10 cycles. It used to wait until the stamp clock had caught up with the last summary's
// stamp: no status at all for 10 s (100 cycles), since the state does not change.
TEST_F(BadInput, ClockJumpFarBackwardsKeepsTheStatusSummaryGoing) {
  StartMoving();
  RuntimeParameters slow = nav_.runtime();
  slow.status_summary_hz = 1.0;
  nav_.ApplyRuntime(slow);
  int since_status = 0;
  for (int k = 0; k < 15; ++k) since_status = Cycle().publish_status ? 0 : since_status + 1;
  clock_.Set(clock_.Now() - Duration::FromSeconds(10.0));
  send_odom_ = send_scan_ = send_tracks_ = false;
  int statuses = 0, longest_gap = 0;
  for (int k = 0; k < 30; ++k) {  // 3 s of loop time
    const TickOutput& out = Cycle();
    ++since_status;
    if (!out.publish_status) continue;
    longest_gap = std::max(longest_gap, since_status);
    since_status = 0;
    ++statuses;
    EXPECT_EQ(out.status.cycle_status, static_cast<uint8_t>(CycleStatus::kStaleInput));
    EXPECT_EQ(out.status.state, NavState::kNavigating);
    EXPECT_NE(out.status.reason.find("stale"), std::string::npos) << out.status.reason;
  }
  EXPECT_EQ(statuses, 3) << "summaries in the 3 s after the step";
  EXPECT_LE(longest_gap, 10) << "cycles between two statuses (1 Hz at 10 Hz)";
  std::printf("10 s step back, inputs stopped: %d statuses in 30 cycles, longest gap %d cycles\n",
              statuses, longest_gap);
}

// The stamp clock steps 10 s back (NTP, a driver restart) while the inputs go on: the
// odometry history (perception_bridge/odometry_history.cc) and the track filter
// (perception_bridge/track_filter.cc) restart from the first sample on the new time base
// instead of rejecting every sample until the clock has caught up (the robot stood still for
// the whole 10 s). The arrivals of the step's cycle are on the new base, so they are fresh.
TEST_F(BadInput, ClockJumpFarBackwardsRecoversWithinASecond) {
  StartMoving();
  clock_.Set(clock_.Now() - Duration::FromSeconds(10.0));
  int stopped = 0;
  for (int k = 0; k < 10; ++k) stopped += IsZero(Cycle().command) ? 1 : 0;
  EXPECT_TRUE(Moving()) << "odometry rejected as out of order: "
                        << nav_.perception().counters().odometry.out_of_order << ", tracks: "
                        << nav_.perception().counters().tracks.out_of_order;
  EXPECT_EQ(nav_.perception().counters().odometry.out_of_order, 0u);
  EXPECT_EQ(nav_.perception().counters().odometry.resets, 1u);
  EXPECT_EQ(nav_.perception().counters().tracks.stamp_resets, 1u);
  std::printf("10 s step back, inputs going on: %d of 10 cycles zero\n", stopped);
}

// After a backwards jump of less than 1 s (an NTP step), arrivals stamped before the jump look
// up to 1 s in the future; they used to count as fresh until the clock had caught up, so the
// robot kept moving for up to jump + timeout after its inputs stopped (0.9 + 0.25 s instead of
// 0.25 s). InputFreshness now bridges the step (daemon/input_freshness.h).
TEST_F(BadInput, ClockJumpSlightlyBackwardsThenInputsStopStopsWithinTimeout) {
  StartMoving();
  clock_.Set(clock_.Now() - Duration::FromSeconds(0.9));
  send_odom_ = send_scan_ = send_tracks_ = false;
  for (int k = 1; k <= 5; ++k) {
    const TickOutput& out = Cycle();
    // 0.3 s of loop time without any odometry (timeout 0.25 s) must stop the robot.
    if (k >= 3) {
      EXPECT_TRUE(IsZero(out.command))
          << "cycle " << k << " after the jump: " << ToString(out.cycle_status);
      EXPECT_EQ(out.cycle_status, CycleStatus::kStaleInput);
    }
  }
}

// The same step back with the inputs going on. Odometry and scans are on the new time base at
// once (the odometry history restarts: 0.8 s older than its newest sample is beyond the 0.25 s
// reset age); the track filter drops messages older than its last one until the clock has
// caught up (0.9 s is within its 1 s lost timeout, so it does not restart), so the tracks go
// stale 0.5 s after the step for the remaining 0.4 s: a short stop, then moving again.
TEST_F(BadInput, ClockJumpSlightlyBackwardsWithInputsMovesAgainWithinASecond) {
  StartMoving();
  clock_.Set(clock_.Now() - Duration::FromSeconds(0.9));
  int not_ok = 0;
  for (int k = 1; k <= 12; ++k) {
    const TickOutput& out = Cycle();
    if (out.cycle_status != CycleStatus::kOk) {
      ++not_ok;
      EXPECT_EQ(out.cycle_status, CycleStatus::kStaleInput);
      EXPECT_TRUE(IsZero(out.command));
    }
  }
  EXPECT_LE(not_ok, 5);
  EXPECT_TRUE(Moving());
  EXPECT_EQ(nav_.perception().counters().odometry.resets, 1u);
  std::printf("0.9 s step back, inputs going on: %d of 12 cycles stale\n", not_ok);
}

// A goal inside the pillar and a goal off the map: FAILED (the global planner proves it), a
// zero command, a reason that says why.
TEST_F(BadInput, GoalInsideAnObstacleFails) {
  StartMoving();
  nav_.OnGoal(PoseStampedMsg{{clock_.Now(), "map"}, {2.5, 2.5, 0.0}});
  for (int k = 0; k < 20 && nav_.state() != NavState::kFailed; ++k) Cycle();
  EXPECT_EQ(nav_.state(), NavState::kFailed) << nav_.reason();
  std::printf("goal in obstacle: %s\n", nav_.reason().c_str());
  // The limiter never limits stopping: once failed, the next cycle's command is zero.
  const TickOutput& out = Cycle();
  EXPECT_TRUE(IsZero(out.command));
  EXPECT_EQ(out.cycle_status, CycleStatus::kNoGoal);
}

TEST_F(BadInput, GoalOffTheMapFails) {
  StartMoving();
  nav_.OnGoal(PoseStampedMsg{{clock_.Now(), "map"}, {40.0, 0.0, 0.0}});
  for (int k = 0; k < 20 && nav_.state() != NavState::kFailed; ++k) Cycle();
  EXPECT_EQ(nav_.state(), NavState::kFailed) << nav_.reason();
  std::printf("goal off the map: %s\n", nav_.reason().c_str());
  EXPECT_TRUE(IsZero(Cycle().command));
}

// NaN or Inf in a goal: ignored, the current goal stays (and with none, nothing starts).
TEST_F(BadInput, NonFiniteGoalIsIgnored) {
  nav_.OnMap(Room());
  nav_.OnGoal(PoseStampedMsg{{clock_.Now(), "map"}, {kNaN, 0.0, 0.0}});
  nav_.OnGoal(PoseStampedMsg{{clock_.Now(), "map"}, {1.0, kInf, 0.0}});
  nav_.OnGoal(PoseStampedMsg{{clock_.Now(), "map"}, {1.0, 0.0, -kInf}});
  for (int k = 0; k < 10; ++k) {
    const TickOutput& out = Cycle();
    EXPECT_EQ(out.cycle_status, CycleStatus::kNoGoal);
    EXPECT_TRUE(IsZero(out.command));
  }
  EXPECT_EQ(nav_.state(), NavState::kIdle);
}

// No map ever: the goal is accepted but there is no global path, so the robot never moves.
TEST_F(BadInput, MapThatNeverArrivesNeverMoves) {
  nav_.OnGoal(PoseStampedMsg{{clock_.Now(), "map"}, {4.0, 0.0, 0.0}});
  for (int k = 0; k < 100; ++k) {
    const TickOutput& out = Cycle();
    ASSERT_TRUE(IsZero(out.command)) << "cycle " << k;
    EXPECT_EQ(out.cycle_status, CycleStatus::kNoPath);
  }
  EXPECT_NE(nav_.state(), NavState::kGoalReached);
  std::printf("without a map: state %d, reason '%s'\n", static_cast<int>(nav_.state()),
              nav_.reason().c_str());
}

// A person reported inside the robot's footprint is a bogus detection: dropped and counted,
// the robot is not frozen by it, and people next to it are kept.
TEST_F(BadInput, HumanInsideTheFootprintIsDropped) {
  StartMoving();
  send_tracks_ = false;
  for (int k = 0; k < 6; ++k) {
    clock_.Advance(Duration::FromSeconds(0.1));
    const Time now = clock_.Now();
    TrackedHumansMsg t = GoodTracks(now);
    HumanTrack inside;
    inside.id = 1;
    inside.pose = {robot_.x + 0.05, robot_.y, 0.0};
    HumanTrack aside;
    aside.id = 2;
    aside.pose = {robot_.x, robot_.y + 2.5, 0.0};
    t.humans = {inside, aside};
    nav_.OnTrackedHumans(t, now);
    const TickOutput& out = CycleAt(now);
    EXPECT_NE(out.cycle_status, CycleStatus::kStaleInput);
  }
  ASSERT_EQ(nav_.perception().tracks().size(), 1u);
  EXPECT_EQ(nav_.perception().tracks()[0].id, 2u);
  EXPECT_EQ(nav_.perception().counters().tracks.inside_robot, 6u);
}

}  // namespace
}  // namespace coopnav::daemon
