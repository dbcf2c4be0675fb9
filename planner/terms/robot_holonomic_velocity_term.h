// Robot velocity limits for a holonomic (omnidirectional) base, between band poses i and i+1.
// Velocities are in the robot frame at the mean heading theta_m = theta_i + normalize(dtheta)/2:
//   vx    = ( dx cos theta_m + dy sin theta_m) / dt     forward
//   vy    = (-dx sin theta_m + dy cos theta_m) / dt     left
//   omega = normalize(theta_{i+1} - theta_i) / dt
//   r = [ interval(vx, -max_backward, max_forward, eps),
//         interval(vy, -max_lateral, max_lateral, eps),
//         interval(omega, -max_angular, max_angular, eps) ]
// Blocks: pose i (3), pose i+1 (3), dt_i (1). Returns false if dt <= 0 (residual then zero).
// Used instead of RobotVelocityTerm (and without the kinematics/forward-drive terms) for
// omnidirectional robots such as the PR2 or Pepper.
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class RobotHolonomicVelocityTerm final : public SizedTerm<3, 3, 3, 1> {
 public:
  RobotHolonomicVelocityTerm(double max_forward_mps, double max_backward_mps,
                             double max_lateral_mps, double max_angular_radps,
                             double penalty_epsilon);

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "robot_velocity"; }

 private:
  double max_forward_mps_;
  double max_backward_mps_;
  double max_lateral_mps_;
  double max_angular_radps_;
  double epsilon_;
};

}  // namespace coopnav::planner
