// The lockstep runner: the daemon's per-cycle logic (daemon::Navigator, the same planner code)
// stepped in process on a ManualClock, fed the simulation's sensor messages on their own
// schedules, planning at coopnavd.yaml's loop rate. Deterministic per seed and faster than real
// time. Baselines in the same harness:
//   cooperative   coopnavd.yaml as shipped;
//   reactive      the same optimiser with planner.cycle.max_humans_in_band = 0 (everyone is a
//                 moving obstacle) and perception.prediction.mode = constant_velocity;
//   social-force  no navigator: the robot is a social-force agent (social_force.h) that walks
//                 the robot's A* route to its goal; its velocity is the command, within the
//                 robot profile's limits.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "daemon/navigator.h"
#include "tools/report/run_log.h"
#include "tools/sim/message_sink.h"
#include "tools/sim/scenario.h"
#include "tools/sim/simulation.h"

namespace coopnav::sim {

enum class PlannerKind { kCooperative, kReactive, kSocialForce };
const char* ToString(PlannerKind kind);
bool ParsePlannerKind(const std::string& name, PlannerKind* kind);

// Reads coopnavd.yaml with the daemon's own readers (every key, every range), then applies:
// the scenario's robot profile (when it names one), the planner kind, and for lockstep runs
// what makes them deterministic: OMPL seeded (global_planner.planner.random_seed, when 0),
// its work bounded by evaluations instead of wall-clock time, no wall-clock warm-up.
bool LoadNavigatorOptions(const std::string& config_path, const std::string& robot_profile,
                          PlannerKind kind, bool lockstep, daemon::NavigatorOptions* options,
                          std::string* error);

// The global planner's work bound in lockstep runs (evaluations per plan).
inline constexpr uint64_t kLockstepGlobalEvaluations = 20000;

struct RunResult {
  report::RunLog log;
  SimStats stats;
  double wall_time_s = 0.0;
};

struct LockstepOptions {
  std::string config_path;  // coopnavd.yaml
  PlannerKind planner = PlannerKind::kCooperative;
  uint64_t seed = 1;
  // Called after every simulated second with the simulated time (progress display).
  std::function<void(double)> on_second;
  // Called with every status the navigator publishes (state changes and the 1 Hz summary).
  std::function<void(double, const PlannerStatusMsg&)> on_status;
  MessageSink* sink = nullptr;  // optional copy of every message (not for social-force)
};

bool RunLockstep(const Scenario& scenario, const LockstepOptions& options, RunResult* result,
                 std::string* error);

// The social-force robot's command for one planning period (exposed for tests).
Twist2D SocialForceRobotCommand(const Simulation& sim, const Polyline& route, double period_s);

}  // namespace coopnav::sim
