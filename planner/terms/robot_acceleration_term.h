// Robot acceleration limits (differential drive) over band poses i, i+1, i+2.
//
//   v1 = v(p_i, p_{i+1}, dt_i), v2 = v(p_{i+1}, p_{i+2}, dt_{i+1})   signed forward speeds
//   w1, w2 likewise for the angular speed                          (band_kinematics.h)
//   a     = 2 (v2 - v1) / (dt_i + dt_{i+1})
//   alpha = 2 (w2 - w1) / (dt_i + dt_{i+1})
//   r = [ interval(a, -max_linear, max_linear, eps),
//         interval(alpha, -max_angular, max_angular, eps) ]
// Blocks: pose i, pose i+1, pose i+2 (3 each), dt_i, dt_{i+1} (1 each). Returns false if a dt is
// not positive. The first and last pose pairs use RobotStartAccelerationTerm and
// RobotGoalAccelerationTerm.
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class RobotAccelerationTerm final : public SizedTerm<2, 3, 3, 3, 1, 1> {
 public:
  RobotAccelerationTerm(double max_linear_mps2, double max_angular_radps2, double penalty_epsilon);

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "robot_acceleration"; }

 private:
  double max_linear_mps2_;
  double max_angular_radps2_;
  double epsilon_;
};

}  // namespace coopnav::planner
