// Human obstacle clearance between a human band pose and one point obstacle: the paper's eq. 3
// with the human as a disc of radius r_H.
//
//   d = |p_i - o| - r_H
//   r = obstacle(d, d_o, eps, S)  (see penalties.h; S = 0 is the plain hinge below(d, d_o, eps))
// Blocks: human pose i (3). Where p_i = o exactly the distance has no gradient; zero is used.
#pragma once

#include "common/geometry.h"
#include "planner/solver/term.h"

namespace coopnav::planner {

class HumanObstacleTerm final : public SizedTerm<1, 3> {
 public:
  HumanObstacleTerm(double human_radius_m, double min_distance_m, double shape_s,
                    double penalty_epsilon);

  void set_obstacle(Vec2 obstacle_in_map) { obstacle_ = obstacle_in_map; }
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
};

}  // namespace coopnav::planner
