// Robot obstacle clearance (paper eq. 3) between a robot band pose and one point obstacle.
//
//   d = sd = signed distance from the robot footprint (circle or polygon, social/footprint.h)
//       at pose i to the obstacle point o (negative inside the footprint), or, when the robot's
//       centre c_i is behind the surface o belongs to (the band crossed it),
//   d = sd - 2 |c_i - o|  (the depth counts: for a circle -|c_i - o| - R; equal to sd at c_i = o)
// Why the side: obstacles are points on surfaces; with sd alone a pose pushed past a wall's row
// of points would be pushed on, deeper into the wall (human_obstacle_term.h).
//   r = obstacle(d, d_o, eps, S) = ((d_o + eps) - d) / (S d + 1)  if 0 <= d < d_o + eps,
//                                  (d_o + eps) - d                 if d < 0,  else 0
// S >= 0 softens the penalty inside the clearance band, so in a tight spot the robot prefers
// being near a wall to being near a person (whose safety term is the plain hinge).
// Blocks: pose i (3). The obstacle point is set per cycle (set_obstacle).
#pragma once

#include "common/geometry.h"
#include "planner/social/footprint.h"
#include "planner/solver/term.h"

namespace coopnav::planner {

class RobotObstacleTerm final : public SizedTerm<1, 3> {
 public:
  // `footprint` must outlive the term (it is shared by every term of the robot).
  RobotObstacleTerm(const social::RobotFootprint* footprint, double min_distance_m, double shape_s,
                    double penalty_epsilon);

  // behind: the pose's centre is on the far side of the surface the point belongs to.
  void set_obstacle(Vec2 obstacle_in_map, bool behind = false) {
    obstacle_ = obstacle_in_map;
    behind_ = behind;
  }
  Vec2 obstacle() const { return obstacle_; }
  bool behind() const { return behind_; }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "robot_obstacle"; }

 private:
  const social::RobotFootprint* footprint_;
  double min_distance_m_;
  double shape_s_;
  double epsilon_;
  Vec2 obstacle_;
  bool behind_ = false;
};

}  // namespace coopnav::planner
