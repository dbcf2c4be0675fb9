#include "planner/terms/human_velocity_term.h"

#include "planner/terms/band_kinematics.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

HumanVelocityTerm::HumanVelocityTerm(double max_speed_mps, double max_angular_radps,
                                     double penalty_epsilon)
    : max_speed_mps_(max_speed_mps),
      max_angular_radps_(max_angular_radps),
      epsilon_(penalty_epsilon) {}

bool HumanVelocityTerm::Evaluate(const double* const* parameters, double* residuals,
                                 double** jacobians) const {
  const double* p1 = parameters[0];
  const double* p2 = parameters[1];
  const double dt = parameters[2][0];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  if (!ValidTimeStep(dt) || !FinitePose(p1) || !FinitePose(p2)) {
    residuals[0] = residuals[1] = 0.0;
    return false;
  }
  const RateGradient v = EuclideanSpeed(p1, p2, dt);
  const RateGradient w = AngularSpeed(p1, p2, dt);
  double dv = 0.0;
  double dw = 0.0;
  residuals[0] = PenaltyAbove(v.value, max_speed_mps_, epsilon_, &dv);
  residuals[1] = PenaltyInterval(w.value, -max_angular_radps_, max_angular_radps_, epsilon_, &dw);
  WriteScaledRow(jacobians, 0, 0, 3, v.d_pose1, dv);
  WriteScaledRow(jacobians, 1, 0, 3, v.d_pose2, dv);
  WriteScaledRow(jacobians, 2, 0, 1, &v.d_dt, dv);
  WriteScaledRow(jacobians, 0, 1, 3, w.d_pose1, dw);
  WriteScaledRow(jacobians, 1, 1, 3, w.d_pose2, dw);
  WriteScaledRow(jacobians, 2, 1, 1, &w.d_dt, dw);
  return true;
}

}  // namespace coopnav::planner
