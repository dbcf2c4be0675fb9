#include "tools/sim/robot_model.h"

#include <algorithm>
#include <cmath>

namespace coopnav::sim {
namespace {

// Moves `current` towards `target` by at most accel * dt when |v| grows (or the sign flips) and
// brake * dt when it shrinks.
double Approach(double current, double target, double accel, double brake, double dt) {
  const bool slowing = (current > 0.0 && target >= 0.0 && target < current) ||
                       (current < 0.0 && target <= 0.0 && target > current);
  const double max_change = (slowing ? brake : accel) * dt;
  return current + std::clamp(target - current, -max_change, max_change);
}

}  // namespace

RobotModel::RobotModel(const RobotProfile& profile, double brake_accel_factor, const Pose2D& start)
    : profile_(profile), brake_factor_(brake_accel_factor), pose_(start) {}

Twist2D RobotModel::ClampToLimits(const Twist2D& c) const {
  const VelocityLimits& l = profile_.limits;
  Twist2D out;
  if (!IsFinite(c)) return out;
  out.vx = std::clamp(c.vx, -l.max_backward_mps, l.max_forward_mps);
  out.vy = profile_.drive == DriveType::kOmnidirectional
               ? std::clamp(c.vy, -l.max_lateral_mps, l.max_lateral_mps)
               : 0.0;
  out.omega = std::clamp(c.omega, -l.max_angular_radps, l.max_angular_radps);
  return out;
}

Pose2D RobotModel::Predict(const Twist2D& command, double dt, Twist2D* velocity_after) const {
  const VelocityLimits& l = profile_.limits;
  const Twist2D target = ClampToLimits(command);
  Twist2D v;
  v.vx = Approach(velocity_.vx, target.vx, l.max_forward_accel_mps2,
                  brake_factor_ * l.max_forward_accel_mps2, dt);
  v.vy = Approach(velocity_.vy, target.vy, l.max_lateral_accel_mps2,
                  brake_factor_ * l.max_lateral_accel_mps2, dt);
  v.omega = Approach(velocity_.omega, target.omega, l.max_angular_accel_radps2,
                     brake_factor_ * l.max_angular_accel_radps2, dt);
  // Midpoint heading: exact enough at millisecond steps, and exact for straight motion.
  const double mid = pose_.theta + 0.5 * v.omega * dt;
  const double c = std::cos(mid), s = std::sin(mid);
  Pose2D p;
  p.x = pose_.x + (c * v.vx - s * v.vy) * dt;
  p.y = pose_.y + (s * v.vx + c * v.vy) * dt;
  p.theta = NormalizeAngle(pose_.theta + v.omega * dt);
  if (velocity_after != nullptr) *velocity_after = v;
  return p;
}

void RobotModel::Step(const Twist2D& command, double dt_s) {
  Twist2D v;
  const Pose2D p = Predict(command, dt_s, &v);
  Apply(p, v);
}

Vec2 RobotModel::velocity_in_map() const {
  const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
  return {c * velocity_.vx - s * velocity_.vy, s * velocity_.vx + c * velocity_.vy};
}

}  // namespace coopnav::sim
