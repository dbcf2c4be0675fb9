// coopnavd with DDS Security on, as a real process: an authorised client's goal is accepted and
// it reads the commands; a participant without security and one with a valid certificate but no
// grant (or a grant signed by a rogue CA) can neither send a goal nor read the commands.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "common/messages.h"
#include "tests/security/pki_fixture.h"
#include "transport/participant.h"
#include "transport/typed.h"

extern char** environ;

namespace coopnav {
namespace {

using testing::TestPki;

int TestDomain() {
  const char* env = std::getenv("COOPNAV_TEST_DOMAIN_ID");
  return env != nullptr ? std::atoi(env) : 121;
}

class Daemon {
 public:
  explicit Daemon(const std::string& config) {
    std::vector<std::string> args = {std::string(COOPNAV_BIN_DIR) + "/coopnavd", "--config",
                                     config, "--domain", std::to_string(TestDomain())};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    EXPECT_EQ(posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  }
  ~Daemon() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }

 private:
  pid_t pid_ = -1;
};

std::unique_ptr<transport::Participant> MakeParticipant(const transport::SecurityOptions& s,
                                                        const std::string& name) {
  transport::ParticipantOptions o;
  o.domain_id = TestDomain();
  o.name = name;
  o.security = s;
  std::string error;
  auto p = transport::Participant::Create(o, &error);
  EXPECT_NE(p, nullptr) << name << ": " << error;
  return p;
}

transport::ReaderOptions Queue(transport::TopicKind kind, size_t capacity) {
  transport::ReaderOptions o;
  o.kind = kind;
  o.delivery = transport::Delivery::kQueue;
  o.queue_capacity = capacity;
  return o;
}

// The authorised side: a robot driver (odometry, scans, people, map) that also sends goals and
// reads commands and status, with the client certificate.
class AuthorisedClient {
 public:
  AuthorisedClient()
      : participant_(MakeParticipant(TestPki::Get().For("client"), "client")),
        odom_(*participant_, "rt/odom", transport::TopicKind::kSensor),
        scan_(*participant_, "rt/scan", transport::TopicKind::kSensor),
        tracks_(*participant_, "rt/humans/tracks", transport::TopicKind::kSensor),
        map_(*participant_, "rt/map", transport::TopicKind::kLatched),
        goal_(*participant_, "rt/goal_pose", transport::TopicKind::kEvent),
        cmd_(*participant_, "rt/cmd_vel", Queue(transport::TopicKind::kCommand, 4096)),
        status_(*participant_, "rt/coopnav/status", Queue(transport::TopicKind::kLatched, 1024)) {
    for (const std::string* e : {&odom_.error(), &scan_.error(), &tracks_.error(), &map_.error(),
                                 &goal_.error(), &cmd_.error(), &status_.error()}) {
      EXPECT_EQ(*e, "");
    }
    OccupancyGridMsg map;
    map.header.frame_id = "map";
    map.resolution_m = 0.05f;
    map.width = 200;
    map.height = 120;
    map.origin = {-2.0, -3.0, 0.0};
    map.data.assign(map.width * map.height, 0);
    map_.Write(map);
  }

  bool WaitForDaemon(double seconds) {
    return goal_.WaitForReaders(1, Duration::FromSeconds(seconds)) &&
           cmd_.WaitForWriters(1, Duration::FromSeconds(seconds));
  }

  void SendGoal(double x, double y) {
    goal_.Write(PoseStampedMsg{{clock_.Now(), "map"}, {x, y, 0.0}});
  }

  // Publishes the robot's inputs at 25 Hz for `seconds` (a robot standing still).
  void Run(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      const Time now = clock_.Now();
      OdometryMsg o;
      o.header = {now, "map"};
      o.child_frame_id = "base_link";
      odom_.Write(o);
      LaserScanMsg scan;
      scan.header = {now, "base_laser"};
      scan.angle_min_rad = -3.1f;
      scan.angle_increment_rad = 6.2f / 179.0f;
      scan.angle_max_rad = 3.1f;
      scan.range_min_m = 0.05f;
      scan.range_max_m = 10.0f;
      scan.ranges_m.assign(180, INFINITY);
      scan_.Write(scan);
      tracks_.Write(TrackedHumansMsg{{now, "map"}, {}});
      while (cmd_.queue().TryPop()) ++commands_;
      while (auto s = status_.queue().TryPop()) states_.push_back(s->msg.state);
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
  }

  bool Saw(NavState s) const { return std::find(states_.begin(), states_.end(), s) != states_.end(); }
  int commands() const { return commands_; }
  int goal_readers() const { return goal_.matched_readers(); }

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
  int commands_ = 0;
  std::vector<NavState> states_;
};

// Someone who tries to send a goal and read the commands.
struct Attacker {
  explicit Attacker(std::unique_ptr<transport::Participant> p)
      : participant(std::move(p)),
        goal(*participant, "rt/goal_pose", transport::TopicKind::kEvent),
        cmd(*participant, "rt/cmd_vel", Queue(transport::TopicKind::kCommand, 4096)) {}
  void SendGoal(double x, double y) {
    goal.Write(PoseStampedMsg{{SystemClock().Now(), "map"}, {x, y, 0.0}});
  }
  std::unique_ptr<transport::Participant> participant;
  transport::Writer<PoseStampedMsg> goal;
  transport::Reader<TwistMsg> cmd;
};

class SecureDaemon : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    config_ = TestPki::Get().File("coopnavd_secure.yaml");
    testing::WriteDaemonConfig(config_, TestPki::Get().For("daemon"));
  }
  static std::string config_;
};
std::string SecureDaemon::config_;

// One daemon run for all three cases (each start costs the PRM* warm-up): first the attackers
// try, while the authorised client watches the status; then the client sends its goal.
TEST_F(SecureDaemon, OnlyTheAuthorisedClientCanSendGoalsAndReadCommands) {
  AuthorisedClient client;
  Daemon daemon(config_);
  ASSERT_TRUE(client.WaitForDaemon(30.0)) << "the authorised client never matched coopnavd";

  // No security at all: not authenticated, so never matched (governance allows no
  // unauthenticated participants).
  auto open_participant = MakeParticipant(transport::SecurityOptions{}, "unauthenticated");
  ASSERT_NE(open_participant, nullptr);
  Attacker open(std::move(open_participant));
  ASSERT_TRUE(open.goal.ok() && open.cmd.ok());
  // A valid certificate whose permissions grant neither: Fast DDS refuses the endpoints locally.
  auto intruder_participant = MakeParticipant(TestPki::Get().For("intruder"), "intruder");
  ASSERT_NE(intruder_participant, nullptr);
  transport::Writer<PoseStampedMsg> intruder_goal(*intruder_participant, "rt/goal_pose",
                                                  transport::TopicKind::kEvent);
  transport::Reader<TwistMsg> intruder_cmd(*intruder_participant, "rt/cmd_vel",
                                           Queue(transport::TopicKind::kCommand, 16));
  EXPECT_FALSE(intruder_goal.ok()) << "a participant without a goal grant created a goal writer";
  EXPECT_FALSE(intruder_cmd.ok()) << "a participant without a cmd_vel grant created a reader";
  // The same certificate with self-made governance and permissions granting everything (signed
  // by a rogue CA, which its own plugin trusts): endpoints exist, but coopnavd rejects it.
  auto rogue = TestPki::Get().For("intruder");
  rogue.permissions_ca = TestPki::Get().File("rogue_ca.pem");
  rogue.governance = TestPki::Get().File("rogue_governance.p7s");
  rogue.permissions = TestPki::Get().File("rogue_permissions.p7s");
  auto forged_participant = MakeParticipant(rogue, "forged");
  ASSERT_NE(forged_participant, nullptr);
  Attacker forged(std::move(forged_participant));
  ASSERT_TRUE(forged.goal.ok() && forged.cmd.ok());

  for (int i = 0; i < 10; ++i) {
    open.SendGoal(1.0, 0.0);
    forged.SendGoal(1.0, 0.0);
    client.Run(0.3);
  }
  EXPECT_EQ(open.goal.matched_readers(), 0);
  EXPECT_EQ(forged.goal.matched_readers(), 0);
  EXPECT_EQ(open.cmd.received_count(), 0u);
  EXPECT_EQ(forged.cmd.received_count(), 0u);
  EXPECT_GT(client.commands(), 10) << "the authorised client reads the commands";
  EXPECT_FALSE(client.Saw(NavState::kNavigating)) << "an attacker's goal was accepted";
  EXPECT_EQ(client.goal_readers(), 1);

  client.SendGoal(1.0, 0.0);
  for (int i = 0; i < 20 && !client.Saw(NavState::kNavigating); ++i) client.Run(0.5);
  EXPECT_TRUE(client.Saw(NavState::kNavigating)) << "the authorised goal was not accepted";
  // The attackers still read nothing, although commands keep flowing.
  EXPECT_EQ(open.cmd.received_count(), 0u);
  EXPECT_EQ(forged.cmd.received_count(), 0u);
}

}  // namespace
}  // namespace coopnav
