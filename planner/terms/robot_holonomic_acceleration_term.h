// Robot acceleration limits for a holonomic (omnidirectional) base over band poses i, i+1, i+2,
// with the velocities of RobotHolonomicVelocityTerm (robot frame at each pair's mean heading).
//
//   a_x   = 2 (vx2 - vx1) / (dt_i + dt_{i+1})       (forward)
//   a_y   = 2 (vy2 - vy1) / (dt_i + dt_{i+1})       (lateral)
//   alpha = 2 (w2 - w1) / (dt_i + dt_{i+1})
//   r = [ interval(a_x, -max_linear, max_linear, eps), interval(a_y, -max_linear, max_linear, eps),
//         interval(alpha, -max_angular, max_angular, eps) ]
// Each component is differenced in its own pair's frame, like the references' holonomic edges;
// the rotation of the frame between the two pairs is not counted as acceleration.
// Blocks: pose i, pose i+1, pose i+2 (3 each), dt_i, dt_{i+1} (1 each). Returns false if a dt is
// not positive. The first and last pairs use RobotHolonomicBoundaryAccelerationTerm.
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class RobotHolonomicAccelerationTerm final : public SizedTerm<3, 3, 3, 3, 1, 1> {
 public:
  RobotHolonomicAccelerationTerm(double max_linear_mps2, double max_angular_radps2,
                                 double penalty_epsilon);

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "robot_acceleration"; }

 private:
  double max_linear_mps2_;
  double max_angular_radps2_;
  double epsilon_;
};

}  // namespace coopnav::planner
