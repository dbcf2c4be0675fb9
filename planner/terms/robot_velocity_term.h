// Robot velocity limits for a differential-drive base, between band poses i and i+1.
//
//   v     = (dx cos theta_m + dy sin theta_m) / dt      signed forward speed, theta_m the mean
//                                                        heading (band_kinematics.h says why)
//   omega = normalize(theta_{i+1} - theta_i) / dt
//   r = [ interval(v, -max_backward, max_forward, eps),
//         interval(omega, -max_angular, max_angular, eps) ]
// Blocks: pose i (3), pose i+1 (3), dt_i (1). Returns false if dt <= 0 (residual then zero).
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class RobotVelocityTerm final : public SizedTerm<2, 3, 3, 1> {
 public:
  RobotVelocityTerm(double max_forward_mps, double max_backward_mps, double max_angular_radps,
                    double penalty_epsilon);

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "robot_velocity"; }

 private:
  double max_forward_mps_;
  double max_backward_mps_;
  double max_angular_radps_;
  double epsilon_;
};

}  // namespace coopnav::planner
