// topics.namespace: several robots on one DDS domain (docs/multi_robot.md).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "daemon/daemon_options.h"

namespace coopnav::daemon {
namespace {

const std::string kConfigDir = std::string(COOPNAV_SOURCE_DIR) + "/config";

std::string WithNamespace(const std::string& ns) {
  std::ifstream in(kConfigDir + "/coopnavd.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string key = "namespace: \"\"";
  text.replace(text.find(key), key.size(), "namespace: \"" + ns + "\"");
  return text;
}

// Reads the daemon's sections of the shipped file with topics.namespace set; returns the error
// text ("" when valid) and the options.
std::string Read(const std::string& ns, DaemonOptions* o) {
  auto root = OptionsReader::FromString(WithNamespace(ns), "test.yaml");
  *o = ReadDaemonOptions(root, kConfigDir);
  for (const char* other : {"planner", "perception", "global_planner"}) root.Skip(other);
  try {
    root.Finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TopicNamespace, EveryTopicGetsTheNamespaceAfterTheRosPrefix) {
  DaemonOptions o;
  ASSERT_EQ(Read("robot1", &o), "");
  EXPECT_EQ(o.topics.ns, "robot1");
  EXPECT_EQ(o.topics.scan, "rt/robot1/scan");
  EXPECT_EQ(o.topics.odom, "rt/robot1/odom");
  EXPECT_EQ(o.topics.human_tracks, "rt/robot1/humans/tracks");
  EXPECT_EQ(o.topics.goal_pose, "rt/robot1/goal_pose");
  EXPECT_EQ(o.topics.cancel, "rt/robot1/coopnav/cancel");
  EXPECT_EQ(o.topics.map, "rt/robot1/map");
  EXPECT_EQ(o.topics.cmd_vel, "rt/robot1/cmd_vel");
  EXPECT_EQ(o.topics.global_plan, "rt/robot1/plan");
  EXPECT_EQ(o.topics.local_plan, "rt/robot1/coopnav/local_plan");
  EXPECT_EQ(o.topics.status, "rt/robot1/coopnav/status");
}

TEST(TopicNamespace, EmptyNamespaceLeavesTheShippedNames) {
  DaemonOptions o;
  ASSERT_EQ(Read("", &o), "");
  EXPECT_EQ(o.topics.cmd_vel, "rt/cmd_vel");
  EXPECT_EQ(o.topics.status, "rt/coopnav/status");
}

TEST(TopicNamespace, NestedNamespacesAndNonRosNames) {
  DaemonOptions o;
  ASSERT_EQ(Read("fleet_a/robot_2", &o), "");
  EXPECT_EQ(o.topics.cmd_vel, "rt/fleet_a/robot_2/cmd_vel");
  EXPECT_EQ(NamespacedTopic("robot1", "plain_dds_topic"), "robot1/plain_dds_topic");
  EXPECT_EQ(NamespacedTopic("", "rt/scan"), "rt/scan");
}

TEST(TopicNamespace, InvalidNamespacesAreRejectedNamingTheKey) {
  const std::pair<std::string, std::string> bad[] = {
      {"robot 1", "' ' is not allowed"},
      {"/robot1", "empty token"},
      {"robot1/", "empty token"},
      {"fleet//robot1", "empty token"},
      {"1robot", "must not start with a digit"},
      {"fleet/2nd", "must not start with a digit"},
      {"robot-1", "'-' is not allowed"},
      {"robot.1", "'.' is not allowed"},
      {std::string(101, 'r'), "longer than 100 characters"},
  };
  for (const auto& [ns, why] : bad) {
    DaemonOptions o;
    const std::string err = Read(ns, &o);
    EXPECT_NE(err.find("topics.namespace: "), std::string::npos) << ns << ": " << err;
    EXPECT_NE(err.find(why), std::string::npos) << ns << ": " << err;
    EXPECT_EQ(TopicNamespaceError(ns).empty(), false) << ns;
  }
  EXPECT_EQ(TopicNamespaceError("Robot_1/arm2"), "");
}

}  // namespace
}  // namespace coopnav::daemon
