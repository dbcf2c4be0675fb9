// Visibility of the robot from a human, with gradients.
//
// phi = normalize(atan2(p_R - p_H) - theta_H): the bearing of the robot relative to the human's
// heading, in (-pi, pi]; 0 straight ahead, +-pi right behind the human. Undefined when the two
// positions coincide: phi = 0 (as if in view) with zero gradient is returned there.
#pragma once

#include "common/geometry.h"

namespace coopnav::planner::social {

struct VisibilityAngle {
  double phi = 0.0;
  double distance_m = 0.0;
  Vec2 d_phi_d_robot;  // d phi / d p_R; d phi / d p_H is its negative
  double d_phi_d_theta_h = 0.0;
  Vec2 d_dist_d_robot;  // d |p_R - p_H| / d p_R; d / d p_H is its negative
};

VisibilityAngle ComputeVisibilityAngle(const double* human_pose, Vec2 robot_position);

}  // namespace coopnav::planner::social
