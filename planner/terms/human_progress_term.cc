#include "planner/terms/human_progress_term.h"

#include "planner/terms/band_kinematics.h"

namespace coopnav::planner {

bool HumanProgressTerm::Evaluate(const double* const* parameters, double* residuals,
                                 double** jacobians) const {
  const double* p1 = parameters[0];
  const double* p2 = parameters[1];
  const double dt = parameters[2][0];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  residuals[0] = 0.0;
  if (!ValidTimeStep(dt) || !FinitePose(p1) || !FinitePose(p2)) return false;
  const double ux = direction_.x;
  const double uy = direction_.y;
  const double s = ((p2[0] - p1[0]) * ux + (p2[1] - p1[1]) * uy) / dt;
  const double r = -s - max_backward_mps_;
  if (r <= 0.0) return true;
  residuals[0] = r;
  // dr = -ds: ds/dp1 = -u / dt, ds/dp2 = u / dt, ds/ddt = -s / dt.
  const double d_pose1[3] = {ux / dt, uy / dt, 0.0};
  const double d_pose2[3] = {-ux / dt, -uy / dt, 0.0};
  const double d_dt = s / dt;
  WriteRow(jacobians, 0, 0, 3, d_pose1);
  WriteRow(jacobians, 1, 0, 3, d_pose2);
  WriteRow(jacobians, 2, 0, 1, &d_dt);
  return true;
}

}  // namespace coopnav::planner
