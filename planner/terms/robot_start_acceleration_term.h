// Robot acceleration limits on the first pose pair, against the measured start velocity.
//
//   v1 = v(p_0, p_1, dt_0), w1 = omega(p_0, p_1, dt_0)      (band_kinematics.h)
//   a     = (v1 - v_start) / dt_0,   alpha = (w1 - w_start) / dt_0
//   r = [ interval(a, -max_linear, max_linear, eps),
//         interval(alpha, -max_angular, max_angular, eps) ]
// Blocks: pose 0, pose 1 (3 each), dt_0 (1). v_start, w_start are the odometry's forward and
// angular speed, set each cycle with set_start_velocity (default: at rest).
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class RobotStartAccelerationTerm final : public SizedTerm<2, 3, 3, 1> {
 public:
  RobotStartAccelerationTerm(double max_linear_mps2, double max_angular_radps2,
                             double penalty_epsilon);

  void set_start_velocity(double forward_mps, double angular_radps) {
    start_forward_mps_ = forward_mps;
    start_angular_radps_ = angular_radps;
  }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "robot_acceleration"; }

 private:
  double max_linear_mps2_;
  double max_angular_radps2_;
  double epsilon_;
  double start_forward_mps_ = 0.0;
  double start_angular_radps_ = 0.0;
};

}  // namespace coopnav::planner
