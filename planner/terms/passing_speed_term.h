// Passing speed (speed and separation): the robot's speed at time i is limited by its surface
// distance to the human at the same time, so it passes people slowly and cruises away from
// them. An option, off by default.
//
//   d       = |C| - R_robot - R_human,            C = p_H,i - p_R,i   (pair_motion.h)
//   s       = smoothstep((d - d_near) / (d_far - d_near))             (penalties.h, C1)
//   v_allow = v_near + (v_far - v_near) s
//   speed   = sqrt(|v_R|^2 + delta^2) - delta,    delta = 0.01 m/s (smooth at standstill)
//   r = above(speed, v_allow, eps)
// Why: the safety and time-to-collision terms depend on where the robot is, not on how fast it
// goes there; a converged band that keeps its distance passes a person at full speed. People
// slow down when they pass each other closely, and a robot that does is easier to read (and
// can stop sooner); speed limits that fall with separation are how collaborative robots share
// space with people (speed and separation monitoring). Beyond d_far the term is inactive.
// Blocks: robot pose i, robot pose i+1 (3 each), dt_r (1), human pose i, human pose i+1 (3
// each), dt_h (1); the human's velocity does not enter.
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class PassingSpeedTerm final : public SizedTerm<1, 3, 3, 1, 3, 3, 1> {
 public:
  // Requires 0 <= near_distance_m < far_distance_m and 0 <= near_speed_mps <= far_speed_mps.
  PassingSpeedTerm(double robot_radius_m, double human_radius_m, double near_distance_m,
                   double far_distance_m, double near_speed_mps, double far_speed_mps,
                   double penalty_epsilon);

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "passing_speed"; }

  // v_allow at surface distance d, and d v_allow / d d.
  double AllowedSpeed(double surface_distance_m, double* derivative) const;

 private:
  double reach_m_;  // R_robot + R_human
  double near_distance_m_;
  double far_distance_m_;
  double near_speed_mps_;
  double far_speed_mps_;
  double epsilon_;
};

}  // namespace coopnav::planner
