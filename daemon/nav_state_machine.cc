#include "daemon/nav_state_machine.h"

#include <cmath>
#include <cstdio>

namespace coopnav::daemon {

void NavStateMachine::Set(NavState s, std::string reason) {
  if (s != state_ || reason != reason_) changed_ = true;
  state_ = s;
  reason_ = std::move(reason);
}

void NavStateMachine::OnGoal(const Pose2D& goal, Time now) {
  goal_ = goal;
  best_distance_m_ = INFINITY;
  last_progress_ = now;
  char buf[96];
  std::snprintf(buf, sizeof(buf), "navigating to (%.2f, %.2f)", goal.x, goal.y);
  Set(NavState::kNavigating, buf);
}

void NavStateMachine::OnCancel() {
  if (state_ != NavState::kIdle) Set(NavState::kIdle, "goal cancelled");
}

void NavStateMachine::OnNoGlobalPath(const std::string& why) {
  if (has_goal()) Set(NavState::kFailed, "no global path: " + why);
}

void NavStateMachine::OnRobotPose(const Pose2D& pose, Time now) {
  if (!has_goal()) return;
  const double d = (goal_.Position() - pose.Position()).Norm();
  const bool yaw_ok = !options_.check_goal_yaw ||
                      std::abs(NormalizeAngle(goal_.theta - pose.theta)) <=
                          options_.goal_yaw_tolerance_rad;
  if (d <= options_.goal_tolerance_m && yaw_ok) {
    Set(NavState::kGoalReached, "goal reached");
    return;
  }
  if (d < best_distance_m_ - options_.progress_min_m || !std::isfinite(best_distance_m_)) {
    best_distance_m_ = d;
    last_progress_ = now;
    if (state_ == NavState::kBlocked) Set(NavState::kNavigating, "progress resumed");
    return;
  }
  if (state_ == NavState::kNavigating && (now - last_progress_).Seconds() > options_.blocked_after_s) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "no progress for %.0f s", options_.blocked_after_s);
    Set(NavState::kBlocked, buf);
  }
}

}  // namespace coopnav::daemon
