#include "planner/terms/human_nominal_speed_term.h"

#include "planner/terms/band_kinematics.h"

namespace coopnav::planner {

bool HumanNominalSpeedTerm::Evaluate(const double* const* parameters, double* residuals,
                                     double** jacobians) const {
  const double* p1 = parameters[0];
  const double* p2 = parameters[1];
  const double dt = parameters[2][0];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  if (!ValidTimeStep(dt) || !FinitePose(p1) || !FinitePose(p2)) {
    residuals[0] = 0.0;
    return false;
  }
  const RateGradient v = EuclideanSpeed(p1, p2, dt);
  residuals[0] = v.value - nominal_speed_mps_;
  WriteRow(jacobians, 0, 0, 3, v.d_pose1);
  WriteRow(jacobians, 1, 0, 3, v.d_pose2);
  WriteRow(jacobians, 2, 0, 1, &v.d_dt);
  return true;
}

}  // namespace coopnav::planner
