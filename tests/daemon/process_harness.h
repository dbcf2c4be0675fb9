// The process tests' harness: a real coopnavd process and a fake robot on real DDS that plays
// odometry (integrating the commands it receives), laser scans, people tracks, a map and a goal.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "common/messages.h"
#include "transport/participant.h"
#include "transport/typed.h"

extern char** environ;

namespace coopnav::process_test {

inline int TestDomain() {
  const char* env = std::getenv("COOPNAV_TEST_DOMAIN_ID");
  return env != nullptr ? std::atoi(env) : 120;
}

inline std::string Bin() { return std::string(COOPNAV_BIN_DIR) + "/coopnavd"; }
inline std::string Config() { return std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml"; }

// Runs a command, returns (exit code, captured stderr).
inline std::pair<int, std::string> RunToCompletion(const std::vector<std::string>& args) {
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

// A coopnavd process. `env` entries ("NAME=value") are added to the test's environment;
// stderr goes to `stderr_path` when given.
class Daemon {
 public:
  explicit Daemon(std::vector<std::string> extra = {}, std::string config = Config(),
                  std::vector<std::string> env = {}, const std::string& stderr_path = "") {
    std::vector<std::string> args = {Bin(), "--config", config, "--domain",
                                     std::to_string(TestDomain())};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> envs;
    for (char** e = environ; *e != nullptr; ++e) envs.emplace_back(*e);
    envs.insert(envs.end(), env.begin(), env.end());
    std::vector<char*> envp;
    for (auto& e : envs) envp.push_back(e.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (!stderr_path.empty()) {
      posix_spawn_file_actions_addopen(&actions, 2, stderr_path.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
    }
    EXPECT_EQ(posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), envp.data()), 0);
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Daemon() { Stop(); }
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  pid_t pid() const { return pid_; }
  bool Signal(int sig) const { return pid_ > 0 && kill(pid_, sig) == 0; }
  // True while the process has not exited.
  bool Running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      return false;
    }
    return true;
  }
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


}  // namespace coopnav::process_test
