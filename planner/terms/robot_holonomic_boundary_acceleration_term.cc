#include "planner/terms/robot_holonomic_boundary_acceleration_term.h"

#include "planner/terms/band_kinematics.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

RobotHolonomicBoundaryAccelerationTerm::RobotHolonomicBoundaryAccelerationTerm(
    Boundary boundary, double max_linear_mps2, double max_angular_radps2, double penalty_epsilon)
    : boundary_(boundary),
      max_linear_mps2_(max_linear_mps2),
      max_angular_radps2_(max_angular_radps2),
      epsilon_(penalty_epsilon) {}

bool RobotHolonomicBoundaryAccelerationTerm::Evaluate(const double* const* parameters,
                                                      double* residuals, double** jacobians) const {
  const double* p0 = parameters[0];
  const double* p1 = parameters[1];
  const double dt = parameters[2][0];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  if (!ValidTimeStep(dt) || !FinitePose(p0) || !FinitePose(p1)) {
    residuals[0] = residuals[1] = residuals[2] = 0.0;
    return false;
  }
  const RateGradient rates[3] = {SignedProjectedSpeed(p0, p1, dt), LateralSpeed(p0, p1, dt),
                                 AngularSpeed(p0, p1, dt)};
  const double reference[3] = {reference_.vx, reference_.vy, reference_.omega};
  const double limit[3] = {max_linear_mps2_, max_linear_mps2_, max_angular_radps2_};
  // start: a = (r - ref) / dt; goal: a = (ref - r) / dt = sign (r - ref) / dt with sign = -1.
  const double sign = boundary_ == Boundary::kStart ? 1.0 : -1.0;
  for (int row = 0; row < 3; ++row) {
    const RateGradient& r = rates[row];
    const double a = sign * (r.value - reference[row]) / dt;
    double d = 0.0;
    residuals[row] = PenaltyInterval(a, -limit[row], limit[row], epsilon_, &d);
    const double k = sign * d / dt;
    WriteScaledRow(jacobians, 0, row, 3, r.d_pose1, k);
    WriteScaledRow(jacobians, 1, row, 3, r.d_pose2, k);
    const double d_dt = k * r.d_dt - d * a / dt;
    WriteRow(jacobians, 2, row, 1, &d_dt);
  }
  return true;
}

}  // namespace coopnav::planner
