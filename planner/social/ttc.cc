#include "planner/social/ttc.h"

#include <cmath>

namespace coopnav::planner::social {

TimeToCollision ComputeTimeToCollision(Vec2 c, Vec2 v, double radius_sum_m) {
  TimeToCollision out;
  const double r_sq = radius_sum_m * radius_sum_m;
  const double c_sq = c.SquaredNorm();
  const double g = c_sq - r_sq;
  if (g <= 0.0) {
    out.kind = TimeToCollision::Kind::kOverlapping;
    return out;
  }
  const double u = c.Dot(v);
  const double w = v.SquaredNorm();
  const double f = u * u - w * g;
  if (!(u > 0.0) || !(f > 0.0)) return out;  // kNone
  out.kind = TimeToCollision::Kind::kAhead;
  const double sqrt_f = std::sqrt(f);
  const double denom = u + sqrt_f;
  out.ttc_s = g / denom;
  // df/dC = 2u V - 2w C ; df/dV = 2u C - 2g V
  const Vec2 df_dc = 2.0 * u * v - 2.0 * w * c;
  const Vec2 df_dv = 2.0 * u * c - 2.0 * g * v;
  // dD = du + df / (2 sqrt f); du/dC = V, du/dV = C
  const Vec2 dd_dc = v + (0.5 / sqrt_f) * df_dc;
  const Vec2 dd_dv = c + (0.5 / sqrt_f) * df_dv;
  // ttc = g / D: d ttc = dg / D - g / D^2 dD, dg/dC = 2C, dg/dV = 0
  out.d_ttc_d_c = (2.0 / denom) * c - (g / (denom * denom)) * dd_dc;
  out.d_ttc_d_v = (-g / (denom * denom)) * dd_dv;
  // h = f / (w R^2); u > 0 implies w > 0.
  const double scale = 1.0 / (w * r_sq);
  out.graze = f * scale;
  out.d_graze_d_c = scale * df_dc;
  out.d_graze_d_v = scale * (df_dv - (f / w) * (2.0 * v));
  return out;
}

}  // namespace coopnav::planner::social
