#include "planner/terms/human_acceleration_term.h"

#include "planner/terms/band_kinematics.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

HumanAccelerationTerm::HumanAccelerationTerm(double max_linear_mps2, double max_angular_radps2,
                                             double penalty_epsilon)
    : max_linear_mps2_(max_linear_mps2),
      max_angular_radps2_(max_angular_radps2),
      epsilon_(penalty_epsilon) {}

bool HumanAccelerationTerm::Evaluate(const double* const* parameters, double* residuals,
                                     double** jacobians) const {
  const double* p0 = parameters[0];
  const double* p1 = parameters[1];
  const double* p2 = parameters[2];
  const double dt1 = parameters[3][0];
  const double dt2 = parameters[4][0];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  if (!ValidTimeStep(dt1) || !ValidTimeStep(dt2) || !FinitePose(p0) || !FinitePose(p1) ||
      !FinitePose(p2)) {
    residuals[0] = residuals[1] = 0.0;
    return false;
  }
  const AccelerationGradient acc[2] = {
      AccelerationFromRates(EuclideanSpeed(p0, p1, dt1), EuclideanSpeed(p1, p2, dt2), dt1, dt2),
      AccelerationFromRates(AngularSpeed(p0, p1, dt1), AngularSpeed(p1, p2, dt2), dt1, dt2)};
  const double limit[2] = {max_linear_mps2_, max_angular_radps2_};
  for (int row = 0; row < 2; ++row) {
    double d = 0.0;
    residuals[row] = PenaltyInterval(acc[row].value, -limit[row], limit[row], epsilon_, &d);
    for (int b = 0; b < 3; ++b) WriteScaledRow(jacobians, b, row, 3, acc[row].d_pose[b], d);
    WriteScaledRow(jacobians, 3, row, 1, &acc[row].d_dt[0], d);
    WriteScaledRow(jacobians, 4, row, 1, &acc[row].d_dt[1], d);
  }
  return true;
}

}  // namespace coopnav::planner
