// The reload logic: which keys are dynamic, what a diff between two configurations reports, the
// all-or-nothing decision, and what applying run-time parameters changes in the Navigator.
#include "daemon/runtime_parameters.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "daemon/navigator.h"

namespace coopnav::daemon {
namespace {

const std::string kConfigDir = std::string(COOPNAV_SOURCE_DIR) + "/config";

std::string ShippedText() {
  std::ifstream in(kConfigDir + "/coopnavd.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Writes `text` to a temporary file, with the shipped file's relative paths made absolute.
class TempConfig {
 public:
  explicit TempConfig(std::string text)
      : path_(std::filesystem::temp_directory_path().string() + "/coopnav_runtime_test_" +
              std::to_string(::getpid()) + "_" + std::to_string(counter_++) + ".yaml") {
    for (const std::string key : {"profiles_file: ", "profiles_dir: "}) {
      const size_t at = text.find(key);
      if (at != std::string::npos) text.insert(at + key.size(), kConfigDir + "/");
    }
    std::ofstream(path_) << text;
  }
  ~TempConfig() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  std::string path_;
};

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

LoadedConfig Load(const std::string& text) {
  TempConfig f(text);
  return LoadConfig(f.path());
}

TEST(RuntimeParameters, DynamicKeysAreTheDeclaredOnes) {
  EXPECT_TRUE(IsDynamicKey("planner.effort"));
  EXPECT_TRUE(IsDynamicKey("perception.prediction.mode"));
  EXPECT_TRUE(IsDynamicKey("safety.odom_timeout_s"));
  EXPECT_TRUE(IsDynamicKey("safety.max_speed_scale"));
  EXPECT_TRUE(IsDynamicKey("navigation.blocked_after_s"));
  EXPECT_TRUE(IsDynamicKey("loop.status_summary_hz"));
  EXPECT_FALSE(IsDynamicKey("safety"));  // a section name is not a key
  EXPECT_FALSE(IsDynamicKey("loop.rate_hz"));
  EXPECT_FALSE(IsDynamicKey("planner.effort_ratio"));
  EXPECT_FALSE(IsDynamicKey("planner.cycle.max_poses"));
  EXPECT_FALSE(IsDynamicKey("dds.domain_id"));
  EXPECT_FALSE(IsDynamicKey("robot.profile"));
  EXPECT_FALSE(IsDynamicKey("safetyx.odom_timeout_s"));
}

TEST(RuntimeParameters, IdenticalFilesHaveNoChanges) {
  const LoadedConfig a = Load(ShippedText());
  const LoadedConfig b = Load(ShippedText());
  EXPECT_TRUE(DiffConfig(a, b).empty());
  EXPECT_EQ(Decide(DiffConfig(a, b)), ReloadDecision::kUnchanged);
}

TEST(RuntimeParameters, DynamicOnlyChangesAreApplied) {
  const LoadedConfig a = Load(ShippedText());
  std::string text = Replace(ShippedText(), "max_speed_scale: 1.0", "max_speed_scale: 0.5");
  text = Replace(text, "effort: robot_takes_load", "effort: equal");
  text = Replace(text, "blocked_after_s: 20.0", "blocked_after_s: 35.0");
  const LoadedConfig b = Load(text);
  const auto changes = DiffConfig(a, b);
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_EQ(Decide(changes), ReloadDecision::kApply);
  const std::string d = Describe(changes, /*dynamic=*/true);
  EXPECT_NE(d.find("safety.max_speed_scale: 1.0 -> 0.5"), std::string::npos) << d;
  EXPECT_NE(d.find("planner.effort: robot_takes_load -> equal"), std::string::npos) << d;
  EXPECT_NE(d.find("navigation.blocked_after_s: 20.0 -> 35.0"), std::string::npos) << d;
  const RuntimeParameters p = RuntimeParametersOf(b.options);
  EXPECT_EQ(p.max_speed_scale, 0.5);
  EXPECT_EQ(p.effort, planner::EffortPreset::kEqual);
  EXPECT_EQ(p.navigation.blocked_after_s, 35.0);
}

TEST(RuntimeParameters, AnyStaticChangeMeansRestartAndNamesTheKey) {
  const LoadedConfig a = Load(ShippedText());
  std::string text = Replace(ShippedText(), "max_speed_scale: 1.0", "max_speed_scale: 0.5");
  text = Replace(text, "rate_hz: 10.0", "rate_hz: 20.0");
  const LoadedConfig b = Load(text);
  const auto changes = DiffConfig(a, b);
  EXPECT_EQ(Decide(changes), ReloadDecision::kRestartRequired);
  EXPECT_EQ(Describe(changes, /*dynamic=*/false), "loop.rate_hz: 10.0 -> 20.0");
  EXPECT_EQ(Describe(changes, /*dynamic=*/true), "safety.max_speed_scale: 1.0 -> 0.5");
}

TEST(RuntimeParameters, ChangedRobotProfileFileIsStatic) {
  LoadedConfig a = Load(ShippedText());
  LoadedConfig b = a;
  b.robot_profile_text += "\n# edited\n";
  const auto changes = DiffConfig(a, b);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].key, "robot profile file");
  EXPECT_EQ(Decide(changes), ReloadDecision::kRestartRequired);
}

TEST(RuntimeParameters, InvalidDynamicValueIsAConfigErrorNamingTheKey) {
  const std::string text = Replace(ShippedText(), "max_speed_scale: 1.0", "max_speed_scale: 3.0");
  try {
    Load(text);
    FAIL() << "accepted max_speed_scale 3";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("safety.max_speed_scale: 3 is outside [0.05, 1]"),
              std::string::npos)
        << e.what();
  }
}

TEST(RuntimeParameters, ApplyingChangesTheNavigatorsBehaviour) {
  const LoadedConfig c = Load(ShippedText());
  ManualClock clock(Time::FromSeconds(100.0));
  Navigator nav(c.options, &clock, /*worker_threaded=*/false);
  const double max_forward = c.options.daemon.robot.limits.max_forward_mps;
  EXPECT_EQ(nav.limiter().speed_scale(), 1.0);

  RuntimeParameters p = RuntimeParametersOf(c.options);
  p.max_speed_scale = 0.25;
  p.freshness.odom_timeout_s = 2.0;
  p.generation = 7;
  nav.ApplyRuntime(p);
  EXPECT_EQ(nav.limiter().speed_scale(), 0.25);
  // The limiter now caps forward speed at a quarter of the profile's.
  const auto limited = nav.limiter().Limit({10.0, 0.0, 0.0}, {10.0, 0.0, 0.0}, 0.1);
  EXPECT_NEAR(limited.command.vx, 0.25 * max_forward, 1e-12);
  // The next cycle's status says which reload is in force.
  const TickOutput& out = nav.Tick(clock.Now());
  EXPECT_TRUE(out.publish_status);
  EXPECT_NE(out.status.reason.find("run-time parameters applied (reload 7)"), std::string::npos)
      << out.status.reason;
  clock.Advance(Duration::FromSeconds(1.5));  // the next periodic summary
  const TickOutput& later = nav.Tick(clock.Now());
  ASSERT_TRUE(later.publish_status);
  EXPECT_EQ(later.status.reason.find("reload"), std::string::npos) << later.status.reason;
}

// The odometry history restarts on a sample older than its newest by more than the odometry
// timeout (a step back of the stamp clock, perception_bridge/odometry_history.h). A reload
// that changes safety.odom_timeout_s changes that reset age too: it used to stay at the
// start-up timeout, so with the timeout raised to 1 s a sample 0.5 s late still restarted the
// history (and one 0.2 s late after lowering it to 0.1 s did not).
TEST(RuntimeParameters, OdometryTimeoutChangeMovesTheHistoryResetAge) {
  const LoadedConfig a = Load(ShippedText());
  ASSERT_EQ(a.options.daemon.freshness.odom_timeout_s, 0.25);
  ManualClock clock(Time::FromSeconds(100.0));
  Navigator nav(a.options, &clock, /*worker_threaded=*/false);
  EXPECT_EQ(nav.perception().odometry().reset_age_s(), 0.25);
  // 50 Hz odometry for 1 s, arriving at its stamp.
  auto odom_at = [&](Time stamp) {
    OdometryMsg o;
    o.header = {stamp, "map"};
    o.child_frame_id = "base_link";
    clock.Set(stamp);
    nav.OnOdometry(o, stamp);
  };
  for (int k = 0; k <= 50; ++k) odom_at(Time::FromSeconds(100.0 + 0.02 * k));
  const Time newest = Time::FromSeconds(101.0);
  auto counters = [&] { return nav.perception().counters().odometry; };
  ASSERT_EQ(counters().accepted, 51u);

  // Reload: odom_timeout_s 0.25 -> 1.0, exactly as SIGHUP does it.
  const LoadedConfig b =
      Load(Replace(ShippedText(), "odom_timeout_s: 0.25", "odom_timeout_s: 1.0"));
  ASSERT_EQ(Decide(DiffConfig(a, b)), ReloadDecision::kApply);
  nav.ApplyRuntime(RuntimeParametersOf(b.options));
  EXPECT_EQ(nav.perception().odometry().reset_age_s(), 1.0);
  // 0.5 s older than the newest: within the new 1 s, a late sample (dropped), not a restart.
  odom_at(newest - Duration::FromSeconds(0.5));
  EXPECT_EQ(counters().resets, 0u);
  EXPECT_EQ(counters().out_of_order, 1u);
  EXPECT_EQ(nav.perception().odometry().size(), 51u);
  // 1.5 s older: beyond it, the history restarts from that sample.
  odom_at(newest - Duration::FromSeconds(1.5));
  EXPECT_EQ(counters().resets, 1u);
  EXPECT_EQ(nav.perception().odometry().size(), 1u);

  // Reload: 1.0 -> 0.1; 0.2 s older than the newest (now 99.5 s) restarts it.
  const LoadedConfig c =
      Load(Replace(ShippedText(), "odom_timeout_s: 0.25", "odom_timeout_s: 0.1"));
  nav.ApplyRuntime(RuntimeParametersOf(c.options));
  EXPECT_EQ(nav.perception().odometry().reset_age_s(), 0.1);
  for (int k = 1; k <= 10; ++k) odom_at(Time::FromSeconds(99.5 + 0.02 * k));  // newest 99.7 s
  odom_at(Time::FromSeconds(99.5));
  EXPECT_EQ(counters().resets, 2u);
  EXPECT_EQ(counters().out_of_order, 1u);
}

}  // namespace
}  // namespace coopnav::daemon
