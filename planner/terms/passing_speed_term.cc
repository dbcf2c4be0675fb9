#include "planner/terms/passing_speed_term.h"

#include <cassert>
#include <cmath>

#include "planner/social/directional.h"
#include "planner/terms/pair_motion.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

PassingSpeedTerm::PassingSpeedTerm(double robot_radius_m, double human_radius_m,
                                   double near_distance_m, double far_distance_m,
                                   double near_speed_mps, double far_speed_mps,
                                   double penalty_epsilon)
    : reach_m_(robot_radius_m + human_radius_m),
      near_distance_m_(near_distance_m),
      far_distance_m_(far_distance_m),
      near_speed_mps_(near_speed_mps),
      far_speed_mps_(far_speed_mps),
      epsilon_(penalty_epsilon) {
  assert(near_distance_m >= 0.0 && far_distance_m > near_distance_m);
  assert(near_speed_mps >= 0.0 && far_speed_mps >= near_speed_mps);
}

double PassingSpeedTerm::AllowedSpeed(double surface_distance_m, double* derivative) const {
  const double span = far_distance_m_ - near_distance_m_;
  double ds = 0.0;
  const double s = Smoothstep((surface_distance_m - near_distance_m_) / span, &ds);
  *derivative = (far_speed_mps_ - near_speed_mps_) * ds / span;
  return near_speed_mps_ + (far_speed_mps_ - near_speed_mps_) * s;
}

bool PassingSpeedTerm::Evaluate(const double* const* parameters, double* residuals,
                                double** jacobians) const {
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  residuals[0] = 0.0;
  PairMotion m;
  if (!ReadPairMotion(parameters, &m)) return false;
  const double centre = m.c.Norm();
  double d_allow = 0.0;
  const double allow = AllowedSpeed(centre - reach_m_, &d_allow);
  Vec2 d_speed;
  const double speed = social::SmoothSpeed(m.v_robot, &d_speed);
  double k = 0.0;
  residuals[0] = PenaltyAbove(speed, allow, epsilon_, &k);
  if (k == 0.0) return true;
  // r = speed - allow + eps: d r / d v_R = d speed / d v_R, d r / d C = -d_allow C / |C| (zero
  // for coincident centres, social_constants.h; the ramp is flat there anyway).
  const Vec2 d_c =
      centre > social::kMinCentreDistanceM ? (-k * d_allow / centre) * m.c : Vec2{0.0, 0.0};
  WritePairMotionRow(m, d_c, k * d_speed, Vec2{0.0, 0.0}, jacobians, 0);
  return true;
}

}  // namespace coopnav::planner
