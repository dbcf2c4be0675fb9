// The last stage before a velocity command leaves the process, independent of the optimiser:
// whatever the planner produced, what is sent is finite, within the robot's velocity limits and
// within its acceleration limits relative to the previous command.
//
// A safety stop (stale input, planner failure, infeasible plan) commands zero at once: braking
// to a standstill within the robot's own capability is the base controller's job, and the
// acceleration limits bound speeding up and steering changes, never a stop.
#pragma once

#include <cstdint>

#include "common/geometry.h"
#include "common/robot_profile.h"

namespace coopnav::daemon {

class CommandLimiter {
 public:
  CommandLimiter(DriveType drive, const VelocityLimits& limits);

  struct Result {
    Twist2D command;
    bool was_non_finite = false;  // the input had a NaN/Inf and was replaced by zero
    bool was_clamped = false;     // a velocity or acceleration limit changed the command
  };

  // desired: what the planner asks for; previous: the last command sent; dt_s: time since it.
  Result Limit(const Twist2D& desired, const Twist2D& previous, double dt_s) const;

  static Twist2D Stop() { return Twist2D{}; }

  // Velocity limits = the profile's times `scale` (0 < scale <= 1; acceleration limits stay):
  // the run-time slow mode (safety.max_speed_scale). Call between cycles.
  void SetSpeedScale(double scale);
  double speed_scale() const { return speed_scale_; }

 private:
  DriveType drive_;
  VelocityLimits profile_limits_;  // as in the robot profile
  VelocityLimits limits_;          // in force: velocity limits scaled by speed_scale_
  double speed_scale_ = 1.0;
};

}  // namespace coopnav::daemon
