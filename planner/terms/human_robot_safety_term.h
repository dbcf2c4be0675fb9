// Human-robot safety (paper eq. 4) between the robot pose and a human pose at the same time.
//
//   d = signed surface distance between the robot footprint (circle or polygon) and the human
//       disc = footprint.SignedDistance(robot pose, human centre) - r_H
//   r = below(d, d_s, eps) = (d_s + eps) - d  if d < d_s + eps, else 0
// d is negative when they overlap, so the gradient keeps pushing them apart. Blocks: robot pose
// (3), human pose (3). The human radius can be changed per cycle (set_human_radius).
#pragma once

#include "planner/social/footprint.h"
#include "planner/solver/term.h"

namespace coopnav::planner {

class HumanRobotSafetyTerm final : public SizedTerm<1, 3, 3> {
 public:
  // `footprint` must outlive the term (it is shared by every term of the robot).
  HumanRobotSafetyTerm(const social::RobotFootprint* footprint, double human_radius_m,
                       double min_distance_m, double penalty_epsilon);

  void set_human_radius(double human_radius_m) { human_radius_m_ = human_radius_m; }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "human_robot_safety"; }

 private:
  const social::RobotFootprint* footprint_;
  double human_radius_m_;
  double min_distance_m_;
  double epsilon_;
};

}  // namespace coopnav::planner
