// Two coopnavd processes and two simulated robots on one DDS domain, told apart only by
// topics.namespace (docs/multi_robot.md): each robot reaches its own goal, a goal for one robot
// never moves the other, and nothing is published on the un-namespaced topics. The same again
// with discovery through a Fast DDS Discovery Server (config/dds, coopnav_discovery_client).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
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
  return env != nullptr ? std::atoi(env) : 121;
}

std::string Source(const std::string& rel) { return std::string(COOPNAV_SOURCE_DIR) + "/" + rel; }

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

void Replace(std::string* text, const std::string& from, const std::string& to) {
  const size_t at = text->find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text->replace(at, from.size(), to);
}

// A scratch directory with one configuration per robot: the shipped file with its namespace
// (and, for the discovery server, its DDS profile) changed and its relative paths made absolute.
class ScratchDir {
 public:
  ScratchDir() : path_("/tmp/coopnav_multi_robot_" + std::to_string(getpid())) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string file = path_ + "/" + name;
    std::ofstream(file) << text;
    return file;
  }

 private:
  std::string path_;
};

std::string RobotConfig(const std::string& ns, const std::string& profiles_file,
                        const std::string& profile) {
  std::string text = ReadText(Source("config/coopnavd.yaml"));
  Replace(&text, "namespace: \"\"", "namespace: " + ns);
  Replace(&text, "profiles_file: dds/coopnav_profiles.xml", "profiles_file: " + profiles_file);
  Replace(&text, "profile: coopnav_default", "profile: " + profile);
  Replace(&text, "profiles_dir: robots", "profiles_dir: " + Source("config/robots"));
  return text;
}

class Process {
 public:
  explicit Process(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    EXPECT_EQ(posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ), 0) << args[0];
  }
  ~Process() { Stop(); }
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

transport::ReaderOptions Queue(transport::TopicKind kind, size_t capacity) {
  transport::ReaderOptions o;
  o.kind = kind;
  o.delivery = transport::Delivery::kQueue;
  o.queue_capacity = capacity;
  return o;
}

std::unique_ptr<transport::Participant> MakeParticipant(const transport::ParticipantOptions& o) {
  std::string error;
  auto p = transport::Participant::Create(o, &error);
  EXPECT_NE(p, nullptr) << error;
  return p;
}

// One simulated robot on the topics of namespace `ns` (the approach of coopnavd_process_test):
// integrates the commands it receives into a map-frame pose starting at `start`, publishes
// odometry at 50 Hz, empty scans and people lists at 25 Hz, and a 12 x 8 m map with two walls.
class FakeRobot {
 public:
  FakeRobot(const std::string& ns, const transport::ParticipantOptions& dds, Pose2D start)
      : participant_(MakeParticipant(dds)),
        odom_(*participant_, "rt/" + ns + "/odom", transport::TopicKind::kSensor),
        scan_(*participant_, "rt/" + ns + "/scan", transport::TopicKind::kSensor),
        tracks_(*participant_, "rt/" + ns + "/humans/tracks", transport::TopicKind::kSensor),
        map_(*participant_, "rt/" + ns + "/map", transport::TopicKind::kLatched),
        goal_(*participant_, "rt/" + ns + "/goal_pose", transport::TopicKind::kEvent),
        cmd_(*participant_, "rt/" + ns + "/cmd_vel", Queue(transport::TopicKind::kCommand, 4096)),
        status_(*participant_, "rt/" + ns + "/coopnav/status",
                Queue(transport::TopicKind::kLatched, 1024)),
        pose_(start) {
    OccupancyGridMsg map;
    map.header.frame_id = "map";
    map.resolution_m = 0.05f;
    map.width = 240;
    map.height = 160;
    map.origin = {-2.0, -4.0, 0.0};
    map.data.assign(map.width * map.height, 0);
    for (uint32_t x = 0; x < map.width; ++x) {
      map.data[x] = 100;
      map.data[(map.height - 1) * map.width + x] = 100;
    }
    map_.Write(map);
  }

  bool SendGoal(double x, double y) {
    PoseStampedMsg g;
    g.header = {clock_.Now(), "map"};
    g.pose = {x, y, 0.0};
    // Only this robot's daemon subscribes to this robot's goal topic.
    const bool matched = goal_.WaitForReaders(1, Duration::FromSeconds(30));
    goal_.Write(g);
    return matched;
  }

  // One 20 ms step of the simulation (no sleeping: the caller paces several robots).
  void Step() {
    Drain();
    const double dt = 0.02;
    const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
    pose_.x += (c * cmd_now_.vx - s * cmd_now_.vy) * dt;
    pose_.y += (s * cmd_now_.vx + c * cmd_now_.vy) * dt;
    pose_.theta = NormalizeAngle(pose_.theta + cmd_now_.omega * dt);
    const Time now = clock_.Now();
    OdometryMsg o;
    o.header = {now, "map"};
    o.child_frame_id = "base_link";
    o.pose = pose_;
    o.twist = cmd_now_;
    odom_.Write(o);
    if (tick_++ % 2 == 0) {
      LaserScanMsg scan;
      scan.header = {now, "base_laser"};
      scan.angle_min_rad = -3.1f;
      scan.angle_increment_rad = 6.2f / 359.0f;
      scan.angle_max_rad = 3.1f;
      scan.range_min_m = 0.05f;
      scan.range_max_m = 10.0f;
      scan.ranges_m.assign(360, INFINITY);
      scan_.Write(scan);
      TrackedHumansMsg tracks;
      tracks.header = {now, "map"};
      tracks_.Write(tracks);
    }
  }

  void Drain() {
    while (auto c = cmd_.queue().TryPop()) {
      cmd_now_ = c->msg.twist;
      const double speed = std::hypot(cmd_now_.vx, cmd_now_.vy) + std::abs(cmd_now_.omega);
      ++commands_;
      if (speed > 0.0) {
        last_motion_ = std::chrono::steady_clock::now();
        moved_ = true;
      }
    }
    while (auto s = status_.queue().TryPop()) {
      if (s->msg.state == NavState::kNavigating) navigating_seen_ = true;
      if (s->msg.state == NavState::kGoalReached) goal_reached_seen_ = true;
    }
  }

  // Forgets the states seen so far (before a new phase of the test).
  void ResetStates() {
    navigating_seen_ = false;
    goal_reached_seen_ = false;
  }

  const Pose2D& pose() const { return pose_; }
  size_t commands() const { return commands_; }
  bool moved() const { return moved_; }
  bool navigating_seen() const { return navigating_seen_; }
  bool goal_reached_seen() const { return goal_reached_seen_; }
  // Whether any non-zero command arrived after `t`.
  bool MovedAfter(std::chrono::steady_clock::time_point t) const {
    return moved_ && last_motion_ > t;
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
  int tick_ = 0;
  size_t commands_ = 0;
  bool moved_ = false;
  bool navigating_seen_ = false;
  bool goal_reached_seen_ = false;
  std::chrono::steady_clock::time_point last_motion_;
};

// Steps every robot at 50 Hz for `seconds`, or until `done()` is true.
template <typename Done>
void RunAll(const std::vector<FakeRobot*>& robots, double seconds, Done done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  auto next = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < end && !done()) {
    for (FakeRobot* r : robots) r->Step();
    next += std::chrono::milliseconds(20);
    std::this_thread::sleep_until(next);
  }
  for (FakeRobot* r : robots) r->Drain();
}

// The scenario both tests run. `dds` is what the robots' participants use; the daemons use the
// profile named in their configuration files.
void TwoRobotsWithoutCrossTalk(const transport::ParticipantOptions& dds, const std::string& config1,
                               const std::string& config2) {
  // A listener on the shared, un-namespaced names: with namespaces, nobody publishes there.
  auto spy = MakeParticipant(dds);
  transport::Reader<TwistMsg> spy_cmd(*spy, "rt/cmd_vel",
                                      Queue(transport::TopicKind::kCommand, 64));
  transport::Reader<PlannerStatusMsg> spy_status(*spy, "rt/coopnav/status",
                                                 Queue(transport::TopicKind::kLatched, 64));

  FakeRobot robot1("robot1", dds, {0.0, 0.0, 0.0});
  FakeRobot robot2("robot2", dds, {0.0, 1.5, 0.0});
  const std::string bin = std::string(COOPNAV_BIN_DIR) + "/coopnavd";
  const std::string domain = std::to_string(dds.domain_id);
  Process daemon1({bin, "--config", config1, "--domain", domain});
  Process daemon2({bin, "--config", config2, "--domain", domain});
  const std::vector<FakeRobot*> both = {&robot1, &robot2};
  RunAll(both, 2.0, [] { return false; });  // discovery, maps, first odometry

  // Phase 1: only robot1 gets a goal. robot2's daemon must not react to it.
  ASSERT_TRUE(robot1.SendGoal(2.0, 0.0)) << "robot1's daemon never subscribed to its goal topic";
  const auto t1 = std::chrono::steady_clock::now();
  RunAll(both, 60.0, [&] { return robot1.goal_reached_seen(); });
  std::printf("robot1 reached its goal after %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
  RunAll(both, 0.5, [] { return false; });
  EXPECT_TRUE(robot1.goal_reached_seen());
  EXPECT_NEAR(robot1.pose().x, 2.0, 0.3);
  EXPECT_NEAR(robot1.pose().y, 0.0, 0.3);
  EXPECT_GT(robot2.commands(), 10u) << "robot2's daemon is not commanding robot2 at all";
  EXPECT_FALSE(robot2.moved()) << "robot1's goal moved robot2";
  EXPECT_FALSE(robot2.navigating_seen()) << "robot2's daemon navigated on robot1's goal";
  EXPECT_NEAR(robot2.pose().x, 0.0, 1e-9);
  EXPECT_NEAR(robot2.pose().y, 1.5, 1e-9);

  // Phase 2: robot2 gets its own goal; robot1, at its goal, stays where it is.
  robot1.ResetStates();
  const auto t2 = std::chrono::steady_clock::now();
  ASSERT_TRUE(robot2.SendGoal(2.0, 1.5)) << "robot2's daemon never subscribed to its goal topic";
  RunAll(both, 60.0, [&] { return robot2.goal_reached_seen(); });
  std::printf("robot2 reached its goal after %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count());
  RunAll(both, 0.5, [] { return false; });
  EXPECT_TRUE(robot2.goal_reached_seen());
  EXPECT_NEAR(robot2.pose().x, 2.0, 0.3);
  EXPECT_NEAR(robot2.pose().y, 1.5, 0.3);
  EXPECT_FALSE(robot1.MovedAfter(t2)) << "robot2's goal moved robot1";
  EXPECT_FALSE(robot1.navigating_seen()) << "robot1's daemon navigated on robot2's goal";
  EXPECT_NEAR(robot1.pose().x, 2.0, 0.3);

  // Nothing on the shared names: every endpoint of both daemons is in its namespace.
  EXPECT_FALSE(spy_cmd.queue().TryPop().has_value()) << "a daemon published on rt/cmd_vel";
  EXPECT_FALSE(spy_status.queue().TryPop().has_value())
      << "a daemon published on rt/coopnav/status";
  EXPECT_EQ(daemon1.Stop(), 0);
  EXPECT_EQ(daemon2.Stop(), 0);
}

TEST(MultiRobot, TwoDaemonsInOneDomainEachDriveOnlyTheirOwnRobot) {
  ScratchDir dir;
  const std::string xml = Source("config/dds/coopnav_profiles.xml");
  const std::string c1 = dir.Write("robot1.yaml", RobotConfig("robot1", xml, "coopnav_localhost"));
  const std::string c2 = dir.Write("robot2.yaml", RobotConfig("robot2", xml, "coopnav_localhost"));
  transport::ParticipantOptions dds;
  dds.domain_id = TestDomain();
  dds.profiles_file = xml;
  dds.profile_name = "coopnav_localhost";
  dds.name = "fake_robot";
  TwoRobotsWithoutCrossTalk(dds, c1, c2);
}

// Discovery through a Discovery Server instead of multicast: the shipped client profile, with
// the server's port moved to one of this test's own so parallel runs never share a server.
TEST(MultiRobot, TwoDaemonsDiscoverEachOtherThroughADiscoveryServer) {
  const char* server_bin = "/usr/bin/fast-discovery-server";
  if (access(server_bin, X_OK) != 0) GTEST_SKIP() << "fastdds-tools is not installed";
  ScratchDir dir;
  const int port = 21000 + TestDomain();
  std::string xml_text = ReadText(Source("config/dds/coopnav_profiles.xml"));
  Replace(&xml_text, "<port>11811</port>", "<port>" + std::to_string(port) + "</port>");
  const std::string xml = dir.Write("profiles.xml", xml_text);
  const std::string c1 =
      dir.Write("robot1.yaml", RobotConfig("robot1", xml, "coopnav_discovery_client"));
  const std::string c2 =
      dir.Write("robot2.yaml", RobotConfig("robot2", xml, "coopnav_discovery_client"));
  // Fast DDS keeps the first definition of a profile name a process loads, and this process
  // already loaded the shipped file (port 11811): its own participants use a renamed copy.
  const std::string own_profile = "coopnav_discovery_client_" + std::to_string(port);
  Replace(&xml_text, "profile_name=\"coopnav_discovery_client\"",
          "profile_name=\"" + own_profile + "\"");
  const std::string own_xml = dir.Write("profiles_test_process.xml", xml_text);
  Process server({server_bin, "-i", "0", "-l", "127.0.0.1", "-p", std::to_string(port)});
  // Clients retry a missing server only every few hundred ms; let it bind its port first.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  transport::ParticipantOptions dds;
  dds.domain_id = TestDomain();
  dds.profiles_file = own_xml;
  dds.profile_name = own_profile;
  dds.name = "fake_robot";
  TwoRobotsWithoutCrossTalk(dds, c1, c2);
}

}  // namespace
}  // namespace coopnav
