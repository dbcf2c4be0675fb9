#include "planner/terms/human_robot_safety_term.h"

#include "planner/terms/band_kinematics.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

HumanRobotSafetyTerm::HumanRobotSafetyTerm(const social::RobotFootprint* footprint,
                                           double human_radius_m, double min_distance_m,
                                           double penalty_epsilon)
    : footprint_(footprint),
      human_radius_m_(human_radius_m),
      min_distance_m_(min_distance_m),
      epsilon_(penalty_epsilon) {}

bool HumanRobotSafetyTerm::Evaluate(const double* const* parameters, double* residuals,
                                    double** jacobians) const {
  const double* robot = parameters[0];
  const double* human = parameters[1];
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  if (!FinitePose(robot) || !FinitePose(human)) {
    residuals[0] = 0.0;
    return false;
  }
  double d_robot[3];
  double d_point[2];
  const double d =
      footprint_->SignedDistance(robot, {human[0], human[1]}, d_robot, d_point) - human_radius_m_;
  double k = 0.0;
  residuals[0] = PenaltyBelow(d, min_distance_m_, epsilon_, &k);
  const double d_human[3] = {d_point[0], d_point[1], 0.0};
  WriteScaledRow(jacobians, 0, 0, 3, d_robot, k);
  WriteScaledRow(jacobians, 1, 0, 3, d_human, k);
  return true;
}

}  // namespace coopnav::planner
