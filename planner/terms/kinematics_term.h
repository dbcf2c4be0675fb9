// Non-holonomic kinematics of a differential-drive base between band poses i and i+1: the two
// poses must lie on a common circular arc, i.e. the displacement is along the mean heading.
//
//   r = (cos theta_i + cos theta_{i+1}) dy - (sin theta_i + sin theta_{i+1}) dx,
//   (dx, dy) = p_{i+1} - p_i.
// The references use |r|; since the cost is weight * r^2 the signed form gives the same cost and
// stays differentiable at r = 0, where this term spends most of its time (weight ~1000).
// Blocks: pose i, pose i+1 (3 each).
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class KinematicsTerm final : public SizedTerm<1, 3, 3> {
 public:
  KinematicsTerm() = default;

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "kinematics"; }
};

}  // namespace coopnav::planner
