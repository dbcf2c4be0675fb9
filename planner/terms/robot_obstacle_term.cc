#include "planner/terms/robot_obstacle_term.h"

#include <cmath>

#include "planner/terms/band_kinematics.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

RobotObstacleTerm::RobotObstacleTerm(const social::RobotFootprint* footprint, double min_distance_m,
                                     double shape_s, double penalty_epsilon)
    : footprint_(footprint),
      min_distance_m_(min_distance_m),
      shape_s_(shape_s),
      epsilon_(penalty_epsilon) {}

bool RobotObstacleTerm::Evaluate(const double* const* parameters, double* residuals,
                                 double** jacobians) const {
  const double* pose = parameters[0];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  if (!FinitePose(pose)) {
    residuals[0] = 0.0;
    return false;
  }
  double d_pose[3];
  double d = footprint_->SignedDistance(pose, obstacle_, d_pose, nullptr);
  if (behind_) {
    const double dx = pose[0] - obstacle_.x;
    const double dy = pose[1] - obstacle_.y;
    const double n = std::sqrt(dx * dx + dy * dy);
    d -= 2.0 * n;
    if (n > 1e-12) {
      d_pose[0] -= 2.0 * dx / n;
      d_pose[1] -= 2.0 * dy / n;
    }
  }
  double k = 0.0;
  residuals[0] = PenaltyObstacle(d, min_distance_m_, epsilon_, shape_s_, &k);
  WriteScaledRow(jacobians, 0, 0, 3, d_pose, k);
  return true;
}

}  // namespace coopnav::planner
