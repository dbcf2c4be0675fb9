// The daemon's navigation state: IDLE (no goal) -> NAVIGATING -> GOAL_REACHED, or BLOCKED (no
// progress for a configured time) or FAILED (no global path), each with a reason for people.
//
//   IDLE --goal--> NAVIGATING --within tolerance--> GOAL_REACHED
//                  NAVIGATING --no progress for blocked_after--> BLOCKED --progress--> NAVIGATING
//                  NAVIGATING/BLOCKED --no global path--> FAILED
//   any --cancel--> IDLE;  any --new goal--> NAVIGATING
//
// BLOCKED is not terminal: the planner keeps trying, because a cooperative robot waiting at a
// door for a person is *supposed* to stand still for a while; blocked_after must exceed that.
#pragma once

#include <string>

#include "common/geometry.h"
#include "common/messages.h"
#include "common/time.h"

namespace coopnav::daemon {

struct NavStateOptions {
  double goal_tolerance_m = 0.2;
  double goal_yaw_tolerance_rad = 0.3;
  bool check_goal_yaw = false;       // omnidirectional robots can also be asked to match yaw
  double blocked_after_s = 20.0;     // no progress for this long -> BLOCKED
  double progress_min_m = 0.3;       // getting this much closer to the goal counts as progress
};

class NavStateMachine {
 public:
  explicit NavStateMachine(const NavStateOptions& options) : options_(options) {}

  // Run-time parameter change (tolerances, blocked timing); the state and its history stay.
  void SetOptions(const NavStateOptions& options) { options_ = options; }
  const NavStateOptions& options() const { return options_; }

  void OnGoal(const Pose2D& goal, Time now);
  void OnCancel();
  void OnNoGlobalPath(const std::string& why);
  // Once per cycle while a goal is active.
  void OnRobotPose(const Pose2D& pose, Time now);

  NavState state() const { return state_; }
  const std::string& reason() const { return reason_; }
  bool has_goal() const { return state_ == NavState::kNavigating || state_ == NavState::kBlocked; }
  const Pose2D& goal() const { return goal_; }
  // True once after each state change (the daemon publishes status then).
  bool TakeChanged() {
    const bool c = changed_;
    changed_ = false;
    return c;
  }

 private:
  void Set(NavState s, std::string reason);

  NavStateOptions options_;
  NavState state_ = NavState::kIdle;
  std::string reason_ = "no goal";
  bool changed_ = false;
  Pose2D goal_;
  double best_distance_m_ = 0.0;
  Time last_progress_;
};

}  // namespace coopnav::daemon
