// The simulated robot base: integrates the commanded velocity (base frame) with the robot
// profile's limits. Differential drive moves only along its heading (vy is dropped);
// omnidirectional drives take vx, vy and omega. The measured velocity approaches the command
// within the profile's acceleration limits when speeding up and `brake_accel_factor` times
// those limits when slowing down (a base brakes harder than the planner may accelerate).
#pragma once

#include "common/geometry.h"
#include "common/robot_profile.h"

namespace coopnav::sim {

class RobotModel {
 public:
  RobotModel(const RobotProfile& profile, double brake_accel_factor, const Pose2D& start);

  // Clamps a command to the velocity limits (what the base accepts).
  Twist2D ClampToLimits(const Twist2D& command) const;
  // Advances by dt_s under the last command; returns the motion's new pose (not yet applied).
  Pose2D Predict(const Twist2D& command, double dt_s, Twist2D* velocity_after) const;
  void Apply(const Pose2D& pose, const Twist2D& velocity) {
    pose_ = pose;
    velocity_ = velocity;
  }
  // One step: Predict + Apply.
  void Step(const Twist2D& command, double dt_s);

  const Pose2D& pose() const { return pose_; }
  const Twist2D& velocity_in_base() const { return velocity_; }  // measured
  Vec2 velocity_in_map() const;
  const RobotProfile& profile() const { return profile_; }

 private:
  RobotProfile profile_;
  double brake_factor_;
  Pose2D pose_;
  Twist2D velocity_;
};

}  // namespace coopnav::sim
