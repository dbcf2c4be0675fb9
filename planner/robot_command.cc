#include "planner/robot_command.h"

#include <algorithm>
#include <cmath>

namespace coopnav::planner {

Twist2D PairVelocityInBase(const double* p0, const double* p1, double dt, bool holonomic) {
  dt = std::max(dt, 1e-6);
  const double dx = p1[0] - p0[0];
  const double dy = p1[1] - p0[1];
  const double c = std::cos(p0[2]);
  const double s = std::sin(p0[2]);
  const double forward = c * dx + s * dy;
  Twist2D v;
  if (holonomic) {
    v.vx = forward / dt;
    v.vy = (-s * dx + c * dy) / dt;
  } else {
    v.vx = (forward >= 0.0 ? 1.0 : -1.0) * std::hypot(dx, dy) / dt;
  }
  v.omega = NormalizeAngle(p1[2] - p0[2]) / dt;
  return v;
}

double ForwardDisplacementWithin(const BandSet& bands, double horizon_s) {
  const Pose2D p0 = bands.pose2d(0, 0);
  const Vec2 heading{std::cos(p0.theta), std::sin(p0.theta)};
  Vec2 at = bands.pose2d(0, bands.num_poses() - 1).Position();
  double t = 0.0;
  for (int i = 0; i + 1 < bands.num_poses(); ++i) {
    const double dt = bands.dt_value(i);
    if (t + dt >= horizon_s) {
      const double f = dt > 1e-9 ? (horizon_s - t) / dt : 1.0;
      const Vec2 a = bands.pose2d(0, i).Position();
      at = a + f * (bands.pose2d(0, i + 1).Position() - a);
      break;
    }
    t += dt;
  }
  return (at - p0.Position()).Dot(heading);
}

Twist2D RobotCommandFromBand(const BandSet& bands, bool holonomic, const VelocityLimits& limits,
                             double backward_creep_mps) {
  if (bands.num_poses() < 2) return {};
  Twist2D v = PairVelocityInBase(bands.pose(0, 0), bands.pose(0, 1), bands.dt_value(0), holonomic);
  v.vx = std::clamp(v.vx, -limits.max_backward_mps, limits.max_forward_mps);
  v.vy = holonomic ? std::clamp(v.vy, -limits.max_lateral_mps, limits.max_lateral_mps) : 0.0;
  v.omega = std::clamp(v.omega, -limits.max_angular_radps, limits.max_angular_radps);
  if (v.vx < 0.0 && backward_creep_mps > 0.0) {
    const double back_m = -ForwardDisplacementWithin(bands, kCreepHorizonS);
    if (back_m > 0.0 && back_m < backward_creep_mps * kCreepHorizonS) v.vx = 0.0;
  }
  return v;
}

}  // namespace coopnav::planner
