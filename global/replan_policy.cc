#include "global/replan_policy.h"

#include <utility>

#include "global/path_utils.h"

namespace coopnav::global {

std::string_view ToString(ReplanReason reason) {
  switch (reason) {
    case ReplanReason::kNone: return "none";
    case ReplanReason::kNewGoal: return "new_goal";
    case ReplanReason::kPathBlocked: return "path_blocked";
    case ReplanReason::kStrayed: return "strayed";
    case ReplanReason::kRetryAfterFailure: return "retry_after_failure";
    case ReplanReason::kPeriodic: return "periodic";
  }
  return "unknown";
}

ReplanPolicy::ReplanPolicy(const ReplanOptions& options, const Clock& clock)
    : options_(options), clock_(clock) {}

void ReplanPolicy::SetGoal(const Pose2D& goal) {
  goal_ = goal;
  has_goal_ = true;
  ++goal_sequence_;
  goal_planned_ = false;
  last_failed_ = false;
}

void ReplanPolicy::ClearGoal() {
  has_goal_ = false;
  ++goal_sequence_;
  goal_planned_ = false;
  last_failed_ = false;
  path_.clear();
}

ReplanReason ReplanPolicy::Check(const Pose2D& robot, bool path_ahead_blocked) {
  last_blocked_ = path_ahead_blocked && !path_.empty();
  if (!has_goal_ || planning_) return ReplanReason::kNone;
  if (!goal_planned_) return ReplanReason::kNewGoal;
  const Time now = clock_.Now();
  const double since_start = (now - last_plan_start_).Seconds();
  const double since_finish = (now - last_plan_finish_).Seconds();
  const bool rate_ok = since_start >= options_.min_replan_interval_s;
  if (last_blocked_ && options_.replan_when_blocked && rate_ok) return ReplanReason::kPathBlocked;
  if (!path_.empty() && options_.stray_distance_m > 0.0 && rate_ok &&
      DistanceToPath(robot.Position(), path_) > options_.stray_distance_m) {
    return ReplanReason::kStrayed;
  }
  if (last_failed_ && since_finish >= options_.failure_retry_period_s) {
    return ReplanReason::kRetryAfterFailure;
  }
  if (options_.periodic_replan_period_s > 0.0 && since_start >= options_.periodic_replan_period_s) {
    return ReplanReason::kPeriodic;
  }
  return ReplanReason::kNone;
}

void ReplanPolicy::BeginPlan() {
  planning_ = true;
  goal_planned_ = true;
  planned_goal_sequence_ = goal_sequence_;
  last_plan_start_ = clock_.Now();
}

void ReplanPolicy::FinishPlan(GlobalPlanStatus status, std::vector<Pose2D> path) {
  planning_ = false;
  last_plan_finish_ = clock_.Now();
  if (planned_goal_sequence_ != goal_sequence_) {
    // Planned for a goal that has since changed or been cancelled: the next Check replans.
    return;
  }
  last_status_ = status;
  if (status == GlobalPlanStatus::kOk && !path.empty()) {
    path_ = std::move(path);
    path_goal_sequence_ = goal_sequence_;
    last_failed_ = false;
    last_blocked_ = false;
    return;
  }
  last_failed_ = true;
  if (last_blocked_ || path_goal_sequence_ != goal_sequence_) path_.clear();
}

}  // namespace coopnav::global
