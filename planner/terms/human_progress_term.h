// Human progress between human band poses i and i+1: the band proposed to a person does not
// send them back the way they came. The robot takes the effort (paper §3, Fig. 6): where it
// and a person meet in a door or a narrow passage, it waits or backs off; it does not propose
// that the person retreats (simulated people refuse such proposals, and real ones find them
// rude). Sideways steps and waiting are free; only motion against the person's walking
// direction u (a unit vector set per person per cycle, zero for a person standing still) costs.
//
//   s = ((p_{i+1} - p_i) . u) / dt     (speed along the walking direction, m/s)
//   r = max(0, -s - max_backward)      (no penalty epsilon: standing, s = 0, is free)
// Blocks: pose i, pose i+1 (3 each), dt_i (1). Returns false if dt <= 0.
#pragma once

#include "common/geometry.h"
#include "planner/solver/term.h"

namespace coopnav::planner {

class HumanProgressTerm final : public SizedTerm<1, 3, 3, 1> {
 public:
  explicit HumanProgressTerm(double max_backward_mps) : max_backward_mps_(max_backward_mps) {}

  // The person's walking direction: a unit vector, or {0, 0} (the term is then zero).
  void set_direction(Vec2 unit_direction) { direction_ = unit_direction; }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "human_progress"; }

 private:
  double max_backward_mps_;
  Vec2 direction_{};
};

}  // namespace coopnav::planner
