// Forward-drive preference for a differential-drive base between band poses i and i+1:
// penalises displacement against the heading of pose i (unwanted backward motion is one of the
// upstream planner's most frequent complaints).
//
//   s = dx cos theta_i + dy sin theta_i,   r = below(s, 0, eps)   (eps = 0 in the references)
// Blocks: pose i, pose i+1 (3 each).
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class ForwardDriveTerm final : public SizedTerm<1, 3, 3> {
 public:
  explicit ForwardDriveTerm(double penalty_epsilon) : epsilon_(penalty_epsilon) {}

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "forward_drive"; }

 private:
  double epsilon_;
};

}  // namespace coopnav::planner
