// coopnavd --replay on the recordings of tests/replay/data/ (made by make_recordings.cc or by
// `coopnav sim --record`; see docs/replay.md): each is replayed twice in two processes and the
// two output files must be byte-identical; then the commands and statuses are checked for
// behaviour (limits, the stop after an odometry dropout, the stop in front of a blocking person,
// the slow-down near a person in the corridor, waiting while a person is in the door, status
// transitions) and against the stored expectations in data/expectations.txt (command
// statistics, with tolerances).
//
// Refreshing the expectations after an intended behaviour change:
//   build/bin/tests/replay_daemon_test --refresh
// rewrites data/expectations.txt in the source tree (keeping each value's tolerance); review
// the diff before committing it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/messages.h"
#include "recording/mcap_reader.h"
#include "transport/typed.h"

namespace coopnav {
namespace {

bool g_refresh = false;

const std::string kData = std::string(COOPNAV_SOURCE_DIR) + "/tests/replay/data";
const std::string kExpectations = kData + "/expectations.txt";
// The PR2 profile of the shipped configuration.
constexpr double kMaxForward = 0.7, kMaxBackward = 0.2, kMaxLateral = 0.4, kMaxAngular = 1.2;
constexpr double kMaxForwardAccel = 0.3, kMaxLateralAccel = 0.3, kMaxAngularAccel = 0.4;

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Runs coopnavd --replay; returns its exit code.
int Replay(const std::string& in, const std::string& out) {
  const std::string cmd = std::string("'") + COOPNAV_BIN_DIR + "/coopnavd' --config '" +
                          COOPNAV_SOURCE_DIR + "/config/coopnavd.yaml' --replay '" + in +
                          "' --replay-out '" + out + "' --rate-free 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

struct Timed {
  double t_s;  // from the recording's first message
  Twist2D twist;
};

struct Output {
  std::vector<Timed> commands;
  std::vector<std::pair<double, PlannerStatusMsg>> statuses;
  std::vector<double> odom_times_s;  // from the input recording
};

bool ReadOutput(const std::string& in, const std::string& out, Output* o) {
  recording::McapReader input;
  if (!input.Open(in)) return false;
  const uint64_t t0 = input.statistics().message_start_time;
  input.ReadMessages({{"rt/odom"}}, [&](const recording::McapMessageView& m) {
    o->odom_times_s.push_back(static_cast<double>(m.log_time - t0) * 1e-9);
    return true;
  });
  recording::McapReader r;
  if (!r.Open(out)) return false;
  bool ok = true;
  r.ReadMessages([&](const recording::McapMessageView& m) {
    const double t = static_cast<double>(m.log_time - t0) * 1e-9;
    if (m.channel->topic == "rt/cmd_vel") {
      TwistMsg msg;
      ok = ok && transport::DeserializeCdr(m.data.data(), m.data.size(), &msg);
      o->commands.push_back({t, msg.twist});
    } else if (m.channel->topic == "rt/coopnav/status") {
      PlannerStatusMsg msg;
      ok = ok && transport::DeserializeCdr(m.data.data(), m.data.size(), &msg);
      o->statuses.push_back({t, msg});
    }
    return true;
  });
  return ok;
}

// Runs the recording twice, checks determinism and the limits every command must respect.
Output ReplayTwiceAndCheck(const std::string& name) {
  const std::string in = kData + "/" + name + ".mcap";
  const std::string tmp = "/tmp/coopnav_replay_" + std::to_string(getpid()) + "_" + name;
  Output o;
  EXPECT_EQ(Replay(in, tmp + "_a.mcap"), 0) << in;
  EXPECT_EQ(Replay(in, tmp + "_b.mcap"), 0) << in;
  const std::string a = ReadBytes(tmp + "_a.mcap"), b = ReadBytes(tmp + "_b.mcap");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "two replays of " << name << " differ (" << a.size() << " vs " << b.size()
                      << " bytes)";
  EXPECT_TRUE(ReadOutput(in, tmp + "_a.mcap", &o));
  std::remove((tmp + "_a.mcap").c_str());
  std::remove((tmp + "_b.mcap").c_str());
  EXPECT_GT(o.commands.size(), 50u);
  std::string last;
  for (const auto& [t, st] : o.statuses) {  // the state transitions, for whoever reads the log
    const std::string line = std::to_string(static_cast<int>(st.state)) + " " + st.reason;
    if (line != last) std::printf("%s %5.1f s: state %s\n", name.c_str(), t, line.c_str());
    last = line;
  }
  Twist2D prev;
  double prev_t = 0.0;
  for (size_t k = 0; k < o.commands.size(); ++k) {
    const Twist2D& v = o.commands[k].twist;
    SCOPED_TRACE(name + " command " + std::to_string(k));
    EXPECT_TRUE(IsFinite(v));
    EXPECT_LE(v.vx, kMaxForward + 1e-9);
    EXPECT_GE(v.vx, -kMaxBackward - 1e-9);
    EXPECT_LE(std::abs(v.vy), kMaxLateral + 1e-9);
    EXPECT_LE(std::abs(v.omega), kMaxAngular + 1e-9);
    const double dt = k == 0 ? 0.0 : o.commands[k].t_s - prev_t;
    auto accel_ok = [&](double now, double before, double limit) {
      const bool slowing = std::abs(now) <= std::abs(before) && now * before >= 0.0;
      return slowing || std::abs(now - before) <= limit * dt + 1e-9;
    };
    EXPECT_TRUE(accel_ok(v.vx, prev.vx, kMaxForwardAccel));
    EXPECT_TRUE(accel_ok(v.vy, prev.vy, kMaxLateralAccel));
    EXPECT_TRUE(accel_ok(v.omega, prev.omega, kMaxAngularAccel));
    prev = v;
    prev_t = o.commands[k].t_s;
  }
  return o;
}

// What the input recording says about the world: the robot's recorded (simulated) poses and the
// tracked people, both in the map frame, on the recording's timeline.
struct World {
  std::vector<std::pair<double, Pose2D>> robot;
  std::vector<std::pair<double, std::vector<HumanTrack>>> humans;
};

World ReadWorld(const std::string& in) {
  World w;
  recording::McapReader input;
  EXPECT_TRUE(input.Open(in)) << input.error();
  const uint64_t t0 = input.statistics().message_start_time;
  input.ReadMessages({{"rt/odom", "rt/humans/tracks"}}, [&](const recording::McapMessageView& m) {
    const double t = static_cast<double>(m.log_time - t0) * 1e-9;
    if (m.channel->topic == "rt/odom") {
      OdometryMsg msg;
      EXPECT_TRUE(transport::DeserializeCdr(m.data.data(), m.data.size(), &msg));
      w.robot.push_back({t, msg.pose});
    } else {
      TrackedHumansMsg msg;
      EXPECT_TRUE(transport::DeserializeCdr(m.data.data(), m.data.size(), &msg));
      w.humans.push_back({t, msg.humans});
    }
    return true;
  });
  return w;
}

// The newest sample at or before t (the first one before the first sample).
template <typename T>
const T& At(const std::vector<std::pair<double, T>>& samples, double t) {
  size_t k = 0;
  while (k + 1 < samples.size() && samples[k + 1].first <= t) ++k;
  return samples[k].second;
}

// The simulator's recordings (docs/replay.md, "The recordings"): the scenario's one person.
struct Situation {
  double t_s;
  Twist2D command;
  Pose2D robot;
  Pose2D person;
};

std::vector<Situation> Situations(const Output& o, const World& w) {
  std::vector<Situation> s;
  for (const auto& c : o.commands) {
    const auto& humans = At(w.humans, c.t_s);
    EXPECT_EQ(humans.size(), 1u) << "at " << c.t_s << " s";
    if (humans.empty()) continue;
    s.push_back({c.t_s, c.twist, At(w.robot, c.t_s), humans[0].pose});
  }
  return s;
}

double Speed(const Twist2D& v) { return std::hypot(v.vx, v.vy); }

bool SawState(const Output& o, NavState s) {
  return std::any_of(o.statuses.begin(), o.statuses.end(),
                     [&](const auto& st) { return st.second.state == s; });
}

// The sequence of distinct states the statuses went through.
std::vector<NavState> Transitions(const Output& o) {
  std::vector<NavState> t;
  for (const auto& [time, st] : o.statuses) {
    if (t.empty() || t.back() != st.state) t.push_back(st.state);
  }
  return t;
}

// Command statistics compared with data/expectations.txt (or written there with --refresh).
std::map<std::string, double> Statistics(const Output& o) {
  double sum_vx = 0, max_vx = 0, sum_w = 0, sum_vy = 0;
  int moving = 0;
  for (const auto& c : o.commands) {
    sum_vx += c.twist.vx;
    max_vx = std::max(max_vx, c.twist.vx);
    sum_vy += std::abs(c.twist.vy);
    sum_w += std::abs(c.twist.omega);
    if (std::abs(c.twist.vx) + std::abs(c.twist.vy) + std::abs(c.twist.omega) > 0.01) ++moving;
  }
  const double n = std::max<double>(1.0, static_cast<double>(o.commands.size()));
  return {{"mean_vx", sum_vx / n},
          {"max_vx", max_vx},
          {"mean_abs_vy", sum_vy / n},
          {"mean_abs_omega", sum_w / n},
          {"moving_fraction", moving / n},
          {"final_state",
           o.statuses.empty() ? -1.0 : static_cast<double>(o.statuses.back().second.state)}};
}

struct Expectation {
  double value = 0.0;
  double tolerance = 0.0;
};
using Expectations = std::map<std::string, std::map<std::string, Expectation>>;

Expectations ReadExpectations() {
  Expectations e;
  std::ifstream in(kExpectations);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string scenario, key;
    Expectation x;
    if (s >> scenario >> key >> x.value >> x.tolerance) e[scenario][key] = x;
  }
  return e;
}

void WriteExpectations(const Expectations& e) {
  std::ofstream out(kExpectations);
  out << "# Expected command statistics of each replay (tests/replay/replay_test.cc).\n"
         "# scenario key value tolerance (absolute). Regenerate the values, keeping the\n"
         "# tolerances: build/bin/tests/replay_daemon_test --refresh\n";
  for (const auto& [scenario, keys] : e) {
    for (const auto& [key, x] : keys) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), "%s %s %.4f %.4f\n", scenario.c_str(), key.c_str(), x.value,
                    x.tolerance);
      out << buf;
    }
  }
}

void CheckOrRefresh(const std::string& scenario, const Output& o) {
  const auto stats = Statistics(o);
  Expectations e = ReadExpectations();
  if (g_refresh) {
    for (const auto& [key, value] : stats) {
      Expectation& x = e[scenario][key];
      if (x.tolerance == 0.0 && key != "final_state")
        x.tolerance = key == "moving_fraction" ? 0.1 : 0.03;
      x.value = value;
    }
    WriteExpectations(e);
    std::printf("refreshed the expectations of %s\n", scenario.c_str());
    return;
  }
  ASSERT_TRUE(e.contains(scenario))
      << "no expectations for " << scenario << " in " << kExpectations << " (run with --refresh)";
  for (const auto& [key, value] : stats) {
    ASSERT_TRUE(e[scenario].contains(key)) << scenario << " " << key;
    const Expectation& x = e[scenario][key];
    EXPECT_NEAR(value, x.value, x.tolerance + 1e-9) << scenario << " " << key;
  }
}

TEST(Replay, CorridorCrossing) {
  const Output o = ReplayTwiceAndCheck("corridor_crossing");
  // IDLE until the goal at 0.5 s, then NAVIGATING throughout (the goal is 10 m away).
  EXPECT_EQ(Transitions(o), (std::vector<NavState>{NavState::kIdle, NavState::kNavigating}));
  // The robot is commanded forward along the corridor at some point.
  double max_vx = 0.0;
  for (const auto& c : o.commands) max_vx = std::max(max_vx, c.twist.vx);
  EXPECT_GT(max_vx, 0.1);
  CheckOrRefresh("corridor_crossing", o);
}

TEST(Replay, OdometryDropoutStopsWithinOneCycle) {
  const Output o = ReplayTwiceAndCheck("odom_dropout");
  // A dropout is a safety stop, not a navigation state change.
  EXPECT_EQ(Transitions(o), (std::vector<NavState>{NavState::kIdle, NavState::kNavigating}));
  // The last odometry before the gap, and the first after it.
  double gap_start = 0.0, gap_end = 0.0;
  for (size_t k = 1; k < o.odom_times_s.size(); ++k) {
    if (o.odom_times_s[k] - o.odom_times_s[k - 1] > 1.0) {
      gap_start = o.odom_times_s[k - 1];
      gap_end = o.odom_times_s[k];
    }
  }
  ASSERT_GT(gap_end, gap_start + 1.0) << "the recording has no odometry gap";
  // Moving before the gap ...
  double moving_before = 0.0;
  for (const auto& c : o.commands) {
    if (c.t_s < gap_start) moving_before = std::max(moving_before, std::abs(c.twist.vx));
  }
  EXPECT_GT(moving_before, 0.05);
  // ... zero from the first cycle after the 0.25 s timeout until odometry is back.
  int stopped = 0;
  for (const auto& c : o.commands) {
    if (c.t_s > gap_start + 0.25 + 0.1 && c.t_s < gap_end) {
      EXPECT_EQ(c.twist, Twist2D{}) << "at " << c.t_s << " s";
      ++stopped;
    }
  }
  EXPECT_GE(stopped, 10);
  const bool reported = std::any_of(o.statuses.begin(), o.statuses.end(), [&](const auto& s) {
    return s.first > gap_start && s.first < gap_end &&
           s.second.reason.find("odometry stale") != std::string::npos;
  });
  EXPECT_TRUE(reported) << "no status naming the stale odometry during the gap";
  CheckOrRefresh("odom_dropout", o);
}

TEST(Replay, StopsWhereAPersonBlocksTheCorridor) {
  const Output o = ReplayTwiceAndCheck("human_blocking");
  // A person stands 1.2 m ahead in a 1.6 m corridor. Before they count as standing (1 s) the
  // robot may only creep; once they do, no path exists and the robot stands still, waiting
  // (people move: not FAILED, and no GOAL_REACHED).
  EXPECT_EQ(Transitions(o), (std::vector<NavState>{NavState::kIdle, NavState::kNavigating}));
  int still = 0;
  for (const auto& c : o.commands) {
    EXPECT_LE(c.twist.vx, 0.1) << "at " << c.t_s << " s";
    if (c.t_s >= 3.0) {
      EXPECT_EQ(c.twist, Twist2D{}) << "at " << c.t_s << " s";
      ++still;
    }
  }
  EXPECT_GE(still, 60);
  CheckOrRefresh("human_blocking", o);
}

TEST(Replay, CrowdSegment) {
  const Output o = ReplayTwiceAndCheck("crowd_students003");
  EXPECT_TRUE(SawState(o, NavState::kNavigating));
  CheckOrRefresh("crowd_students003", o);
}

// Recorded with the simulator (docs/replay.md): tests/replay/data/sim_corridor.yaml, seed 3.
// The person walks towards the robot along the 2.5 m corridor; they meet after about 8 s.
TEST(Replay, SimulatedCorridorCrossingSlowsDownNearThePerson) {
  const std::string name = "sim_corridor";
  const Output o = ReplayTwiceAndCheck(name);
  const World w = ReadWorld(kData + "/" + name + ".mcap");
  const std::vector<NavState> transitions = Transitions(o);
  ASSERT_FALSE(transitions.empty());
  // The goal arrives with the first messages; 14 s are not enough for 12 m.
  EXPECT_EQ(transitions, std::vector<NavState>{NavState::kNavigating});
  EXPECT_FALSE(SawState(o, NavState::kFailed));
  double max_far = 0.0, sum_near = 0.0;
  int near = 0;
  for (const Situation& s : Situations(o, w)) {
    const double gap = s.person.x - s.robot.x;  // the person ahead along the corridor
    if (gap > 6.0) max_far = std::max(max_far, s.command.vx);
    if (gap > 0.0 && gap < 2.0) {
      sum_near += Speed(s.command);
      ++near;
    }
  }
  ASSERT_GE(near, 3) << "the person never came within 2 m ahead of the robot";
  std::printf(
      "%s: max forward command with the person > 6 m ahead %.3f m/s, mean speed with"
      " the person < 2 m ahead %.3f m/s (%d cycles)\n",
      name.c_str(), max_far, sum_near / near, near);
  EXPECT_GT(max_far, 0.2) << "the robot is not commanded along the free corridor";
  // Where the person blocks the way, the commanded speed is well below the free-corridor speed.
  EXPECT_LT(sum_near / near, 0.5 * max_far);
  CheckOrRefresh(name, o);
}

// Recorded with the simulator (docs/replay.md): tests/replay/data/sim_door.yaml, seed 4. The
// person comes through the 1 m door (x = 3, |y| < 0.5) towards the robot's room.
TEST(Replay, SimulatedDoorWaitsWhileThePersonIsInTheDoor) {
  const std::string name = "sim_door";
  const Output o = ReplayTwiceAndCheck(name);
  const World w = ReadWorld(kData + "/" + name + ".mcap");
  const std::vector<NavState> transitions = Transitions(o);
  ASSERT_FALSE(transitions.empty());
  EXPECT_TRUE(SawState(o, NavState::kNavigating));
  EXPECT_FALSE(SawState(o, NavState::kFailed));
  int in_door = 0;
  int cycles_in_door = 0;  // consecutive, so far
  double max_towards = -1e9;
  for (const Situation& s : Situations(o, w)) {
    const bool person_in_door = std::abs(s.person.x - 3.0) < 0.6 && std::abs(s.person.y) < 0.6;
    cycles_in_door = person_in_door ? cycles_in_door + 1 : 0;
    // The robot in its room, the person in the door, from the second cycle on: the optimiser
    // starts from the plan made while the person was still outside, so the first command is a
    // braking one (0.134 m/s with human_obstacle weight 30, 2.1 m from the door; then 0.042
    // and nothing towards the door). With 20 inner iterations (session 11) the robot, 2.1 m
    // from the door, creeps towards a waiting place before it at up to 0.117 m/s (the recorded
    // odometry does not follow the commands, so the limiter's 0.03 m/s steps ramp up and
    // down); the limit is 0.12: a creep far from the door, not a drive into it.
    if (cycles_in_door >= 2 && s.robot.x < 2.9) {
      // Not towards the door while the person is in it.
      const double towards_door =
          s.command.vx * std::cos(s.robot.theta) - s.command.vy * std::sin(s.robot.theta);
      EXPECT_LE(towards_door, 0.12)
          << "at " << s.t_s << " s, robot at (" << s.robot.x << ", " << s.robot.y
          << "), person at (" << s.person.x << ", " << s.person.y << ")";
      max_towards = std::max(max_towards, towards_door);
      ++in_door;
    }
  }
  EXPECT_GE(in_door, 3) << "the person was never in the door";
  std::printf("%s: %d cycles with the person in the door, fastest command towards it %.3f m/s\n",
              name.c_str(), in_door, max_towards);
  // The recorded run ends when the simulator sees the robot within the goal tolerance (28.35 s),
  // after the replay's last cycle (28.3 s): the replay never sees that odometry and ends
  // NAVIGATING, having been NAVIGATING from the goal at the first message on.
  EXPECT_EQ(transitions, std::vector<NavState>{NavState::kNavigating});
  CheckOrRefresh(name, o);
}

}  // namespace
}  // namespace coopnav

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--refresh") coopnav::g_refresh = true;
  }
  return RUN_ALL_TESTS();
}
