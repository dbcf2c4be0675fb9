// Robot acceleration limits on the last pose pair, towards the wanted velocity at the goal.
//
//   v1 = v(p_{n-1}, p_n, dt_{n-1}), w1 = omega(p_{n-1}, p_n, dt_{n-1})   (band_kinematics.h)
//   a     = (v_goal - v1) / dt_{n-1},   alpha = (w_goal - w1) / dt_{n-1}
//   r = [ interval(a, -max_linear, max_linear, eps),
//         interval(alpha, -max_angular, max_angular, eps) ]
// Blocks: pose n-1, pose n (3 each), dt_{n-1} (1). The goal velocity (default: stop at the goal)
// is set with set_goal_velocity.
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class RobotGoalAccelerationTerm final : public SizedTerm<2, 3, 3, 1> {
 public:
  RobotGoalAccelerationTerm(double max_linear_mps2, double max_angular_radps2,
                            double penalty_epsilon);

  void set_goal_velocity(double forward_mps, double angular_radps) {
    goal_forward_mps_ = forward_mps;
    goal_angular_radps_ = angular_radps;
  }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "robot_acceleration"; }

 private:
  double max_linear_mps2_;
  double max_angular_radps2_;
  double epsilon_;
  double goal_forward_mps_ = 0.0;
  double goal_angular_radps_ = 0.0;
};

}  // namespace coopnav::planner
