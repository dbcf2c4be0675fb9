// Time to collision (paper eq. 5) between a robot and a human at the same time i.
//
// With C = p_H,i - p_R,i, v_R = (p_R,i+1 - p_R,i)/dt_r, v_H = (p_H,i+1 - p_H,i)/dt_h, the discs
// of radius r_R (the footprint's circumscribed radius) and r_H, ttc from social/ttc.h:
//   overlapping (|C| <= r_R + r_H):    r = (tau + eps) alpha / max(|C|^2, c_min^2)
//   collision ahead, ttc < tau + eps:  r = [(tau + eps) - ttc] alpha / |C|^2 * G(h)
//   otherwise:                         r = 0
// G is our addition for continuity: h in (0, 1] measures how squarely the discs meet
// (social/ttc.h), G(h) = smoothstep(h / graze_band) for h < graze_band, else 1. Without it the
// printed eq. 5 jumps from a positive value to 0 when a predicted collision turns into a near
// miss, and its gradient there is unbounded (1/sqrt); LM then rejects steps around every
// grazing pass. graze_band = 0 gives the printed formula. The 1/|C|^2 factor makes the same ttc
// cost more when the agents are close (paper: "C^2 is the squared distance between centres").
// The overlap branch is discontinuous against "moving apart while just touching" (0); the
// safety term owns that region.
// Blocks: robot pose i, robot pose i+1 (3 each), dt_r (1), human pose i, human pose i+1 (3
// each), dt_h (1). Headings do not enter.
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class TtcTerm final : public SizedTerm<1, 3, 3, 1, 3, 3, 1> {
 public:
  TtcTerm(double robot_radius_m, double human_radius_m, double threshold_s, double alpha,
          double graze_band, double penalty_epsilon);

  void set_human_radius(double human_radius_m) { human_radius_m_ = human_radius_m; }

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;
  const char* name() const override { return "time_to_collision"; }

 private:
  double robot_radius_m_;
  double human_radius_m_;
  double threshold_s_;
  double alpha_;
  double graze_band_;
  double epsilon_;
};

}  // namespace coopnav::planner
