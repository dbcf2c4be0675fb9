// Human velocity limits between human band poses i and i+1.
//
//   v     = |p_{i+1} - p_i| / dt          (direction-agnostic: people side-step)
//   omega = normalize(theta_{i+1} - theta_i) / dt
//   r = [ above(v, max_speed, eps), interval(omega, -max_angular, max_angular, eps) ]
// Blocks: pose i, pose i+1 (3 each), dt_i (1). Returns false if dt <= 0. The nominal walking pace
// is a separate term (HumanNominalSpeedTerm) with its own weight.
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class HumanVelocityTerm final : public SizedTerm<2, 3, 3, 1> {
 public:
  HumanVelocityTerm(double max_speed_mps, double max_angular_radps, double penalty_epsilon);

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "human_velocity"; }

 private:
  double max_speed_mps_;
  double max_angular_radps_;
  double epsilon_;
};

}  // namespace coopnav::planner
