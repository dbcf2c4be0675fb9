// The lockstep runner itself: reproducible per seed (in a fresh process, as `coopnav sim`
// runs), proposals logged at most once per person per second, and the social-force baseline
// driving within the robot's limits.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <string>

#include "tests/tools/sim/run_checks.h"

namespace coopnav::sim {
namespace {

// Runs the corridor for 6 s in a child process and returns a digest of every robot and person
// sample (positions to 1e-9 m), so two children can be compared bit for bit.
std::string DigestInChild(uint64_t seed) {
  int fds[2];
  if (pipe(fds) != 0) return "pipe failed";
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const RunResult r = testing::Run("corridor", PlannerKind::kCooperative, seed, 6.0);
    uint64_t h = 1469598103934665603ull;
    auto mix = [&](double v) {
      const auto q = static_cast<int64_t>(std::llround(v * 1e9));
      h = (h ^ static_cast<uint64_t>(q)) * 1099511628211ull;
    };
    for (const auto& s : r.log.samples) {
      mix(s.robot.pose_in_map.x);
      mix(s.robot.pose_in_map.y);
      mix(s.robot.pose_in_map.theta);
      for (const auto& p : s.humans) {
        mix(p.pose_in_map.x);
        mix(p.pose_in_map.y);
      }
    }
    const std::string out = std::to_string(r.log.samples.size()) + ":" + std::to_string(h);
    const ssize_t n = write(fds[1], out.data(), out.size());
    _exit(n == static_cast<ssize_t>(out.size()) ? 0 : 1);
  }
  close(fds[1]);
  std::string got;
  char buf[256];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) got.append(buf, static_cast<size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return got;
}

TEST(Lockstep, SameSeedSameRunInAFreshProcess) {
  const std::string a = DigestInChild(3);
  const std::string b = DigestInChild(3);
  const std::string c = DigestInChild(4);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a.substr(0, a.find(':')), "121");  // 6 s of 0.05 s samples, plus the first
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);  // another seed is another scene
}

TEST(Lockstep, CorridorStartIsLoggedAndProposalsAreAtMostOncePerSecond) {
  const RunResult r = testing::Run("corridor", PlannerKind::kCooperative, 1, 8.0);
  const auto& log = r.log;
  ASSERT_EQ(log.samples.size(), 161u);
  EXPECT_EQ(log.scenario, "corridor");
  EXPECT_EQ(log.planner, "cooperative");
  ASSERT_EQ(log.humans.size(), 1u);
  EXPECT_EQ(log.humans[0].model, "cooperative");
  // The person alone walks 19.5 m at 0.9-1.1 m/s.
  EXPECT_NEAR(log.humans[0].nominal_path_length_m, 19.5, 0.35);
  EXPECT_GT(log.humans[0].nominal_time_s, 19.5 / 1.1 - 0.1);
  EXPECT_LT(log.humans[0].nominal_time_s, 19.5 / 0.9 + 0.1);
  // The robot is under way: 10 Hz planning, the PR2's speed limits.
  EXPECT_EQ(log.timing.cycles, 80u);
  EXPECT_EQ(log.timing.plan_ms.size(), 80u);
  double max_vx = 0.0;
  for (const auto& s : log.samples) max_vx = std::max(max_vx, s.robot.forward_speed_mps);
  EXPECT_GT(max_vx, 0.3);
  EXPECT_LE(max_vx, 0.7 + 1e-9);
  ASSERT_FALSE(log.proposals.empty());
  for (size_t i = 1; i < log.proposals.size(); ++i) {
    EXPECT_GE(log.proposals[i].time_s - log.proposals[i - 1].time_s, 1.0 - 1e-6);
    EXPECT_EQ(log.proposals[i].positions_in_map.size(), log.proposals[i].times_s.size());
  }
}

TEST(Lockstep, SocialForceRobotReachesTheGoalInAnEmptyCorridorWithinItsLimits) {
  Scenario s;
  std::string error;
  ASSERT_TRUE(LoadScenario(testing::ScenarioPath("corridor"), &s, &error)) << error;
  s.humans.clear();
  LockstepOptions o;
  o.config_path = testing::ConfigPath();
  o.planner = PlannerKind::kSocialForce;
  RunResult r;
  ASSERT_TRUE(RunLockstep(s, o, &r, &error)) << error;
  ASSERT_TRUE(testing::Success(r)) << r.stats.end_reason;
  // 12 m at up to 0.7 m/s, 0.3 m/s^2: at least 12 / 0.7 + 0.7 / 0.3 / 2 = 18.3 s.
  const double t = r.log.samples[testing::Arrival(r.log)].time_s;
  EXPECT_GT(t, 18.0);
  EXPECT_LT(t, 25.0);
  for (const auto& smp : r.log.samples) {
    EXPECT_LE(smp.robot.forward_speed_mps, 0.7 + 1e-9);
    EXPECT_GE(smp.robot.forward_speed_mps, -0.2 - 1e-9);
  }
  EXPECT_EQ(r.stats.wall_contacts, 0);
  EXPECT_LT(testing::PathRatio(r.log), 1.05);
}

}  // namespace
}  // namespace coopnav::sim
