// Nominal walking pace of a human between band poses i and i+1: people keep their own pace, not
// the fastest one (paper §3.1), so the band is pulled towards it from both sides.
//
//   v = |p_{i+1} - p_i| / dt,   r = v - v_nominal
// (the references' |v_nominal - v|; the signed form has the same cost weight * r^2 and is
// differentiable at v = v_nominal, the optimum.) Where p_{i+1} = p_i the speed has no gradient
// w.r.t. the positions; zero is used there (the dt gradient remains).
// Blocks: pose i, pose i+1 (3 each), dt_i (1). The nominal speed can be set per human per cycle
// (e.g. from the tracked speed) with set_nominal_speed.
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class HumanNominalSpeedTerm final : public SizedTerm<1, 3, 3, 1> {
 public:
  explicit HumanNominalSpeedTerm(double nominal_speed_mps)
      : nominal_speed_mps_(nominal_speed_mps) {}

  void set_nominal_speed(double nominal_speed_mps) { nominal_speed_mps_ = nominal_speed_mps; }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "human_nominal_speed"; }

 private:
  double nominal_speed_mps_;
};

}  // namespace coopnav::planner
