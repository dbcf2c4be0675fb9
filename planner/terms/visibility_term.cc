#include "planner/terms/visibility_term.h"

#include <cmath>

#include "planner/social/visibility.h"
#include "planner/terms/band_kinematics.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

bool VisibilityTerm::Evaluate(const double* const* parameters, double* residuals,
                              double** jacobians) const {
  const double* robot = parameters[0];
  const double* human = parameters[1];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  residuals[0] = 0.0;
  if (!FinitePose(robot) || !FinitePose(human)) return false;
  const social::VisibilityAngle a = social::ComputeVisibilityAngle(human, {robot[0], robot[1]});
  const double fade = 1.0 - a.distance_m / range_m_;
  if (!(fade > 0.0)) return true;
  double k = 0.0;
  const double abs_phi = std::abs(a.phi);
  const double angle_cost = PenaltyAbove(abs_phi, half_fov_rad_, epsilon_, &k);
  if (k == 0.0) return true;
  residuals[0] = angle_cost * fade;
  const double sign = a.phi >= 0.0 ? 1.0 : -1.0;
  // d r = fade * k * sign * d phi + angle_cost * d fade, d fade = -d distance / range.
  const double kp = fade * k * sign;
  const double kd = -angle_cost / range_m_;
  const double g_robot[3] = {kp * a.d_phi_d_robot.x + kd * a.d_dist_d_robot.x,
                             kp * a.d_phi_d_robot.y + kd * a.d_dist_d_robot.y, 0.0};
  const double g_human[3] = {-g_robot[0], -g_robot[1], kp * a.d_phi_d_theta_h};
  WriteRow(jacobians, 0, 0, 3, g_robot);
  WriteRow(jacobians, 1, 0, 3, g_human);
  return true;
}

}  // namespace coopnav::planner
