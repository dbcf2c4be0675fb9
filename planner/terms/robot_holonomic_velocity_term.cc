#include "planner/terms/robot_holonomic_velocity_term.h"

#include "planner/terms/band_kinematics.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

RobotHolonomicVelocityTerm::RobotHolonomicVelocityTerm(double max_forward_mps,
                                                       double max_backward_mps,
                                                       double max_lateral_mps,
                                                       double max_angular_radps,
                                                       double penalty_epsilon)
    : max_forward_mps_(max_forward_mps),
      max_backward_mps_(max_backward_mps),
      max_lateral_mps_(max_lateral_mps),
      max_angular_radps_(max_angular_radps),
      epsilon_(penalty_epsilon) {}

bool RobotHolonomicVelocityTerm::Evaluate(const double* const* parameters, double* residuals,
                                          double** jacobians) const {
  const double* p1 = parameters[0];
  const double* p2 = parameters[1];
  const double dt = parameters[2][0];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  if (!ValidTimeStep(dt) || !FinitePose(p1) || !FinitePose(p2)) {
    residuals[0] = residuals[1] = residuals[2] = 0.0;
    return false;
  }
  const RateGradient rates[3] = {SignedProjectedSpeed(p1, p2, dt), LateralSpeed(p1, p2, dt),
                                 AngularSpeed(p1, p2, dt)};
  const double lo[3] = {-max_backward_mps_, -max_lateral_mps_, -max_angular_radps_};
  const double hi[3] = {max_forward_mps_, max_lateral_mps_, max_angular_radps_};
  for (int row = 0; row < 3; ++row) {
    double d = 0.0;
    residuals[row] = PenaltyInterval(rates[row].value, lo[row], hi[row], epsilon_, &d);
    WriteScaledRow(jacobians, 0, row, 3, rates[row].d_pose1, d);
    WriteScaledRow(jacobians, 1, row, 3, rates[row].d_pose2, d);
    WriteScaledRow(jacobians, 2, row, 1, &rates[row].d_dt, d);
  }
  return true;
}

}  // namespace coopnav::planner
