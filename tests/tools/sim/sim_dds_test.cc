// Lockstep and real time over DDS agree: the corridor's first 8 s (the approach, until the
// person is about 3 m away) simulated in process with the Navigator on simulated time, and again
// in real time against a separate, unchanged coopnavd process on this test's DDS domain.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/tools/sim/run_checks.h"
#include "tools/sim/dds_run.h"

extern char** environ;

namespace coopnav::sim {
namespace {

int TestDomain() {
  const char* env = std::getenv("COOPNAV_TEST_DOMAIN_ID");
  return env != nullptr ? std::atoi(env) : 121;
}

class Daemon {
 public:
  Daemon() {
    std::vector<std::string> args = {std::string(COOPNAV_BIN_DIR) + "/coopnavd", "--config",
                                     testing::ConfigPath(), "--domain",
                                     std::to_string(TestDomain())};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    EXPECT_EQ(posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  }
  ~Daemon() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }

 private:
  pid_t pid_ = -1;
};

TEST(SimDds, RealtimeAgainstCoopnavdAgreesWithLockstep) {
  constexpr double kSeconds = 8.0;
  const RunResult lock = testing::Run("corridor", PlannerKind::kCooperative, 2, kSeconds);
  ASSERT_FALSE(lock.log.samples.empty());

  Scenario s;
  std::string error;
  ASSERT_TRUE(LoadScenario(testing::ScenarioPath("corridor"), &s, &error)) << error;
  s.time_limit_s = kSeconds;
  Daemon daemon;
  RealtimeOptions o;
  o.config_path = testing::ConfigPath();
  o.domain_id = TestDomain();
  o.seed = 2;
  RunResult rt;
  ASSERT_TRUE(RunRealtime(s, o, &rt, &error)) << error;
  ASSERT_EQ(rt.log.samples.size(), lock.log.samples.size());

  // Same scene (same seed): the person's samples are identical until the robot's proposals
  // differ; the robot's path agrees within tolerance (the daemon plans on the wall clock with
  // its 50 ms budget and its own OMPL randomness, commands arrive a cycle late over DDS).
  double max_gap = 0.0, max_lateral = 0.0;
  for (size_t i = 0; i < rt.log.samples.size(); ++i) {
    const Vec2 a = lock.log.samples[i].robot.pose_in_map.Position();
    const Vec2 b = rt.log.samples[i].robot.pose_in_map.Position();
    max_gap = std::max(max_gap, (a - b).Norm());
    max_lateral = std::max(max_lateral, std::abs(a.y - b.y));
  }
  const Vec2 end_lock = lock.log.samples.back().robot.pose_in_map.Position();
  const Vec2 end_rt = rt.log.samples.back().robot.pose_in_map.Position();
  std::printf(
      "robot after %.0f s: lockstep (%.2f, %.2f), DDS (%.2f, %.2f); max gap %.3f m, "
      "max lateral gap %.3f m; DDS plan cycles %llu\n",
      kSeconds, end_lock.x, end_lock.y, end_rt.x, end_rt.y, max_gap, max_lateral,
      static_cast<unsigned long long>(rt.log.timing.cycles));
  EXPECT_GT(end_rt.x, 1.5);  // it really drove over DDS
  // The same path (laterally within 0.3 m) with the same progress within 1 m after 8 s: over
  // DDS the daemon plans on the wall clock within its 50 ms budget (fewer iterations when the
  // machine is loaded) and each command arrives up to a cycle late, so the robot lags a little.
  EXPECT_LT(max_lateral, 0.3);
  EXPECT_LT(std::abs(end_rt.x - end_lock.x), 1.0);
  EXPECT_LT(max_gap, 1.0);
  EXPECT_FALSE(rt.stats.collision);
  EXPECT_FALSE(lock.stats.collision);
}

}  // namespace
}  // namespace coopnav::sim
