// The daemon's per-cycle logic, without DDS and without threads: inputs go in as our message
// value types, Tick() runs one planning cycle and returns the command, the local plan and the
// status to publish. coopnavd drives it from its loop thread; the lockstep simulator and the
// replay tests drive it on simulated time. Every safety rule lives here, independent of the
// optimiser: a stale input, a planner failure or an infeasible plan gives a zero command in the
// same cycle, and the command limiter bounds every command.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/messages.h"
#include "common/robot_profile.h"
#include "common/status.h"
#include "common/time.h"
#include "daemon/approach_guard.h"
#include "daemon/command_limiter.h"
#include "daemon/daemon_options.h"
#include "daemon/global_worker.h"
#include "daemon/input_freshness.h"
#include "daemon/nav_state_machine.h"
#include "daemon/navigator_options.h"
#include "daemon/runtime_parameters.h"
#include "perception_bridge/perception_bridge.h"
#include "planner/cooperative_planner.h"

namespace coopnav::daemon {

struct TickOutput {
  Twist2D command;                 // what to publish on cmd_vel (robot base frame)
  CycleStatus cycle_status = CycleStatus::kNoGoal;
  bool publish_status = false;     // a state change or the periodic summary is due
  PlannerStatusMsg status;
  bool publish_local_plan = false;
  CooperativePlanMsg local_plan;
  bool publish_global_plan = false;
  PathMsg global_plan;
  // Where TickCommand's time went, on the stamp clock (coopnavd --loop-timing; zero in a cycle
  // without a plan): the cycle's `now` -> the optimiser's start, the optimiser, its end -> the
  // end of TickCommand.
  Duration before_plan;
  Duration plan_elapsed;
  Duration after_plan;
};

class Navigator {
 public:
  // `clock` gives stamps (system time on a robot, simulated time in simulation). If
  // `worker_threaded` the global planner runs on its own thread; otherwise Tick() steps it
  // synchronously (deterministic lockstep).
  Navigator(const NavigatorOptions& options, const Clock* clock, bool worker_threaded);
  ~Navigator();

  void OnOdometry(const OdometryMsg& msg, Time arrival);
  void OnScan(const LaserScanMsg& msg, Time arrival);
  void OnTrackedHumans(const TrackedHumansMsg& msg, Time arrival);
  // People's predicted paths from another process: each `humans` entry (tracker id, map-frame
  // points) becomes that person's external path (perception.prediction.mode external / auto).
  void OnHumanPaths(const CooperativePlanMsg& msg, Time arrival);
  void OnMap(const OccupancyGridMsg& msg);
  void OnGoal(const PoseStampedMsg& msg);
  void OnCancel();

  // One planning cycle at `now` (the stamp clock). The returned reference is valid until the
  // next call. Tick(now) is TickCommand(now) followed by CompleteTick().
  const TickOutput& Tick(Time now);
  // The same cycle in two halves, for a caller that publishes the command the moment it exists
  // (coopnavd): TickCommand computes the command and the status and leaves `local_plan` unfilled
  // (`publish_local_plan` says one is due); CompleteTick fills it. Copying every band into the
  // message is work the robot need not wait for.
  const TickOutput& TickCommand(Time now);
  const TickOutput& CompleteTick();

  NavState state() const { return state_.state(); }
  const std::string& reason() const { return state_.reason(); }
  const perception::PerceptionBridge& perception() const { return perception_; }
  // The human predictions of the last planning cycle.
  const std::vector<perception::HumanPrediction>& predictions() const { return predictions_; }
  const planner::CooperativePlanner& planner() const { return *planner_; }
  // Applies run-time parameters (daemon/runtime_parameters.h) between two cycles. The next
  // Tick publishes a status whose reason names the reload generation.
  void ApplyRuntime(const RuntimeParameters& params);
  const RuntimeParameters& runtime() const { return runtime_; }
  const CommandLimiter& limiter() const { return limiter_; }
  // How much the approach guard scaled the last command down (1: not at all).
  double last_guard_scale() const { return last_guard_scale_; }

  // Test hook: force the optimiser's result to fail (the daemon's fault-injection option).
  void InjectPlannerFailure(bool on) { inject_failure_ = on; }

 private:
  void FillStatus(Time now, const std::string& reason);
  // guard_humans_ from the current tracks (the approach guard's and make_room's view of people).
  void FillGuardHumans();

  NavigatorOptions options_;
  const Clock* clock_;
  bool worker_threaded_;
  perception::PerceptionBridge perception_;
  GlobalPlanWorker worker_;
  std::unique_ptr<planner::CooperativePlanner> planner_;
  CommandLimiter limiter_;
  ApproachGuard guard_;
  InputFreshness freshness_;
  NavStateMachine state_;

  bool have_odom_ = false;
  Pose2D robot_pose_;
  Twist2D robot_velocity_;
  uint64_t goal_sequence_ = 0;
  uint64_t path_seen_ = 0;
  GlobalPathSnapshot path_;
  bool global_plan_dirty_ = false;
  bool static_people_handed_over_ = false;  // since the goal was set (see IsDefinitiveFailure)

  Twist2D last_command_;
  // On the monotone loop time (InputFreshness::LoopTime), not the stamp clock.
  Time last_tick_;
  Time last_summary_;
  Time last_worker_update_;
  uint64_t cycles_ = 0;
  bool inject_failure_ = false;
  double last_guard_scale_ = 1.0;
  RuntimeParameters runtime_;
  bool runtime_applied_ = false;  // a reload happened since the last status
  Time plan_stamp_;               // the cycle whose plan message CompleteTick still owes
  bool plan_message_due_ = false;

  // Buffers reused every cycle.
  std::vector<perception::HumanPrediction> predictions_;
  std::vector<std::vector<planner::PredictedSample>> predicted_paths_;
  std::vector<planner::PlannerHuman> planner_humans_;
  std::vector<GuardHuman> guard_humans_;
  PathMsg external_path_;
  TickOutput out_;
};

}  // namespace coopnav::daemon
