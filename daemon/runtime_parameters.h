// Run-time parameters: the few configuration keys coopnavd applies while running (on SIGHUP, at
// a cycle boundary), because changing them needs no new buffers, threads or DDS entities. Every
// other key is static: it takes a restart.
//
// A reload is all or nothing: the new file is validated completely; if it is invalid, or if any
// static key differs from the running configuration, nothing is applied.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "daemon/config_loader.h"
#include "daemon/input_freshness.h"
#include "daemon/nav_state_machine.h"
#include "perception_bridge/prediction.h"
#include "planner/cooperative_planner.h"

namespace coopnav::daemon {

struct RuntimeParameters {
  planner::EffortPreset effort = planner::EffortPreset::kRobotTakesLoad;  // planner.effort
  perception::PredictionMode prediction_mode = perception::PredictionMode::kAuto;
  FreshnessOptions freshness;      // safety.*_timeout_s, safety.tracks_required
  double max_speed_scale = 1.0;    // safety.max_speed_scale
  NavStateOptions navigation;      // navigation.*
  double status_summary_hz = 1.0;  // loop.status_summary_hz
  uint64_t generation = 0;         // 0 = from start-up; +1 per applied reload
};

RuntimeParameters RuntimeParametersOf(const NavigatorOptions& options);

// The dynamic keys as dotted paths; a path ending in ".*" covers its whole section.
const std::vector<std::string>& DynamicKeys();
bool IsDynamicKey(std::string_view dotted_key);

struct ConfigChange {
  std::string key;  // dotted path, or "robot profile file" / "DDS profiles file"
  std::string before, after;
  bool dynamic = false;
};

// Every key whose value differs (as written: "1" and "1.0" differ), keys present in only one of
// the two, and changed contents of the robot profile and DDS profiles files (both static).
std::vector<ConfigChange> DiffConfig(const LoadedConfig& running, const LoadedConfig& next);

enum class ReloadDecision {
  kUnchanged,        // nothing differs
  kApply,            // only dynamic keys differ: apply them
  kRestartRequired,  // a static key differs: apply nothing
};
ReloadDecision Decide(const std::vector<ConfigChange>& changes);

// "planner.effort: robot_takes_load -> equal, safety.max_speed_scale: 1.0 -> 0.5"
std::string Describe(const std::vector<ConfigChange>& changes, bool dynamic);

}  // namespace coopnav::daemon
