// When to replan the global path: pure logic on an injected clock, no planning inside.
//
// The worker calls Check() every cycle with the robot's pose and whether the current path ahead
// is blocked (IsPathBlocked on the costmap); when it returns a reason it calls BeginPlan(), runs
// GlobalPlanner::Plan() and hands the outcome to FinishPlan(). While a plan is being computed the
// old path stays current (the local planner keeps following it) and Check() returns kNone.
//
// Reasons, highest priority first:
//   kNewGoal            a goal was set since the last plan started;
//   kPathBlocked        the path ahead crosses a cell the robot cannot be in;
//   kStrayed            the robot is farther than stray_distance_m from the path;
//   kRetryAfterFailure  the last plan failed and failure_retry_period_s has passed;
//   kPeriodic           periodic_replan_period_s since the last plan started (0 disables).
// Blocked and strayed are rate-limited by min_replan_interval_s so a persistent condition does
// not replan every cycle. A plan finished for an older goal is discarded.
//
// On a failed plan the old path is kept unless it is blocked (following a blocked path is never
// useful) or it was planned for another goal (it leads somewhere the robot was told not to go
// any more); the status is kept for the daemon to report.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "common/geometry.h"
#include "common/time.h"
#include "global/global_planner.h"

namespace coopnav::global {

struct ReplanOptions {
  double periodic_replan_period_s = 5.0;  // 0 disables periodic replanning
  bool replan_when_blocked = true;
  double stray_distance_m = 1.0;          // 0 disables the stray check
  double min_replan_interval_s = 0.5;     // rate limit for blocked / strayed
  double failure_retry_period_s = 1.0;
};

enum class ReplanReason : uint8_t {
  kNone,
  kNewGoal,
  kPathBlocked,
  kStrayed,
  kRetryAfterFailure,
  kPeriodic,
};

std::string_view ToString(ReplanReason reason);

class ReplanPolicy {
 public:
  ReplanPolicy(const ReplanOptions& options, const Clock& clock);

  void SetGoal(const Pose2D& goal_in_map);
  // Cancels navigation: no goal, no path.
  void ClearGoal();

  ReplanReason Check(const Pose2D& robot_in_map, bool path_ahead_blocked);
  void BeginPlan();
  void FinishPlan(GlobalPlanStatus status, std::vector<Pose2D> path);

  bool has_goal() const { return has_goal_; }
  const Pose2D& goal() const { return goal_; }
  bool planning() const { return planning_; }
  // The path to follow (the previous one while a plan is computed); empty when none.
  const std::vector<Pose2D>& current_path() const { return path_; }
  GlobalPlanStatus last_status() const { return last_status_; }

 private:
  ReplanOptions options_;
  const Clock& clock_;
  bool has_goal_ = false;
  Pose2D goal_;
  uint64_t goal_sequence_ = 0;           // increments on every SetGoal / ClearGoal
  uint64_t planned_goal_sequence_ = 0;   // goal of the plan last begun
  bool goal_planned_ = false;            // a plan was begun for the current goal
  bool planning_ = false;
  bool last_failed_ = false;
  bool last_blocked_ = false;
  Time last_plan_start_;
  Time last_plan_finish_;
  GlobalPlanStatus last_status_ = GlobalPlanStatus::kOk;
  std::vector<Pose2D> path_;
  uint64_t path_goal_sequence_ = 0;      // goal path_ was planned for
};

}  // namespace coopnav::global
