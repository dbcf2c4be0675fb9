// Human-human safety between the poses of two humans k and l at the same time (paper §3.2:
// the safety edge is also added between every pair of human bands, with its own parameters).
//
//   d = |p_k - p_l| - (r_k + r_l),   r = below(d, d_hh, eps)
// Blocks: human k pose (3), human l pose (3). Where the centres coincide the distance has no
// gradient; zero is used there (the value stays finite).
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class HumanHumanSafetyTerm final : public SizedTerm<1, 3, 3> {
 public:
  HumanHumanSafetyTerm(double radius_k_m, double radius_l_m, double min_distance_m,
                       double penalty_epsilon);

  void set_radii(double radius_k_m, double radius_l_m) {
    radius_k_m_ = radius_k_m;
    radius_l_m_ = radius_l_m;
  }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "human_human_safety"; }

 private:
  double radius_k_m_;
  double radius_l_m_;
  double min_distance_m_;
  double epsilon_;
};

}  // namespace coopnav::planner
