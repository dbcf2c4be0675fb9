// Directional compatibility measures between a robot and a human, with gradients.
//
// C = p_H - p_R (robot to human), V = v_R - v_H.
//
// Paper eq. 7:  c_dir = (v_R . (p_H - p_R) + v_H . (p_R - p_H)) / |C|^2 = (V . C) / |C|^2,
// the closing speed divided by the distance [1/s]: large and positive when the two move straight
// towards each other (more so when fast and close), about zero when crossing at right angles,
// negative when diverging.
//
// CoHAN's relative-velocity measure (its later replacement of the directional term):
//   c_rel = (max(V . C, 0) + |v_R| + 1) / |C|.
// |v_R| is evaluated as the smooth norm sqrt(|v_R|^2 + delta^2) - delta (delta = 0.01 m/s, an
// error below 0.01) so its gradient exists at a standing robot, where the band starts.
//
// |C| is floored at kMinCentreDistanceM (social_constants.h) (gradient w.r.t. C zero below it): the
// measures stay finite when the centres coincide.
#pragma once

#include <cmath>

#include "common/geometry.h"
#include "planner/social/social_constants.h"

namespace coopnav::planner::social {

// The smooth speed sqrt(|v|^2 + delta^2) - delta (delta = kSmoothSpeedDeltaMps) and its gradient
// v / sqrt(|v|^2 + delta^2) w.r.t. v: differentiable at a standing agent.
inline double SmoothSpeed(Vec2 v, Vec2* d_v) {
  const double smooth_norm =
      std::sqrt(v.SquaredNorm() + kSmoothSpeedDeltaMps * kSmoothSpeedDeltaMps);
  *d_v = (1.0 / smooth_norm) * v;
  return smooth_norm - kSmoothSpeedDeltaMps;
}

struct DirectionalMeasure {
  double value = 0.0;
  Vec2 d_c;  // d value / d C
  Vec2 d_v;  // d value / d V
};
DirectionalMeasure ComputeDirectionalMeasure(Vec2 c, Vec2 v);

struct RelativeVelocityMeasure {
  double value = 0.0;
  Vec2 d_c;        // d value / d C
  Vec2 d_v_robot;  // d value / d v_R (V = v_R - v_H expanded)
  Vec2 d_v_human;  // d value / d v_H
};
RelativeVelocityMeasure ComputeRelativeVelocityMeasure(Vec2 c, Vec2 v_robot, Vec2 v_human);

}  // namespace coopnav::planner::social
