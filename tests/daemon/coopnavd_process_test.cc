// coopnavd as a real process on real DDS: this harness plays the robot (odometry integrating the
// commands it receives, laser scans, people tracks, a map and a goal) and checks what the
// daemon commands and reports.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/messages.h"
#include "transport/participant.h"
#include "transport/typed.h"

extern char** environ;

namespace coopnav {
namespace {

int TestDomain() {
  const char* env = std::getenv("COOPNAV_TEST_DOMAIN_ID");
  return env != nullptr ? std::atoi(env) : 120;
}

std::string Bin() { return std::string(COOPNAV_BIN_DIR) + "/coopnavd"; }
std::string Config() { return std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml"; }

// Runs a command, returns (exit code, captured stderr).
std::pair<int, std::string> RunToCompletion(const std::vector<std::string>& args) {
  const std::string err_file = "/tmp/coopnavd_test_stderr_" + std::to_string(getpid());
  std::string cmd;
  for (const auto& a : args) cmd += "'" + a + "' ";
  cmd += "2>" + err_file + " >/dev/null";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(err_file);
  std::string err((std::istreambuf_iterator<char>(in)), {});
  std::remove(err_file.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, err};
}

class Daemon {
 public:
  explicit Daemon(std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {Bin(), "--config", Config(), "--domain",
                                     std::to_string(TestDomain())};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    EXPECT_EQ(posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  }
  ~Daemon() { Stop(); }
  int Stop() {
    if (pid_ <= 0) return exit_code_;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return exit_code_;
  }

 private:
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

// A minimal robot: integrates the last command (base frame) into a map-frame pose, publishes
// odometry at 50 Hz, an empty-world scan at 20 Hz, an empty people list at 20 Hz.
class FakeRobot {
 public:
  FakeRobot()
      : participant_(Make()),
        odom_(*participant_, "rt/odom", transport::TopicKind::kSensor),
        scan_(*participant_, "rt/scan", transport::TopicKind::kSensor),
        tracks_(*participant_, "rt/humans/tracks", transport::TopicKind::kSensor),
        map_(*participant_, "rt/map", transport::TopicKind::kLatched),
        goal_(*participant_, "rt/goal_pose", transport::TopicKind::kEvent),
        cmd_(*participant_, "rt/cmd_vel", Opts(transport::TopicKind::kCommand, 4096)),
        status_(*participant_, "rt/coopnav/status", Opts(transport::TopicKind::kLatched, 1024)) {
    OccupancyGridMsg map;
    map.header.frame_id = "map";
    map.resolution_m = 0.05f;
    map.width = 240;
    map.height = 160;
    map.origin = {-2.0, -4.0, 0.0};
    map.data.assign(map.width * map.height, 0);
    for (uint32_t x = 0; x < map.width; ++x) {  // walls along the long sides
      map.data[x] = 100;
      map.data[(map.height - 1) * map.width + x] = 100;
    }
    map_.Write(map);
  }

  static std::unique_ptr<transport::Participant> Make() {
    transport::ParticipantOptions o;
    o.domain_id = TestDomain();
    std::string error;
    auto p = transport::Participant::Create(o, &error);
    EXPECT_NE(p, nullptr) << error;
    return p;
  }
  static transport::ReaderOptions Opts(transport::TopicKind kind, size_t capacity) {
    transport::ReaderOptions o;
    o.kind = kind;
    o.delivery = transport::Delivery::kQueue;
    o.queue_capacity = capacity;
    return o;
  }

  void SendGoal(double x, double y) {
    PoseStampedMsg g;
    g.header = {clock_.Now(), "map"};
    g.pose = {x, y, 0.0};
    goal_.WaitForReaders(1, Duration::FromSeconds(10));
    goal_.Write(g);
  }

  // Runs the robot for `seconds`; when publish_odom is false odometry stops (a dead driver).
  void Run(double seconds, bool publish_odom = true) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int tick = 0;
    while (std::chrono::steady_clock::now() < end) {
      DrainCommands();
      const double dt = 0.02;
      const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
      pose_.x += (c * cmd_now_.vx - s * cmd_now_.vy) * dt;
      pose_.y += (s * cmd_now_.vx + c * cmd_now_.vy) * dt;
      pose_.theta = NormalizeAngle(pose_.theta + cmd_now_.omega * dt);
      const Time now = clock_.Now();
      if (publish_odom) {
        OdometryMsg o;
        o.header = {now, "map"};
        o.child_frame_id = "base_link";
        o.pose = pose_;
        o.twist = cmd_now_;
        odom_.Write(o);
      }
      if (tick % 2 == 0) {
        LaserScanMsg scan;
        scan.header = {now, "base_laser"};
        scan.angle_min_rad = -3.1f;
        scan.angle_increment_rad = 6.2f / 359.0f;
        scan.angle_max_rad = 3.1f;
        scan.range_min_m = 0.05f;
        scan.range_max_m = 10.0f;
        scan.ranges_m.assign(360, INFINITY);  // nothing within range: free space
        scan_.Write(scan);
        TrackedHumansMsg tracks;
        tracks.header = {now, "map"};
        tracks_.Write(tracks);
      }
      ++tick;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    DrainCommands();
  }

  void DrainCommands() {
    while (auto c = cmd_.queue().TryPop()) {
      cmd_now_ = c->msg.twist;
      commands_.push_back({std::chrono::steady_clock::now(), cmd_now_});
    }
    while (auto s = status_.queue().TryPop()) statuses_.push_back(s->msg);
  }

  struct Sent {
    std::chrono::steady_clock::time_point at;
    Twist2D twist;
  };
  const Pose2D& pose() const { return pose_; }
  const std::vector<Sent>& commands() const { return commands_; }
  const std::vector<PlannerStatusMsg>& statuses() const { return statuses_; }
  bool SawState(NavState s) const {
    for (const auto& st : statuses_) {
      if (st.state == s) return true;
    }
    return false;
  }

 private:
  SystemClock clock_;
  std::unique_ptr<transport::Participant> participant_;
  transport::Writer<OdometryMsg> odom_;
  transport::Writer<LaserScanMsg> scan_;
  transport::Writer<TrackedHumansMsg> tracks_;
  transport::Writer<OccupancyGridMsg> map_;
  transport::Writer<PoseStampedMsg> goal_;
  transport::Reader<TwistMsg> cmd_;
  transport::Reader<PlannerStatusMsg> status_;
  Pose2D pose_;
  Twist2D cmd_now_;
  std::vector<Sent> commands_;
  std::vector<PlannerStatusMsg> statuses_;
};

TEST(Coopnavd, BadConfigExitsNonZeroNamingTheKey) {
  const std::string bad = "/tmp/coopnavd_bad_" + std::to_string(getpid()) + ".yaml";
  {
    std::ifstream in(Config());
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text.replace(text.find("rate_hz: 10.0"), 13, "rate_hz: 500");
    std::ofstream(bad) << text;
  }
  // Relative paths in the config resolve against its directory, so copy it beside the original.
  const auto [rc, err] = RunToCompletion({Bin(), "--check-config", bad});
  std::remove(bad.c_str());
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("loop.rate_hz: 500 is outside [1, 50]"), std::string::npos) << err;
}

TEST(Coopnavd, ShippedConfigIsValid) {
  const auto [rc, err] = RunToCompletion({Bin(), "--check-config", Config()});
  EXPECT_EQ(rc, 0) << err;
}

TEST(Coopnavd, DrivesToTheGoalAndReportsGoalReached) {
  FakeRobot robot;
  Daemon daemon;
  robot.Run(1.5);  // discovery, map, first odometry
  robot.SendGoal(2.0, 0.0);
  // 2 m at the PR2 profile's 0.3 m/s^2 and 0.7 m/s take about 5 s once a global path exists;
  // the first plan includes the PRM* roadmap's warm-up, slower on a loaded machine.
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 80 && !robot.SawState(NavState::kGoalReached); ++k) robot.Run(0.5);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("goal reached after %.1f s\n", took_s);
  robot.Run(0.5);  // stays stopped at the goal
  EXPECT_TRUE(robot.SawState(NavState::kNavigating));
  EXPECT_TRUE(robot.SawState(NavState::kGoalReached)) << "robot at " << robot.pose().x << ", "
                                                       << robot.pose().y;
  EXPECT_NEAR(robot.pose().x, 2.0, 0.3);
  EXPECT_NEAR(robot.pose().y, 0.0, 0.3);
  ASSERT_FALSE(robot.commands().empty());
  double max_vx = 0.0;
  for (const auto& c : robot.commands()) {
    ASSERT_TRUE(IsFinite(c.twist));
    max_vx = std::max(max_vx, c.twist.vx);
    EXPECT_LE(c.twist.vx, 0.7 + 1e-9);  // pr2 profile limit
  }
  EXPECT_GT(max_vx, 0.2);
  EXPECT_EQ(robot.commands().back().twist, Twist2D{});  // stopped once there
  EXPECT_EQ(daemon.Stop(), 0);
}

TEST(Coopnavd, StaleOdometryStopsTheRobotWithinOneCycle) {
  FakeRobot robot;
  Daemon daemon;
  robot.Run(1.5);
  robot.SendGoal(6.0, 0.0);
  // Wait until the robot is under way (the first global plan can take seconds on a loaded
  // machine), then kill odometry.
  auto moving = [&] {
    return !robot.commands().empty() && std::abs(robot.commands().back().twist.vx) > 0.05;
  };
  for (int k = 0; k < 60 && !moving(); ++k) robot.Run(0.5);
  ASSERT_TRUE(moving()) << "not moving before the fault";
  const auto fault = std::chrono::steady_clock::now();
  robot.Run(1.5, /*publish_odom=*/false);
  // Odometry timeout 0.25 s + one 0.1 s cycle + delivery: every command after 0.45 s is zero.
  for (const auto& c : robot.commands()) {
    if (c.at > fault + std::chrono::milliseconds(450)) {
      EXPECT_EQ(c.twist, Twist2D{});
    }
  }
  EXPECT_EQ(robot.commands().back().twist, Twist2D{});
}

TEST(Coopnavd, InjectedPlannerFailureKeepsTheRobotStill) {
  FakeRobot robot;
  Daemon daemon({"--inject-planner-failure"});
  robot.Run(1.5);
  robot.SendGoal(2.0, 0.0);
  robot.Run(3.0);
  ASSERT_FALSE(robot.commands().empty());
  for (const auto& c : robot.commands()) EXPECT_EQ(c.twist, Twist2D{});
  EXPECT_NEAR(robot.pose().x, 0.0, 1e-9);
}

}  // namespace
}  // namespace coopnav
