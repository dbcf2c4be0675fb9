#include "planner/terms/ttc_term.h"

#include <algorithm>
#include <cmath>

#include "planner/social/social_constants.h"
#include "planner/social/ttc.h"
#include "planner/terms/pair_motion.h"
#include "planner/terms/penalties.h"

namespace coopnav::planner {

TtcTerm::TtcTerm(double robot_radius_m, double human_radius_m, double threshold_s, double alpha,
                 double graze_band, double penalty_epsilon)
    : robot_radius_m_(robot_radius_m),
      human_radius_m_(human_radius_m),
      threshold_s_(threshold_s),
      alpha_(alpha),
      graze_band_(graze_band),
      epsilon_(penalty_epsilon) {}

bool TtcTerm::Evaluate(const double* const* parameters, double* residuals,
                       double** jacobians) const {
  ZeroJacobians(jacobians, kNumBlocks, kSizes.data(), kNumResiduals);
  residuals[0] = 0.0;
  PairMotion m;
  if (!ReadPairMotion(parameters, &m)) return false;
  const Vec2 v = m.v_robot - m.v_human;
  const double radius_sum = robot_radius_m_ + human_radius_m_;
  const social::TimeToCollision t = social::ComputeTimeToCollision(m.c, v, radius_sum);
  const double bound = threshold_s_ + epsilon_;
  const double c_sq = m.c.SquaredNorm();
  const double v_sq = v.SquaredNorm();

  // W(|V|) and its gradient; written with |V|^2 so that V = 0 needs no division.
  constexpr double kSpeedSq = kApproachSpeedMps * kApproachSpeedMps;
  double speed_gate = 1.0;
  Vec2 d_speed_gate_d_v;
  if (v_sq < kSpeedSq) {
    const double y = std::sqrt(v_sq) / kApproachSpeedMps;
    speed_gate = y * y * (3.0 - 2.0 * y);
    d_speed_gate_d_v = (6.0 * (1.0 - y) / kSpeedSq) * v;
  }

  if (t.kind == social::TimeToCollision::Kind::kOverlapping) {
    constexpr double kMinSq = social::kMinCentreDistanceM * social::kMinCentreDistanceM;
    const bool floored = c_sq <= kMinSq;
    const double full = bound * alpha_ / (floored ? kMinSq : c_sq);
    const Vec2 d_full_d_c = floored ? Vec2{} : (-2.0 * full / c_sq) * m.c;
    const double band = std::min(kOverlapBandM, 0.5 * radius_sum);
    const double c_norm = std::sqrt(c_sq);
    const double depth = radius_sum - c_norm;
    if (depth >= band) {
      residuals[0] = full;
      WritePairMotionRow(m, d_full_d_c, Vec2{}, Vec2{}, jacobians, 0);
      return true;
    }
    // Here |C| > R - band >= R / 2 > 0: the divisions by |C| are safe.
    double d_depth_gate = 0.0;
    const double depth_gate = Smoothstep(depth / band, &d_depth_gate);
    const Vec2 d_depth_gate_d_c = (-d_depth_gate / (band * c_norm)) * m.c;
    // A: the value just outside the boundary, relative to P (0 unless approaching).
    double approach = 0.0;
    Vec2 d_approach_d_c;
    Vec2 d_approach_d_v;
    const double u = m.c.Dot(v);
    if (u > 0.0) {  // implies |V| > 0
      const double scale = 1.0 / (v_sq * radius_sum * radius_sum);
      const double h = u * u * scale;
      const Vec2 d_h_d_c = (2.0 * u * scale) * v;
      const Vec2 d_h_d_v = (2.0 * u * scale) * m.c - (2.0 * h / v_sq) * v;
      double graze_gate = 1.0;
      double d_graze_gate = 0.0;
      if (graze_band_ > 0.0 && h < graze_band_) {
        graze_gate = Smoothstep(h / graze_band_, &d_graze_gate);
        d_graze_gate /= graze_band_;
      }
      approach = graze_gate * speed_gate;
      d_approach_d_c = (d_graze_gate * speed_gate) * d_h_d_c;
      d_approach_d_v = (d_graze_gate * speed_gate) * d_h_d_v + graze_gate * d_speed_gate_d_v;
    }
    const double blend = depth_gate + (1.0 - depth_gate) * approach;
    residuals[0] = full * blend;
    const Vec2 d_c = blend * d_full_d_c + full * ((1.0 - approach) * d_depth_gate_d_c +
                                                  (1.0 - depth_gate) * d_approach_d_c);
    const Vec2 d_v = (full * (1.0 - depth_gate)) * d_approach_d_v;
    WritePairMotionRow(m, d_c, d_v, -1.0 * d_v, jacobians, 0);
    return true;
  }
  if (t.kind != social::TimeToCollision::Kind::kAhead || !(t.ttc_s < bound)) return true;
  const double base = (bound - t.ttc_s) * alpha_ / c_sq;
  double gate = 1.0;
  double d_gate = 0.0;
  if (graze_band_ > 0.0 && t.graze < graze_band_) {
    gate = Smoothstep(t.graze / graze_band_, &d_gate);
    d_gate /= graze_band_;
  }
  residuals[0] = base * gate * speed_gate;
  const Vec2 d_base_d_c = (-alpha_ / c_sq) * t.d_ttc_d_c - (2.0 * base / c_sq) * m.c;
  const Vec2 d_base_d_v = (-alpha_ / c_sq) * t.d_ttc_d_v;
  const Vec2 d_c = speed_gate * (gate * d_base_d_c + (base * d_gate) * t.d_graze_d_c);
  const Vec2 d_v = speed_gate * (gate * d_base_d_v + (base * d_gate) * t.d_graze_d_v) +
                   (base * gate) * d_speed_gate_d_v;
  WritePairMotionRow(m, d_c, d_v, -1.0 * d_v, jacobians, 0);
  return true;
}

}  // namespace coopnav::planner
