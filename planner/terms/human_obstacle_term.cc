#include "planner/terms/human_obstacle_term.h"

#include <cmath>

#include "planner/terms/band_kinematics.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

HumanObstacleTerm::HumanObstacleTerm(double human_radius_m, double min_distance_m, double shape_s,
                                     double penalty_epsilon)
    : human_radius_m_(human_radius_m),
      min_distance_m_(min_distance_m),
      shape_s_(shape_s),
      epsilon_(penalty_epsilon) {}

bool HumanObstacleTerm::Evaluate(const double* const* parameters, double* residuals,
                                 double** jacobians) const {
  const double* pose = parameters[0];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  if (!FinitePose(pose)) {
    residuals[0] = 0.0;
    return false;
  }
  const double dx = pose[0] - obstacle_.x;
  const double dy = pose[1] - obstacle_.y;
  const double n = std::sqrt(dx * dx + dy * dy);
  double k = 0.0;
  const double sign = behind_ ? -1.0 : 1.0;
  residuals[0] =
      PenaltyObstacle(sign * n - human_radius_m_, min_distance_m_, epsilon_, shape_s_, &k);
  if (n > 1e-12) {
    const double g[3] = {sign * k * dx / n, sign * k * dy / n, 0.0};
    WriteRow(jacobians, 0, 0, 3, g);
  }
  return true;
}

}  // namespace coopnav::planner
