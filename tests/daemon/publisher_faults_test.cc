// Publisher faults against a real coopnavd over real DDS (issue 9, "Bad input and faults"):
// the odometry, scan or tracks publisher stops and resumes, or all of them flood at 10x their
// rate. coopnavd runs a copy of the shipped configuration with a status every cycle, so the
// test sees every cycle's stamp, status, and the daemon's overrun counter. Checks: the command
// is zero from one cycle after the input's timeout, motion resumes once the input is back, the
// loop keeps its 10 Hz under a flood, and the daemon's VmRSS (/proc/<pid>/status) stays bounded.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "common/status.h"
#include "tests/daemon/process_harness.h"

namespace coopnav {
namespace {

using process_test::Daemon;
using process_test::FakeRobot;
using Clk = std::chrono::steady_clock;

// The shipped configuration with absolute profile paths and loop.status_summary_hz = rate_hz.
std::string StatusEveryCycleConfig() {
  const std::string dir = std::string(COOPNAV_SOURCE_DIR) + "/config/";
  std::ifstream in(dir + "coopnavd.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto set = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  set("profiles_file: ", "profiles_file: " + dir);
  set("profiles_dir: ", "profiles_dir: " + dir);
  set("status_summary_hz: 1.0", "status_summary_hz: 10.0");
  const std::string path = "/tmp/coopnavd_faults_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

double VmRssMb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return -1.0;
}

enum class Input { kOdom, kScan, kTracks };

// A robot whose publishers can each be switched off, and whose rates can be multiplied.
// Nominal: odometry 50 Hz, 360-beam empty scans 20 Hz, an empty people list 20 Hz.
class FaultyRobot {
 public:
  FaultyRobot()
      : participant_(FakeRobot::Make()),
        odom_(*participant_, "rt/odom", transport::TopicKind::kSensor),
        scan_(*participant_, "rt/scan", transport::TopicKind::kSensor),
        tracks_(*participant_, "rt/humans/tracks", transport::TopicKind::kSensor),
        map_(*participant_, "rt/map", transport::TopicKind::kLatched),
        goal_(*participant_, "rt/goal_pose", transport::TopicKind::kEvent),
        cmd_(*participant_, "rt/cmd_vel", FakeRobot::Opts(transport::TopicKind::kCommand, 4096)),
        status_(*participant_, "rt/coopnav/status",
                FakeRobot::Opts(transport::TopicKind::kLatched, 4096)) {
    OccupancyGridMsg map;  // 16 x 8 m, walls along the long sides
    map.header.frame_id = "map";
    map.resolution_m = 0.05f;
    map.width = 320;
    map.height = 160;
    map.origin = {-2.0, -4.0, 0.0};
    map.data.assign(map.width * map.height, 0);
    for (uint32_t x = 0; x < map.width; ++x) {
      map.data[x] = 100;
      map.data[(map.height - 1) * map.width + x] = 100;
    }
    map_.Write(map);
  }

  void SendGoal(double x, double y) {
    goal_.WaitForReaders(1, Duration::FromSeconds(10));
    goal_.Write(PoseStampedMsg{{clock_.Now(), "map"}, {x, y, 0.0}});
  }
  void Enable(Input in, bool on) { enabled_[static_cast<int>(in)] = on; }
  void SetRateMultiplier(double k) { multiplier_ = k; }

  void Run(double seconds) {
    const auto end = Clk::now() + std::chrono::duration<double>(seconds);
    auto last = Clk::now();
    while (Clk::now() < end) {
      std::this_thread::sleep_until(std::min(next_odom_, next_sensor_));
      const auto t = Clk::now();
      Drain();
      const double dt = std::chrono::duration<double>(t - last).count();
      last = t;
      const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
      pose_.x += (c * cmd_now_.vx - s * cmd_now_.vy) * dt;
      pose_.y += (s * cmd_now_.vx + c * cmd_now_.vy) * dt;
      pose_.theta = NormalizeAngle(pose_.theta + cmd_now_.omega * dt);
      const Time now = clock_.Now();
      if (t >= next_odom_) {
        next_odom_ = std::max(t, next_odom_ + Period(50.0));
        if (enabled_[0]) {
          OdometryMsg o;
          o.header = {now, "map"};
          o.child_frame_id = "base_link";
          o.pose = pose_;
          o.twist = cmd_now_;
          odom_.Write(o);
        }
      }
      if (t >= next_sensor_) {
        next_sensor_ = std::max(t, next_sensor_ + Period(20.0));
        if (enabled_[1]) {
          LaserScanMsg scan;
          scan.header = {now, "base_laser"};
          scan.angle_min_rad = -3.1f;
          scan.angle_increment_rad = 6.2f / 359.0f;
          scan.angle_max_rad = 3.1f;
          scan.range_min_m = 0.05f;
          scan.range_max_m = 10.0f;
          scan.ranges_m.assign(360, INFINITY);
          scan_.Write(scan);
        }
        if (enabled_[2]) {
          TrackedHumansMsg tr;
          tr.header = {now, "map"};
          tracks_.Write(tr);
        }
      }
    }
    Drain();
  }

  struct Command {
    Clk::time_point at;
    Twist2D twist;
  };
  struct Status {
    Clk::time_point at;
    PlannerStatusMsg msg;
  };
  const std::vector<Command>& commands() const { return commands_; }
  const std::vector<Status>& statuses() const { return statuses_; }
  bool Moving() const { return !commands_.empty() && std::abs(commands_.back().twist.vx) > 0.05; }

 private:
  Clk::duration Period(double nominal_hz) const {
    return std::chrono::duration_cast<Clk::duration>(
        std::chrono::duration<double>(1.0 / (nominal_hz * multiplier_)));
  }
  void Drain() {
    while (auto c = cmd_.queue().TryPop()) {
      cmd_now_ = c->msg.twist;
      commands_.push_back({Clk::now(), cmd_now_});
    }
    while (auto s = status_.queue().TryPop()) statuses_.push_back({Clk::now(), s->msg});
  }

  SystemClock clock_;
  std::unique_ptr<transport::Participant> participant_;
  transport::Writer<OdometryMsg> odom_;
  transport::Writer<LaserScanMsg> scan_;
  transport::Writer<TrackedHumansMsg> tracks_;
  transport::Writer<OccupancyGridMsg> map_;
  transport::Writer<PoseStampedMsg> goal_;
  transport::Reader<TwistMsg> cmd_;
  transport::Reader<PlannerStatusMsg> status_;
  bool enabled_[3] = {true, true, true};
  double multiplier_ = 1.0;
  Clk::time_point next_odom_ = Clk::now(), next_sensor_ = Clk::now();
  Pose2D pose_;
  Twist2D cmd_now_;
  std::vector<Command> commands_;
  std::vector<Status> statuses_;
};

struct StopCase {
  Input input;
  const char* name;
  double timeout_s;    // safety.<input>_timeout_s in the shipped configuration
  const char* reason;  // InputFreshness's description of it
};

class PublisherStops : public ::testing::TestWithParam<StopCase> {};

// The publisher stops for 2 s: every command from one cycle (0.1 s) after the timeout on, plus
// 0.1 s for delivery on a loaded machine, is zero and the status says which input is stale;
// after it resumes the robot moves again.
TEST_P(PublisherStops, ZeroWithinOneCycleOfTheTimeoutThenResumes) {
  const StopCase& c = GetParam();
  const std::string config = StatusEveryCycleConfig();
  FaultyRobot robot;
  Daemon daemon({}, config);
  robot.Run(1.5);
  robot.SendGoal(12.0, 0.0);
  for (int k = 0; k < 60 && !robot.Moving(); ++k) robot.Run(0.25);
  ASSERT_TRUE(robot.Moving()) << "not moving before the fault";
  const size_t commands_before = robot.commands().size();
  const size_t statuses_before = robot.statuses().size();
  const auto fault = Clk::now();
  robot.Enable(c.input, false);
  robot.Run(2.0);
  robot.Enable(c.input, true);
  const auto resumed = Clk::now();
  const auto deadline = fault + std::chrono::duration_cast<Clk::duration>(
                                    std::chrono::duration<double>(c.timeout_s + 0.2));
  int zero_after_deadline = 0;
  for (size_t k = commands_before; k < robot.commands().size(); ++k) {
    const auto& cmd = robot.commands()[k];
    ASSERT_TRUE(IsFinite(cmd.twist));
    if (cmd.at > deadline && cmd.at < resumed) {
      EXPECT_EQ(cmd.twist, Twist2D{})
          << "moving " << std::chrono::duration<double>(cmd.at - fault).count()
          << " s after the fault";
      ++zero_after_deadline;
    }
  }
  EXPECT_GT(zero_after_deadline, 10);  // the daemon kept publishing (zero) commands
  bool reported = false;
  for (size_t k = statuses_before; k < robot.statuses().size(); ++k) {
    const auto& s = robot.statuses()[k].msg;
    if (s.cycle_status == static_cast<uint8_t>(CycleStatus::kStaleInput) &&
        s.reason.find(c.reason) != std::string::npos) {
      reported = true;
    }
  }
  EXPECT_TRUE(reported) << "no status naming '" << c.reason << "'";
  EXPECT_EQ(robot.statuses().back().msg.state, NavState::kNavigating);
  for (int k = 0; k < 16 && !robot.Moving(); ++k) robot.Run(0.25);
  EXPECT_TRUE(robot.Moving()) << "did not resume after the input came back";
  EXPECT_EQ(daemon.Stop(), 0);
  std::remove(config.c_str());
}

INSTANTIATE_TEST_SUITE_P(
    EachInput, PublisherStops,
    ::testing::Values(StopCase{Input::kOdom, "Odometry", 0.25, "odometry stale"},
                      StopCase{Input::kScan, "Scan", 0.5, "laser scan stale"},
                      StopCase{Input::kTracks, "Tracks", 0.5, "human tracks stale"}),
    [](const ::testing::TestParamInfo<StopCase>& i) { return std::string(i.param.name); });

// Odometry stalls for 0.6 s (above its 0.25 s timeout) three times, resuming in between: the
// robot stops each time and moves again each time.
TEST(PublisherFaults, RepeatedOdometryStallsStopAndResumeEachTime) {
  const std::string config = StatusEveryCycleConfig();
  FaultyRobot robot;
  Daemon daemon({}, config);
  robot.Run(1.5);
  robot.SendGoal(12.0, 0.0);
  for (int k = 0; k < 60 && !robot.Moving(); ++k) robot.Run(0.25);
  ASSERT_TRUE(robot.Moving());
  int long_stalls_stopped = 0;
  for (int rep = 0; rep < 3; ++rep) {
    robot.Enable(Input::kOdom, false);
    const size_t from = robot.commands().size();
    const auto start = Clk::now();
    robot.Run(0.6);
    robot.Enable(Input::kOdom, true);
    bool stopped = false;
    for (size_t k = from; k < robot.commands().size(); ++k) {
      if (robot.commands()[k].at > start + std::chrono::milliseconds(450)) {
        EXPECT_EQ(robot.commands()[k].twist, Twist2D{});
        stopped = stopped || robot.commands()[k].twist == Twist2D{};
      }
    }
    long_stalls_stopped += stopped ? 1 : 0;
    for (int k = 0; k < 16 && !robot.Moving(); ++k) robot.Run(0.25);
    ASSERT_TRUE(robot.Moving()) << "no motion after long stall " << rep;
  }
  EXPECT_EQ(long_stalls_stopped, 3);
  EXPECT_EQ(daemon.Stop(), 0);
  std::remove(config.c_str());
}

// Every publisher at 10x its rate (odometry 500 Hz, scans and tracks 200 Hz) for 12 s while
// navigating: the loop keeps ~10 Hz (cycle_count against the statuses' stamps), the median
// period is the 100 ms period, no cycle takes 2.5 periods, fewer than 10 % overrun, commands are
// finite and within the profile's limits, and VmRSS does not grow by more than 16 MB from the
// flood's 2nd second to its end.
TEST(PublisherFaults, FloodAtTenTimesTheRateKeepsTheLoopRateAndMemory) {
  const std::string config = StatusEveryCycleConfig();
  FaultyRobot robot;
  Daemon daemon({}, config);
  robot.Run(1.5);
  robot.SendGoal(12.0, 0.0);
  for (int k = 0; k < 60 && !robot.Moving(); ++k) robot.Run(0.25);
  ASSERT_TRUE(robot.Moving());
  robot.SetRateMultiplier(10.0);
  robot.Run(2.0);
  const double rss_start = VmRssMb(daemon.pid());
  const size_t statuses_from = robot.statuses().size();
  const size_t commands_from = robot.commands().size();
  robot.Run(10.0);
  const double rss_end = VmRssMb(daemon.pid());
  ASSERT_TRUE(daemon.Running());

  std::vector<double> period_ms;
  const auto& st = robot.statuses();
  for (size_t k = statuses_from + 1; k < st.size(); ++k) {
    if (st[k].msg.cycle_count == st[k - 1].msg.cycle_count + 1) {
      period_ms.push_back((st[k].msg.header.stamp - st[k - 1].msg.header.stamp).Milliseconds());
    }
  }
  ASSERT_GT(st.size(), statuses_from + 50);
  const auto& first = st[statuses_from].msg;
  const auto& last = st.back().msg;
  const double span_s = (last.header.stamp - first.header.stamp).Seconds();
  const double rate_hz = static_cast<double>(last.cycle_count - first.cycle_count) / span_s;
  std::sort(period_ms.begin(), period_ms.end());
  const double p50 = period_ms[period_ms.size() / 2];
  const double p99 = period_ms[std::min(period_ms.size() - 1, period_ms.size() * 99 / 100)];
  const uint64_t overruns = last.overrun_count - first.overrun_count;
  std::printf(
      "flood: %.2f Hz over %.1f s, period p50 %.1f p99 %.1f max %.1f ms, overruns %llu, "
      "VmRSS %.1f -> %.1f MB\n",
      rate_hz, span_s, p50, p99, period_ms.back(), static_cast<unsigned long long>(overruns),
      rss_start, rss_end);
  EXPECT_GT(rate_hz, 9.0);
  // An overrun re-anchors the loop (a 150 ms period): on the shared 2-core machine a few happen,
  // so p99 is reported, and the median and the worst case are asserted.
  EXPECT_NEAR(p50, 100.0, 5.0);
  EXPECT_LT(period_ms.back(), 250.0);
  EXPECT_LT(static_cast<double>(overruns),
            0.1 * static_cast<double>(last.cycle_count - first.cycle_count));
  EXPECT_LT(rss_end - rss_start, 16.0);
  const double vmax = 0.7 + 1e-9;  // pr2 profile
  int moving = 0;
  for (size_t k = commands_from; k < robot.commands().size(); ++k) {
    const Twist2D& t = robot.commands()[k].twist;
    ASSERT_TRUE(IsFinite(t));
    EXPECT_LE(std::abs(t.vx), vmax);
    moving += std::abs(t.vx) > 0.05 ? 1 : 0;
  }
  EXPECT_GT(moving, 20);  // the flood did not stop the navigation
  EXPECT_EQ(daemon.Stop(), 0);
  std::remove(config.c_str());
}

}  // namespace
}  // namespace coopnav
