// Robot acceleration limits for a holonomic base on the first pose pair (against the measured
// start velocity) or the last one (towards the goal velocity).
//
//   (vx1, vy1, w1) = velocities of the pair (RobotHolonomicVelocityTerm, robot frame)
//   start:  a = (v1 - v_start) / dt        goal:  a = (v_goal - v1) / dt     (each component)
//   r = [ interval(a_x, +-max_linear, eps), interval(a_y, +-max_linear, eps),
//         interval(alpha, +-max_angular, eps) ]
// Blocks: pose j, pose j+1 (3 each), dt_j (1). The reference velocity (robot frame: forward,
// left, angular; default at rest) is set per cycle with set_reference_velocity.
#pragma once

#include "common/geometry.h"
#include "planner/solver/term.h"

namespace coopnav::planner {

class RobotHolonomicBoundaryAccelerationTerm final : public SizedTerm<3, 3, 3, 1> {
 public:
  enum class Boundary { kStart, kGoal };

  RobotHolonomicBoundaryAccelerationTerm(Boundary boundary, double max_linear_mps2,
                                         double max_angular_radps2, double penalty_epsilon);

  // The measured start velocity (kStart) or the wanted goal velocity (kGoal), robot frame.
  void set_reference_velocity(const Twist2D& velocity_in_robot_frame) {
    reference_ = velocity_in_robot_frame;
  }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "robot_acceleration"; }

 private:
  Boundary boundary_;
  double max_linear_mps2_;
  double max_angular_radps2_;
  double epsilon_;
  Twist2D reference_;
};

}  // namespace coopnav::planner
