#include "daemon/config_loader.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/options.h"

namespace coopnav::daemon {
namespace {

std::string ReadText(const std::string& path) {
  if (path.empty()) return "";
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

LoadedConfig LoadConfig(const std::string& path) {
  OptionsReader root = OptionsReader::FromFile(path);
  const std::string dir = std::filesystem::absolute(path).parent_path().string();
  LoadedConfig c;
  c.options.daemon = ReadDaemonOptions(root, dir);
  OptionsReader perception = root.Child("perception");
  c.options.perception = perception::ReadPerceptionOptions(perception);
  // A step back of the odometry stamps beyond the odometry timeout restarts the history
  // (perception_bridge/odometry_history.h): one number, so the two cannot disagree.
  c.options.perception.odometry.reset_if_older_by_s = c.options.daemon.freshness.odom_timeout_s;
  OptionsReader global = root.Child("global_planner");
  c.options.global_planner = global::ReadGlobalPlannerOptions(global);
  OptionsReader planner_section = root.Child("planner");
  c.options.planner = planner::ReadPlannerOptions(planner_section);
  root.Finish();
  c.effective = YAML::Clone(root.node());
  // The two files the configuration points to are part of it: a changed robot profile or DDS
  // profile is a static change a reload must notice.
  c.robot_profile_text = ReadText(c.options.daemon.robot_profiles_dir + "/" +
                                  c.options.daemon.robot_profile_name + ".yaml");
  c.dds_profiles_text = ReadText(c.options.daemon.dds.profiles_file);
  return c;
}

}  // namespace coopnav::daemon
