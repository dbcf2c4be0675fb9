#include "planner/social/directional.h"

#include <cmath>

namespace coopnav::planner::social {

DirectionalMeasure ComputeDirectionalMeasure(Vec2 c, Vec2 v) {
  DirectionalMeasure out;
  const double c_sq = c.SquaredNorm();
  const double min_sq = kMinCentreDistanceM * kMinCentreDistanceM;
  const double u = v.Dot(c);
  if (c_sq <= min_sq) {
    out.value = u / min_sq;
    out.d_c = (1.0 / min_sq) * v;
    out.d_v = (1.0 / min_sq) * c;
    return out;
  }
  out.value = u / c_sq;
  out.d_c = (1.0 / c_sq) * v - (2.0 * u / (c_sq * c_sq)) * c;
  out.d_v = (1.0 / c_sq) * c;
  return out;
}

RelativeVelocityMeasure ComputeRelativeVelocityMeasure(Vec2 c, Vec2 v_robot, Vec2 v_human) {
  RelativeVelocityMeasure out;
  const Vec2 v = v_robot - v_human;
  const double u = v.Dot(c);
  const double closing = u > 0.0 ? u : 0.0;
  Vec2 d_speed;
  const double speed = SmoothSpeed(v_robot, &d_speed);
  const double numer = closing + speed + 1.0;
  const double dist_raw = c.Norm();
  const bool floored = dist_raw <= kMinCentreDistanceM;
  const double dist = floored ? kMinCentreDistanceM : dist_raw;
  out.value = numer / dist;
  // d numer: closing -> (c w.r.t. V, v w.r.t. C) when u > 0; speed -> v_R.
  const Vec2 d_closing_d_v = u > 0.0 ? c : Vec2{};
  const Vec2 d_closing_d_c = u > 0.0 ? v : Vec2{};
  out.d_v_robot = (1.0 / dist) * (d_closing_d_v + d_speed);
  out.d_v_human = (-1.0 / dist) * d_closing_d_v;
  out.d_c = (1.0 / dist) * d_closing_d_c;
  if (!floored) out.d_c = out.d_c - (numer / (dist * dist * dist)) * c;
  return out;
}

}  // namespace coopnav::planner::social
