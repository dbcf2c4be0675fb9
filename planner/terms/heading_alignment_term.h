// Heading alignment for an omnidirectional base between band poses i and i+1: a preference (not
// a constraint) for driving along the heading, so that the robot faces where it goes instead of
// drifting crabwise (nothing else ties a holonomic band's headings to its motion).
//
//   theta_m = theta_i + normalize(theta_{i+1} - theta_i) / 2
//   r = -dx sin theta_m + dy cos theta_m      (lateral displacement in the mean-heading frame)
//   (dx, dy) = p_{i+1} - p_i.
// Zero for motion along (or against: forward_drive handles the preference) the mean heading;
// a small weight leaves sideways steps possible when the social or obstacle terms want them.
// Blocks: pose i, pose i+1 (3 each).
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class HeadingAlignmentTerm final : public SizedTerm<1, 3, 3> {
 public:
  HeadingAlignmentTerm() = default;

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "heading_alignment"; }
};

}  // namespace coopnav::planner
