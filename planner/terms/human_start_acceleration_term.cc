#include "planner/terms/human_start_acceleration_term.h"

#include "planner/terms/band_kinematics.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

HumanStartAccelerationTerm::HumanStartAccelerationTerm(double max_linear_mps2,
                                                       double max_angular_radps2,
                                                       double penalty_epsilon)
    : max_linear_mps2_(max_linear_mps2),
      max_angular_radps2_(max_angular_radps2),
      epsilon_(penalty_epsilon) {}

bool HumanStartAccelerationTerm::Evaluate(const double* const* parameters, double* residuals,
                                          double** jacobians) const {
  const double* p0 = parameters[0];
  const double* p1 = parameters[1];
  const double dt = parameters[2][0];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  if (!ValidTimeStep(dt) || !FinitePose(p0) || !FinitePose(p1)) {
    residuals[0] = residuals[1] = 0.0;
    return false;
  }
  const RateGradient rates[2] = {EuclideanSpeed(p0, p1, dt), AngularSpeed(p0, p1, dt)};
  const double start[2] = {start_forward_mps_, start_angular_radps_};
  const double limit[2] = {max_linear_mps2_, max_angular_radps2_};
  for (int row = 0; row < 2; ++row) {
    const RateGradient& r = rates[row];
    const double a = (r.value - start[row]) / dt;
    double d = 0.0;
    residuals[row] = PenaltyInterval(a, -limit[row], limit[row], epsilon_, &d);
    const double k = d / dt;
    WriteScaledRow(jacobians, 0, row, 3, r.d_pose1, k);
    WriteScaledRow(jacobians, 1, row, 3, r.d_pose2, k);
    const double d_dt = k * r.d_dt - d * a / dt;
    WriteRow(jacobians, 2, row, 1, &d_dt);
  }
  return true;
}

}  // namespace coopnav::planner
