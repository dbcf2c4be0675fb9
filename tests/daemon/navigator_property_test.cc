// A seeded property test of the Navigator in lockstep (issue 9): random input streams of
// thousands of cycles — odometry that integrates the commands, scans, people (random numbers,
// positions inside and around the robot, duplicate ids), goals, cancels — with NaN/Inf fields,
// stamps out of order, in the future and in the far past, and dropouts of every input. After
// every cycle:
//   - the command is finite;
//   - it is within the robot's velocity limits;
//   - speeding up or reversing on an axis respects the acceleration limit for the cycle's dt;
//   - it is zero whenever the test knows an input to be stale: no valid sample of it (finite,
//     stamped at its arrival) arrived within that input's timeout.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include "daemon/config_loader.h"
#include "daemon/navigator.h"
#include "tests/daemon/lockstep_scene.h"

namespace coopnav::daemon {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

NavigatorOptions FastOptions() {
  NavigatorOptions o = testing::LockstepOptions(5);
  o.planner.cycle.max_humans_in_band = 3;
  return o;
}

OccupancyGridMsg Room() { return testing::WalledRoom(); }

struct Stream {
  explicit Stream(uint32_t seed) : rng(seed) {}
  std::mt19937 rng;
  double U(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  bool P(double p) { return U(0.0, 1.0) < p; }
  int I(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }
  double Garbage() {
    switch (I(0, 2)) {
      case 0:
        return kNaN;
      case 1:
        return kInf;
      default:
        return -kInf;
    }
  }
};

enum class StampKind { kGood, kFuture, kFarPast, kOutOfOrder };

// The stamp of a sample arriving at `now`: good ones are at most 50 ms old.
Time MakeStamp(Stream& s, StampKind kind, Time now, Time previous) {
  switch (kind) {
    case StampKind::kGood:
      return now - Duration::FromSeconds(s.U(0.0, 0.05));
    case StampKind::kFuture:
      return now + Duration::FromSeconds(s.U(2.0, 1.0e5));
    case StampKind::kFarPast:
      return now - Duration::FromSeconds(s.U(5.0, 1.0e6));
    // Behind the previous sample, and older than any input's timeout.
    case StampKind::kOutOfOrder:
      return previous - Duration::FromSeconds(s.U(0.6, 3.0));
  }
  return now;
}

StampKind RandomStampKind(Stream& s, double bad) {
  if (!s.P(bad)) return StampKind::kGood;
  return static_cast<StampKind>(s.I(1, 3));
}

void RunProperty(uint32_t seed, int cycles) {
  const NavigatorOptions options = FastOptions();
  const VelocityLimits& lim = options.daemon.robot.limits;
  const FreshnessOptions& fresh = options.daemon.freshness;
  ManualClock clock(Time::FromSeconds(1000.0));
  Navigator nav(options, &clock, /*worker_threaded=*/false);
  Stream s(seed);
  nav.OnMap(Room());

  Pose2D robot{-4.0, 0.0, 0.0};
  Twist2D previous;
  Time prev_tick;
  Time last_odom_stamp, last_valid_odom, last_valid_scan, last_valid_tracks;
  // Dropout windows: until this time nothing (or only corrupted samples) of that input arrives.
  Time odom_down_until, scan_down_until, tracks_down_until;
  bool garbage_during_dropout = false;
  int moving_cycles = 0, stale_cycles = 0;

  for (int k = 0; k < cycles; ++k) {
    // Mostly 10 Hz, sometimes a late or early cycle.
    const double dt_s = s.P(0.05) ? s.U(0.01, 0.4) : 0.1;
    clock.Advance(Duration::FromSeconds(dt_s));
    const Time now = clock.Now();

    if (s.P(0.02)) {
      const double len = s.U(0.2, 2.0);
      garbage_during_dropout = s.P(0.5);
      switch (s.I(0, 3)) {
        case 0:
          odom_down_until = now + Duration::FromSeconds(len);
          break;
        case 1:
          scan_down_until = now + Duration::FromSeconds(len);
          break;
        case 2:
          tracks_down_until = now + Duration::FromSeconds(len);
          break;
        default:
          odom_down_until = scan_down_until = tracks_down_until = now + Duration::FromSeconds(len);
      }
    }
    // The robot does what it was told during the last cycle.
    const double c = std::cos(robot.theta), sn = std::sin(robot.theta);
    robot.x += (c * previous.vx - sn * previous.vy) * dt_s;
    robot.y += (sn * previous.vx + c * previous.vy) * dt_s;
    robot.theta = NormalizeAngle(robot.theta + previous.omega * dt_s);

    // Odometry.
    const bool odom_down = now < odom_down_until;
    if ((!odom_down && s.P(0.97)) || (odom_down && garbage_during_dropout)) {
      OdometryMsg o;
      const StampKind kind =
          odom_down ? static_cast<StampKind>(s.I(1, 3)) : RandomStampKind(s, 0.03);
      o.header = {MakeStamp(s, kind, now, last_odom_stamp), "map"};
      o.pose = robot;
      o.twist = previous;
      const bool poisoned = s.P(odom_down ? 0.5 : 0.03);
      if (poisoned) {
        double* fields[] = {&o.pose.x, &o.pose.y, &o.pose.theta, &o.twist.vx, &o.twist.omega};
        *fields[s.I(0, 4)] = s.Garbage();
      }
      nav.OnOdometry(o, now);
      if (kind == StampKind::kGood && !poisoned) {
        last_valid_odom = now;
        last_odom_stamp = o.header.stamp;
      }
    }
    // Laser scan: beams with NaN, Inf, negative and out-of-range values are normal input.
    const bool scan_down = now < scan_down_until;
    if ((!scan_down && s.P(0.9)) || (scan_down && garbage_during_dropout)) {
      LaserScanMsg scan;
      const StampKind kind =
          scan_down ? static_cast<StampKind>(s.I(1, 3)) : RandomStampKind(s, 0.03);
      scan.header = {MakeStamp(s, kind, now, now - Duration::FromSeconds(0.1)), "base_laser"};
      const int beams = s.I(10, 360);
      scan.angle_min_rad = -3.0f;
      scan.angle_increment_rad = 6.0f / static_cast<float>(beams);
      scan.angle_max_rad =
          scan.angle_min_rad + scan.angle_increment_rad * static_cast<float>(beams - 1);
      scan.range_min_m = 0.05f;
      scan.range_max_m = 10.0f;
      scan.ranges_m.resize(static_cast<size_t>(beams));
      for (float& r : scan.ranges_m) {
        r = s.P(0.05) ? static_cast<float>(s.Garbage()) : static_cast<float>(s.U(-1.0, 15.0));
      }
      const bool broken = s.P(scan_down ? 0.5 : 0.02);  // the scan's own geometry is garbage
      if (broken) scan.angle_increment_rad = static_cast<float>(s.Garbage());
      nav.OnScan(scan, now);
      if (kind == StampKind::kGood && !broken) last_valid_scan = now;
    }
    // People: random counts and places (some inside the robot), duplicate ids, bad fields.
    const bool tracks_down = now < tracks_down_until;
    if ((!tracks_down && s.P(0.9)) || (tracks_down && garbage_during_dropout)) {
      TrackedHumansMsg t;
      const StampKind kind =
          tracks_down ? static_cast<StampKind>(s.I(1, 3)) : RandomStampKind(s, 0.03);
      t.header = {MakeStamp(s, kind, now, now - Duration::FromSeconds(0.1)), "map"};
      const int n = s.I(0, 6);
      for (int h = 0; h < n; ++h) {
        HumanTrack ht;
        ht.id = static_cast<uint64_t>(s.I(1, 5));
        ht.pose = {robot.x + s.U(-4.0, 4.0), robot.y + s.U(-3.0, 3.0), s.U(-3.2, 3.2)};
        ht.velocity = {s.U(-1.5, 1.5), s.U(-1.5, 1.5), s.U(-1.0, 1.0)};
        ht.radius_m = s.U(0.1, 0.5);
        if (s.P(0.05)) ht.pose.x = s.Garbage();
        if (s.P(0.05)) ht.velocity.vx = s.Garbage();
        if (s.P(0.03)) ht.radius_m = s.Garbage();
        t.humans.push_back(ht);
      }
      nav.OnTrackedHumans(t, now);
      if (kind == StampKind::kGood) last_valid_tracks = now;
    }
    if (s.P(0.01)) {
      PoseStampedMsg g{{now, "map"}, {s.U(-5.5, 5.5), s.U(-3.5, 3.5), s.U(-3.0, 3.0)}};
      if (s.P(0.1)) g.pose.x = s.Garbage();
      if (s.P(0.1)) g.pose.y = 40.0;  // off the map
      nav.OnGoal(g);
    }
    if (s.P(0.003)) nav.OnCancel();
    if (k == 0) nav.OnGoal(PoseStampedMsg{{now, "map"}, {4.0, 0.0, 0.0}});

    const TickOutput& out = nav.Tick(now);
    const Twist2D& cmd = out.command;
    SCOPED_TRACE("seed " + std::to_string(seed) + " cycle " + std::to_string(k));
    ASSERT_TRUE(std::isfinite(cmd.vx) && std::isfinite(cmd.vy) && std::isfinite(cmd.omega));
    constexpr double kEps = 1e-9;
    ASSERT_LE(cmd.vx, lim.max_forward_mps + kEps);
    ASSERT_GE(cmd.vx, -lim.max_backward_mps - kEps);
    ASSERT_LE(std::abs(cmd.vy), lim.max_lateral_mps + kEps);
    ASSERT_LE(std::abs(cmd.omega), lim.max_angular_radps + kEps);
    const double tick_dt = prev_tick.IsZero() ? 0.0 : std::min((now - prev_tick).Seconds(), 1.0);
    auto check_accel = [&](double v, double before, double accel, const char* axis) {
      const bool slowing = std::abs(v) <= std::abs(before) && v * before >= 0.0;
      if (!slowing) {
        ASSERT_LE(std::abs(v - before), accel * tick_dt + kEps)
            << axis << " " << before << " -> " << v;
      }
    };
    check_accel(cmd.vx, previous.vx, lim.max_forward_accel_mps2, "vx");
    check_accel(cmd.vy, previous.vy, lim.max_lateral_accel_mps2, "vy");
    check_accel(cmd.omega, previous.omega, lim.max_angular_accel_radps2, "omega");
    auto stale = [&](Time last, double timeout_s) {
      return last.IsZero() || (now - last).Seconds() > timeout_s;
    };
    const bool any_stale =
        stale(last_valid_odom, fresh.odom_timeout_s) ||
        stale(last_valid_scan, fresh.scan_timeout_s) ||
        (fresh.tracks_required && stale(last_valid_tracks, fresh.tracks_timeout_s));
    if (any_stale) {
      ++stale_cycles;
      ASSERT_EQ(cmd, Twist2D{}) << "moving on stale input (odom "
                                << (now - last_valid_odom).Seconds() << " s, scan "
                                << (now - last_valid_scan).Seconds() << " s, tracks "
                                << (now - last_valid_tracks).Seconds() << " s)";
    }
    if (std::abs(cmd.vx) + std::abs(cmd.vy) + std::abs(cmd.omega) > 1e-3) ++moving_cycles;
    previous = cmd;
    prev_tick = now;
  }
  std::printf("seed %u: %d cycles, %d moving, %d stale\n", seed, cycles, moving_cycles,
              stale_cycles);
  // The property must not hold vacuously: the robot did move, and inputs were stale sometimes.
  EXPECT_GT(moving_cycles, cycles / 10);
  EXPECT_GT(stale_cycles, cycles / 50);
}

// The first bug this test found: one odometry sample stamped in the future was accepted as
// fresh (and, in the odometry history, locked out every later sample until the clock caught up).
TEST(NavigatorProperty, FutureStampedOdometryIsNeitherFreshNorBlocking) {
  const NavigatorOptions options = FastOptions();
  ManualClock clock(Time::FromSeconds(1000.0));
  Navigator nav(options, &clock, /*worker_threaded=*/false);
  OdometryMsg o;
  o.header = {clock.Now() + Duration::FromSeconds(3600.0), "map"};
  nav.OnOdometry(o, clock.Now());
  EXPECT_FALSE(nav.perception().odometry().Newest().has_value());
  clock.Advance(Duration::FromSeconds(0.1));
  o.header.stamp = clock.Now();
  o.pose = {1.0, 2.0, 0.0};
  nav.OnOdometry(o, clock.Now());
  ASSERT_TRUE(nav.perception().odometry().Newest().has_value());
  EXPECT_EQ(nav.perception().odometry().Newest()->x, 1.0);
}

TEST(NavigatorProperty, RandomStreamsSeed1) { RunProperty(1, 2000); }
TEST(NavigatorProperty, RandomStreamsSeed2) { RunProperty(2, 2000); }

}  // namespace
}  // namespace coopnav::daemon
