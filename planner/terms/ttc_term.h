// Time to collision (paper eq. 5) between a robot and a human at the same time i.
//
// With C = p_H,i - p_R,i, v_R = (p_R,i+1 - p_R,i)/dt_r, v_H = (p_H,i+1 - p_H,i)/dt_h,
// V = v_R - v_H, the discs of radius r_R (the footprint's circumscribed radius) and r_H,
// R = r_R + r_H, ttc from social/ttc.h, P = (tau + eps) alpha / max(|C|^2, c_min^2):
//   collision ahead, ttc < tau + eps:  r = [(tau + eps) - ttc] alpha / |C|^2 * G(h) * W(|V|)
//   overlapping (|C| <= R):            r = P * [S(d) + (1 - S(d)) * A]
//   otherwise:                         r = 0
// The first line is the printed eq. 5 times two fade-ins of ours; the overlap line is "ttc = 0",
// the maximum, reached smoothly. All three are needed for continuity, because LM rejects every
// step that crosses a jump of the cost (docs/planner_solver.md: half of the steps were rejected
// at the overlap boundary):
// - G(h) = smoothstep(h / graze_band) for h < graze_band, else 1, h in (0, 1] how squarely the
//   discs meet (social/ttc.h). Without it eq. 5 jumps to 0 when a predicted collision turns
//   into a near miss, with a 1/sqrt gradient. graze_band = 0 gives the printed formula here.
// - S(d) = smoothstep(d / overlap_band), d = R - |C| the penetration depth, overlap_band =
//   min(kOverlapBandM, R / 2). Just outside the boundary the cost is 0 for a pair moving apart
//   or sideways and about P * G for an approaching one; the overlap cost starts from that value
//   and reaches P (the old overlap value) at depth overlap_band:
//   A = G(u^2 / (|V|^2 R^2)) * W(|V|) for u = C.V > 0 (u^2 / (|V|^2 R^2) is h on the boundary),
//   A = 0 otherwise. Deeper overlaps cost P whatever the motion, as before.
// - W(s) = smoothstep(s / kApproachSpeedMps) below kApproachSpeedMps, else 1. The direction of
//   a relative velocity near zero is noise, yet at contact it decides between 0 and P (the
//   gradient w.r.t. V grows like 1/|V|); below 0.1 m/s a ttc under tau needs a gap under
//   0.1 tau = 0.5 m, which the safety term owns.
// Hence r is continuous everywhere but on printed-formula settings (graze_band = 0), and its
// Jacobian is bounded (by about P (2/R + 1.5/overlap_band + 1.5 / (graze_band
// kApproachSpeedMps dt)), tested). The 1/|C|^2 factor makes the same ttc cost more when the
// agents are close (paper: "C^2 is the squared distance between centres").
// Blocks: robot pose i, robot pose i+1 (3 each), dt_r (1), human pose i, human pose i+1 (3
// each), dt_h (1). Headings do not enter.
#pragma once

#include "planner/solver/term.h"

namespace coopnav::planner {

class TtcTerm final : public SizedTerm<1, 3, 3, 1, 3, 3, 1> {
 public:
  // Depth over which the overlap cost fades in for pairs not approaching each other (the
  // slope there is P / overlap_band: 0.1 m keeps it within an order of magnitude of the
  // safety term's at the default weights).
  static constexpr double kOverlapBandM = 0.1;
  // Relative speed below which the term fades out (see W above).
  static constexpr double kApproachSpeedMps = 0.1;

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
