// Directional compatibility (paper eqs. 6-7) between a robot and a human at the same time i.
//
//   c_dir = (v_R . (p_H - p_R) + v_H . (p_R - p_H)) / |C|^2 = (V . C) / |C|^2     (eq. 7)
// (social/directional.h; velocities from poses i, i+1 and the dts, as in the ttc term), and
//   r = above(c_dir, threshold, eps) = c_dir - (threshold - eps)  if c_dir > threshold - eps,
//                                      0                          otherwise.
//
// NOTE on the sign. The paper's text says this term "penalizes motions where human and robot are
// moving straight towards each other", more so at high relative speed and small distance. The
// printed eq. 6, (threshold + eps) - c_dir if c_dir < threshold + eps, bounds c_dir from *below*
// (and the original code has the same sign): it costs nothing for a fast head-on approach and
// most for diverging motion, the opposite of the intent. We implement the intent, bounding c_dir
// from above; the test DirectionalTerm.HeadOnCostsMoreThanCrossingMoreThanDiverging shows it.
// Blocks: robot pose i, robot pose i+1 (3 each), dt_r (1), human pose i, human pose i+1 (3 each),
// dt_h (1).
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class DirectionalTerm final : public SizedTerm<1, 3, 3, 1, 3, 3, 1> {
 public:
  DirectionalTerm(double threshold_per_s, double penalty_epsilon)
      : threshold_per_s_(threshold_per_s), epsilon_(penalty_epsilon) {}

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "directional"; }

 private:
  double threshold_per_s_;
  double epsilon_;
};

}  // namespace coopnav::planner
