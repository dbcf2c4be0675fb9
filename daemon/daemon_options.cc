#include "daemon/daemon_options.h"

#include <filesystem>

namespace coopnav::daemon {
namespace {

std::string Resolve(const std::string& path, const std::string& base) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(base) / path).lexically_normal().string();
}

}  // namespace

std::string TopicNamespaceError(const std::string& ns) {
  if (ns.empty()) return "";
  if (ns.size() > 100) return "longer than 100 characters";
  size_t token_start = 0;
  for (size_t i = 0; i <= ns.size(); ++i) {
    if (i == ns.size() || ns[i] == '/') {
      if (i == token_start) {
        return "'" + ns + "' has an empty token (leading, trailing or double '/')";
      }
      token_start = i + 1;
      continue;
    }
    const char c = ns[i];
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!alnum && c != '_') {
      return "'" + ns + "': '" + std::string(1, c) + "' is not allowed (letters, digits, '_', '/')";
    }
    if (i == token_start && c >= '0' && c <= '9') {
      return "'" + ns + "': a token must not start with a digit";
    }
  }
  return "";
}

std::string NamespacedTopic(const std::string& ns, const std::string& topic) {
  if (ns.empty()) return topic;
  if (topic.rfind("rt/", 0) == 0) return "rt/" + ns + "/" + topic.substr(3);
  return ns + "/" + topic;
}

DaemonOptions ReadDaemonOptions(OptionsReader& root, const std::string& config_dir) {
  DaemonOptions o;

  OptionsReader dds = root.Child("dds");
  o.dds.domain_id = static_cast<int>(dds.GetInt("domain_id", 0, 232));
  o.dds.profiles_file = Resolve(dds.GetString("profiles_file", true), config_dir);
  o.dds.profile_name = dds.GetString("profile", true);
  o.dds.name = "coopnavd";
  {
    // DDS Security (docs/security.md): PKI file paths, relative to the config file's directory.
    OptionsReader sec = dds.Child("security");
    transport::SecurityOptions& so = o.dds.security;
    so.enabled = sec.GetBool("enabled");
    for (auto [key, path] : {std::pair{"identity_ca", &so.identity_ca},
                             std::pair{"certificate", &so.certificate},
                             std::pair{"private_key", &so.private_key},
                             std::pair{"permissions_ca", &so.permissions_ca},
                             std::pair{"governance", &so.governance},
                             std::pair{"permissions", &so.permissions}}) {
      *path = Resolve(sec.GetString(key, true), config_dir);
      if (so.enabled && path->empty()) sec.AddError(key, "must be set when security is enabled");
    }
  }

  OptionsReader t = root.Child("topics");
  o.topics.ns = t.GetString("namespace", true);
  t.DescribeAllowed("namespace",
                    "\"\" or tokens [A-Za-z_][A-Za-z0-9_]* joined by '/', at most 100 characters");
  o.topics.scan = t.GetString("scan");
  o.topics.odom = t.GetString("odom");
  o.topics.human_tracks = t.GetString("human_tracks");
  o.topics.human_paths = t.GetString("human_paths");
  o.topics.goal_pose = t.GetString("goal_pose");
  o.topics.cancel = t.GetString("cancel");
  o.topics.map = t.GetString("map");
  o.topics.cmd_vel = t.GetString("cmd_vel");
  o.topics.cmd_vel_stamped = t.GetBool("cmd_vel_stamped");
  o.topics.global_plan = t.GetString("global_plan");
  o.topics.local_plan = t.GetString("local_plan");
  o.topics.status = t.GetString("status");
  if (const std::string e = TopicNamespaceError(o.topics.ns); !e.empty()) {
    t.AddError("namespace", e);
  } else {
    for (std::string* name :
         {&o.topics.scan, &o.topics.odom, &o.topics.human_tracks, &o.topics.goal_pose,
          &o.topics.cancel, &o.topics.map, &o.topics.cmd_vel, &o.topics.global_plan,
          &o.topics.local_plan, &o.topics.status}) {
      *name = NamespacedTopic(o.topics.ns, *name);
    }
  }

  OptionsReader loop = root.Child("loop");
  o.loop.rate_hz = loop.GetDouble("rate_hz", 1.0, 50.0);
  o.loop.planning_budget_fraction = loop.GetDouble("planning_budget_fraction", 0.1, 0.95);
  o.loop.status_summary_hz = loop.GetDouble("status_summary_hz", 0.1, 10.0);
  o.loop.realtime_priority = static_cast<int>(loop.GetInt("realtime_priority", 0, 99));
  o.loop.cpu_affinity = static_cast<int>(loop.GetInt("cpu_affinity", -1, 1023));
  o.loop.memory_trim_period_s = loop.GetDouble("memory_trim_period_s", 0.0, 3600.0);

  OptionsReader s = root.Child("safety");
  o.freshness.odom_timeout_s = s.GetDouble("odom_timeout_s", 0.01, 5.0);
  o.freshness.scan_timeout_s = s.GetDouble("scan_timeout_s", 0.01, 5.0);
  o.freshness.tracks_timeout_s = s.GetDouble("tracks_timeout_s", 0.01, 5.0);
  o.freshness.tracks_required = s.GetBool("tracks_required");
  o.freshness.max_stamp_lead_s = s.GetDouble("max_stamp_lead_s", 0.0, 10.0);
  o.max_speed_scale = s.GetDouble("max_speed_scale", 0.05, 1.0);

  OptionsReader g = root.Child("approach_guard");
  o.approach_guard.enabled = g.GetBool("enabled");
  o.approach_guard.horizon_s = g.GetDouble("horizon_s", 0.1, 10.0);
  o.approach_guard.step_s = g.GetDouble("step_s", 0.005, 0.5);
  o.approach_guard.min_surface_distance_m = g.GetDouble("min_surface_distance_m", 0.0, 2.0);
  OptionsReader m = root.Child("make_room");
  o.make_room.enabled = m.GetBool("enabled");
  o.make_room.contact_m = m.GetDouble("contact_m", 0.0, 1.0);
  o.make_room.speed_mps = m.GetDouble("speed_mps", 0.01, 1.0);
  o.make_room.horizon_s = m.GetDouble("horizon_s", 0.1, 10.0);
  o.make_room.wall_clearance_m = m.GetDouble("wall_clearance_m", 0.0, 1.0);

  OptionsReader n = root.Child("navigation");
  o.navigation.goal_tolerance_m = n.GetDouble("goal_tolerance_m", 0.01, 5.0);
  o.navigation.goal_yaw_tolerance_rad = n.GetDouble("goal_yaw_tolerance_rad", 0.01, 3.15);
  o.navigation.check_goal_yaw = n.GetBool("check_goal_yaw");
  o.navigation.blocked_after_s = n.GetDouble("blocked_after_s", 1.0, 600.0);
  o.navigation.progress_min_m = n.GetDouble("progress_min_m", 0.01, 5.0);

  OptionsReader robot = root.Child("robot");
  o.robot_profile_name = robot.GetString("profile");
  o.robot_profiles_dir = Resolve(robot.GetString("profiles_dir"), config_dir);
  const std::string profile_file = o.robot_profiles_dir + "/" + o.robot_profile_name + ".yaml";
  if (!std::filesystem::exists(profile_file)) {
    robot.AddError("profile", "no robot profile '" + o.robot_profile_name + "' (" + profile_file +
                                  " does not exist)");
  } else {
    // The profile is its own file, validated on its own; its errors are reported with its path.
    OptionsReader pr = OptionsReader::FromFile(profile_file);
    o.robot = ReadRobotProfile(pr);
    pr.Finish();
    if (o.robot.name != o.robot_profile_name) {
      robot.AddError("profile", "file " + profile_file + " names itself '" + o.robot.name + "'");
    }
  }
  return o;
}

}  // namespace coopnav::daemon
