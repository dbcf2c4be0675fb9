// Time to collision between two moving discs (paper §3.2, eq. 5), closed form, with gradients.
//
// C = p_H - p_R (centre offset), V = v_R - v_H (relative velocity of the robot seen from the
// human), R = r_R + r_H. The discs touch when |C - V t| = R:
//   |C|^2 <= R^2                                 -> overlapping, ttc = 0
//   u = C.V > 0 and f = u^2 - |V|^2 (|C|^2 - R^2) > 0
//                                                -> ttc = (u - sqrt f) / |V|^2
//                                                     = (|C|^2 - R^2) / (u + sqrt f)
//   otherwise                                    -> no collision ahead (ttc = infinity)
// The second, rationalised form is used: it has no cancellation and no division by |V|^2 when
// the relative speed is small.
//
// Near grazing (f -> 0+, the closest approach of the centres tends to R) ttc stays finite but
// its gradient grows like 1/sqrt(f), and beyond it the collision vanishes. `graze` reports
//   h = f / (|V|^2 R^2) = (R^2 - m^2) / R^2 in (0, 1],  m = closest approach of the centres,
// with its gradient, so a term can taper its cost to zero as h -> 0 and stay continuous.
#pragma once

#include "common/geometry.h"

namespace coopnav::planner::social {

struct TimeToCollision {
  enum class Kind { kNone, kOverlapping, kAhead };
  Kind kind = Kind::kNone;
  double ttc_s = 0.0;  // valid for kAhead (0 for kOverlapping)
  Vec2 d_ttc_d_c;      // gradient of ttc w.r.t. C (kAhead only)
  Vec2 d_ttc_d_v;      // gradient of ttc w.r.t. V (kAhead only)
  double graze = 1.0;  // h above (kAhead only)
  Vec2 d_graze_d_c;
  Vec2 d_graze_d_v;
};

TimeToCollision ComputeTimeToCollision(Vec2 c, Vec2 v, double radius_sum_m);

}  // namespace coopnav::planner::social
