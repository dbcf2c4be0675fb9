// Visibility (CoHAN's addition; an option, off by default): the robot should not move in close
// behind a human, outside the human's field of view. Robot pose and human pose at the same time.
//
//   phi = bearing of the robot from the human's heading (social/visibility.h), in (-pi, pi]
//   d   = |p_R - p_H|
//   r   = above(|phi|, fov / 2, eps) * max(0, 1 - d / range)
// The distance factor fades the cost out linearly to zero at `range` (a robot far behind a
// person does not startle them), so the term is continuous everywhere; |phi| has a ridge right
// behind the human (phi = +-pi), where the cost is largest.
// Blocks: robot pose (3), human pose (3).
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class VisibilityTerm final : public SizedTerm<1, 3, 3> {
 public:
  VisibilityTerm(double field_of_view_rad, double range_m, double penalty_epsilon)
      : half_fov_rad_(0.5 * field_of_view_rad), range_m_(range_m), epsilon_(penalty_epsilon) {}

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "visibility"; }

 private:
  double half_fov_rad_;
  double range_m_;
  double epsilon_;
};

}  // namespace coopnav::planner
