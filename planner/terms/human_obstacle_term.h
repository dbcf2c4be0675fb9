// Human obstacle clearance between a human band pose and one point obstacle: the paper's eq. 3
// with the human as a disc of radius r_H.
//
//   d = |p_i - o| - r_H             (the pose on the free side of the point)
//   d = -|p_i - o| - r_H            (behind it: the band crossed the surface o belongs to)
//   r = obstacle(d, d_o, eps, S)  (see penalties.h; S = 0 is the plain hinge below(d, d_o, eps))
// Why the side: the obstacles are points on surfaces (a wall is a row of cells). With |p - o|
// alone a pose pushed past a wall's row of points is pushed on, deeper into the wall, with a
// cost that falls as it goes; behind the surface the distance counts as negative, so the cost
// keeps growing with the depth and the gradient leads back out. Both forms give -r_H at p = o.
// Blocks: human pose i (3). Where p_i = o exactly the distance has no gradient; zero is used.
#pragma once

#include "common/geometry.h"
#include "planner/solver/term.h"

namespace coopnav::planner {

class HumanObstacleTerm final : public SizedTerm<1, 3> {
 public:
  HumanObstacleTerm(double human_radius_m, double min_distance_m, double shape_s,
                    double penalty_epsilon);

  // behind: the pose is on the far side of the surface the point belongs to (see above).
  void set_obstacle(Vec2 obstacle_in_map, bool behind = false) {
    obstacle_ = obstacle_in_map;
    behind_ = behind;
  }
  bool behind() const { return behind_; }
  void set_human_radius(double human_radius_m) { human_radius_m_ = human_radius_m; }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "human_obstacle"; }

 private:
  double human_radius_m_;
  double min_distance_m_;
  double shape_s_;
  double epsilon_;
  Vec2 obstacle_;
  bool behind_ = false;
};

}  // namespace coopnav::planner
