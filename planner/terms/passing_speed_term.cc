#include "planner/terms/passing_speed_term.h"

#include <cassert>
#include <cmath>

#include "planner/terms/pair_motion.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {
namespace {
constexpr double kSpeedDelta = 0.01;  // m/s: smooth |v_R| (differentiable at standstill)
constexpr double kMinCentreM = 1e-9;  // coincident centres: no direction to move apart
}  // namespace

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
  const double smooth_norm = std::sqrt(m.v_robot.SquaredNorm() + kSpeedDelta * kSpeedDelta);
  const double speed = smooth_norm - kSpeedDelta;
  double k = 0.0;
  residuals[0] = PenaltyAbove(speed, allow, epsilon_, &k);
  if (k == 0.0) return true;
  // r = speed - allow + eps: d r / d v_R = v_R / smooth_norm, d r / d C = -d_allow C / |C|.
  const Vec2 d_v_robot = (k / smooth_norm) * m.v_robot;
  const Vec2 d_c = centre > kMinCentreM ? (-k * d_allow / centre) * m.c : Vec2{0.0, 0.0};
  WritePairMotionRow(m, d_c, d_v_robot, Vec2{0.0, 0.0}, jacobians, 0);
  return true;
}

}  // namespace coopnav::planner
