#include "daemon/daemon_options.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace coopnav::daemon {
namespace {

const std::string kConfigDir = std::string(COOPNAV_SOURCE_DIR) + "/config";

std::string ErrorsOf(const std::string& yaml) {
  auto root = OptionsReader::FromString(yaml, "test.yaml");
  ReadDaemonOptions(root, kConfigDir);
  try {
    root.Finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string ShippedText() {
  std::ifstream in(kConfigDir + "/coopnavd.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(DaemonOptions, ShippedConfigEqualsDocumentedDefaults) {
  auto root = OptionsReader::FromFile(kConfigDir + "/coopnavd.yaml");
  const DaemonOptions o = ReadDaemonOptions(root, kConfigDir);
  for (const char* other : {"planner", "perception", "global_planner"}) {
    if (root.Has(other)) root.Skip(other);  // read by the components' own tests
  }
  root.Finish();
  const DaemonOptions d;
  EXPECT_EQ(o.dds.domain_id, 0);
  EXPECT_EQ(o.dds.profiles_file, kConfigDir + "/dds/coopnav_profiles.xml");
  EXPECT_EQ(o.topics.scan, d.topics.scan);
  EXPECT_EQ(o.topics.cmd_vel, d.topics.cmd_vel);
  EXPECT_EQ(o.topics.cancel, d.topics.cancel);
  EXPECT_EQ(o.topics.human_paths, d.topics.human_paths);
  EXPECT_EQ(o.loop.rate_hz, d.loop.rate_hz);
  EXPECT_EQ(o.loop.planning_budget_fraction, d.loop.planning_budget_fraction);
  EXPECT_EQ(o.freshness.odom_timeout_s, d.freshness.odom_timeout_s);
  EXPECT_EQ(o.freshness.tracks_required, d.freshness.tracks_required);
  EXPECT_EQ(o.max_speed_scale, d.max_speed_scale);
  EXPECT_EQ(o.loop.status_summary_hz, d.loop.status_summary_hz);
  EXPECT_EQ(o.navigation.goal_tolerance_m, d.navigation.goal_tolerance_m);
  EXPECT_EQ(o.navigation.blocked_after_s, d.navigation.blocked_after_s);
  EXPECT_EQ(o.robot.name, "pr2");
  EXPECT_EQ(o.robot.drive, DriveType::kOmnidirectional);
}

TEST(DaemonOptions, RateOutOfRangeNamesKeyAndRange) {
  std::string text = ShippedText();
  text.replace(text.find("rate_hz: 10.0"), 13, "rate_hz: 80.0");
  const std::string err = ErrorsOf(text);
  EXPECT_NE(err.find("loop.rate_hz: 80 is outside [1, 50]"), std::string::npos) << err;
}

TEST(DaemonOptions, MisspelledKeyIsRejected) {
  std::string text = ShippedText();
  text.replace(text.find("odom_timeout_s"), 14, "odom_timeout_ss");
  const std::string err = ErrorsOf(text);
  EXPECT_NE(err.find("safety.odom_timeout_ss: unknown key"), std::string::npos) << err;
  EXPECT_NE(err.find("safety.odom_timeout_s: missing required key"), std::string::npos) << err;
}

TEST(DaemonOptions, UnknownRobotProfileIsNamed) {
  std::string text = ShippedText();
  text.replace(text.find("profile: pr2"), 12, "profile: r2d2");
  const std::string err = ErrorsOf(text);
  EXPECT_NE(err.find("robot.profile: no robot profile 'r2d2'"), std::string::npos) << err;
}

}  // namespace
}  // namespace coopnav::daemon
