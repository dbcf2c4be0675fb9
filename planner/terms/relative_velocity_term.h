// Relative-velocity term (CoHAN's later replacement of the directional term), robot and human at
// the same time i; an option, off by default.
//
//   c_rel = (max((v_R - v_H) . (p_H - p_R), 0) + |v_R| + 1) / |p_H - p_R|
//   r = above(c_rel, threshold, eps)
// (social/directional.h: smooth |v_R|, floored distance). Velocities from poses i, i+1 and the
// dts. Blocks: robot pose i, robot pose i+1 (3 each), dt_r (1), human pose i, human pose i+1 (3
// each), dt_h (1).
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class RelativeVelocityTerm final : public SizedTerm<1, 3, 3, 1, 3, 3, 1> {
 public:
  RelativeVelocityTerm(double threshold, double penalty_epsilon)
      : threshold_(threshold), epsilon_(penalty_epsilon) {}

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "relative_velocity"; }

 private:
  double threshold_;
  double epsilon_;
};

}  // namespace coopnav::planner
