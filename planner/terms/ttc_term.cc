#include "planner/terms/ttc_term.h"

#include "planner/social/social_constants.h"
#include "planner/social/ttc.h"
#include "planner/terms/pair_motion.h"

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
  const social::TimeToCollision t =
      social::ComputeTimeToCollision(m.c, v, robot_radius_m_ + human_radius_m_);
  const double bound = threshold_s_ + epsilon_;
  const double c_sq = m.c.SquaredNorm();
  if (t.kind == social::TimeToCollision::Kind::kOverlapping) {
    constexpr double kMinSq = social::kMinCentreDistanceM * social::kMinCentreDistanceM;
    if (c_sq <= kMinSq) {
      residuals[0] = bound * alpha_ / kMinSq;
      return true;
    }
    residuals[0] = bound * alpha_ / c_sq;
    const Vec2 d_c = (-2.0 * residuals[0] / c_sq) * m.c;
    WritePairMotionRow(m, d_c, Vec2{}, Vec2{}, jacobians, 0);
    return true;
  }
  if (t.kind != social::TimeToCollision::Kind::kAhead || !(t.ttc_s < bound)) return true;
  const double base = (bound - t.ttc_s) * alpha_ / c_sq;
  double gate = 1.0;
  double d_gate = 0.0;
  if (graze_band_ > 0.0 && t.graze < graze_band_) {
    const double x = t.graze / graze_band_;
    gate = x * x * (3.0 - 2.0 * x);
    d_gate = 6.0 * x * (1.0 - x) / graze_band_;
  }
  residuals[0] = base * gate;
  const Vec2 d_base_d_c = (-alpha_ / c_sq) * t.d_ttc_d_c - (2.0 * base / c_sq) * m.c;
  const Vec2 d_base_d_v = (-alpha_ / c_sq) * t.d_ttc_d_v;
  const Vec2 d_c = gate * d_base_d_c + (base * d_gate) * t.d_graze_d_c;
  const Vec2 d_v = gate * d_base_d_v + (base * d_gate) * t.d_graze_d_v;
  WritePairMotionRow(m, d_c, d_v, -1.0 * d_v, jacobians, 0);
  return true;
}

}  // namespace coopnav::planner
