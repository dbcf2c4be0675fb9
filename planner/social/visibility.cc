#include "planner/social/visibility.h"

#include <cmath>

namespace coopnav::planner::social {

VisibilityAngle ComputeVisibilityAngle(const double* human_pose, Vec2 robot_position) {
  VisibilityAngle out;
  const double dx = robot_position.x - human_pose[0];
  const double dy = robot_position.y - human_pose[1];
  const double d_sq = dx * dx + dy * dy;
  if (d_sq < 1e-18) return out;
  const double d = std::sqrt(d_sq);
  out.distance_m = d;
  out.phi = NormalizeAngle(std::atan2(dy, dx) - human_pose[2]);
  out.d_phi_d_robot = {-dy / d_sq, dx / d_sq};
  out.d_phi_d_theta_h = -1.0;
  out.d_dist_d_robot = {dx / d, dy / d};
  return out;
}

}  // namespace coopnav::planner::social
