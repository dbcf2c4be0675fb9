// The daemon's own options (the sections of coopnavd.yaml that belong to no library): DDS,
// topics, the loop, safety timeouts, navigation state and the robot profile selection.
#pragma once

#include <string>

#include "common/options.h"
#include "common/robot_profile.h"
#include "daemon/approach_guard.h"
#include "daemon/make_room.h"
#include "daemon/input_freshness.h"
#include "daemon/nav_state_machine.h"
#include "transport/participant.h"

namespace coopnav::daemon {

struct TopicNames {
  // topics.namespace: "" or ROS 2 name tokens ("robot1", "fleet/robot1"); inserted after the
  // rt/ prefix of every topic below (rt/cmd_vel -> rt/robot1/cmd_vel), so several robots share
  // one DDS domain. The names below are the final, namespaced ones.
  std::string ns;
  std::string scan = "rt/scan";
  std::string odom = "rt/odom";
  std::string human_tracks = "rt/humans/tracks";
  // Predicted paths of people from another process (perception.prediction.mode external or
  // auto): coopnav_msgs/CooperativePlan, of which only `humans` is read (id + map-frame points).
  std::string human_paths = "rt/humans/predicted_paths";
  std::string goal_pose = "rt/goal_pose";
  std::string cancel = "rt/coopnav/cancel";
  std::string map = "rt/map";
  std::string cmd_vel = "rt/cmd_vel";
  bool cmd_vel_stamped = false;  // geometry_msgs/TwistStamped instead of Twist
  std::string global_plan = "rt/plan";
  std::string local_plan = "rt/coopnav/local_plan";
  std::string status = "rt/coopnav/status";
};

struct LoopOptions {
  double rate_hz = 10.0;                 // planning loop rate, 1..50 Hz
  double planning_budget_fraction = 0.7; // share of the period the optimiser may use
  double status_summary_hz = 1.0;
  int realtime_priority = 0;             // SCHED_FIFO priority 1..99; 0 = normal scheduling
  int cpu_affinity = -1;                 // pin the loop to this CPU; -1 = no pinning
  double memory_trim_period_s = 10.0;    // free arena pages back to the OS this often; 0 = never
};

struct DaemonOptions {
  transport::ParticipantOptions dds;
  TopicNames topics;
  LoopOptions loop;
  FreshnessOptions freshness;
  // safety.max_speed_scale: the command limiter's velocity limits are the robot profile's times
  // this factor (0.05..1), e.g. a slow mode near a crowd, switchable at run time (SIGHUP).
  double max_speed_scale = 1.0;
  ApproachGuardOptions approach_guard;  // approach_guard: (approach_guard.h)
  MakeRoomOptions make_room;            // make_room: (make_room.h)
  NavStateOptions navigation;
  std::string robot_profile_name = "pr2";
  std::string robot_profiles_dir = "robots";
  RobotProfile robot;
};

// "" if `ns` is a valid topics.namespace, else why not: tokens of [A-Za-z0-9_] not starting
// with a digit, separated by single '/', no leading or trailing '/', at most 100 characters.
std::string TopicNamespaceError(const std::string& ns);
// Applies a namespace to one DDS topic name: "rt/x" -> "rt/<ns>/x"; a name without the ROS 2
// "rt/" prefix gets "<ns>/" in front. An empty namespace returns the name unchanged.
std::string NamespacedTopic(const std::string& ns, const std::string& topic);

// Reads the daemon's sections from the root reader. Relative paths (DDS profiles file, robot
// profiles directory) are resolved against `config_dir`, the directory of coopnavd.yaml. The
// robot profile file is read and validated too; its errors name the profile file.
DaemonOptions ReadDaemonOptions(OptionsReader& root, const std::string& config_dir);

}  // namespace coopnav::daemon
