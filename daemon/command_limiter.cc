#include "daemon/command_limiter.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace coopnav::daemon {

CommandLimiter::CommandLimiter(DriveType drive, const VelocityLimits& limits)
    : drive_(drive), profile_limits_(limits), limits_(limits) {
  assert(limits_.max_forward_mps > 0.0 && limits_.max_angular_radps > 0.0);
}

void CommandLimiter::SetSpeedScale(double scale) {
  assert(scale > 0.0 && scale <= 1.0);
  speed_scale_ = scale;
  limits_ = profile_limits_;
  limits_.max_forward_mps *= scale;
  limits_.max_backward_mps *= scale;
  limits_.max_lateral_mps *= scale;
  limits_.max_angular_radps *= scale;
}

CommandLimiter::Result CommandLimiter::Limit(const Twist2D& desired, const Twist2D& previous,
                                             double dt_s) const {
  Result out;
  Twist2D prev = IsFinite(previous) ? previous : Twist2D{};
  if (!IsFinite(desired) || !std::isfinite(dt_s)) {
    out.was_non_finite = true;
    return out;  // zero
  }
  Twist2D v = desired;
  if (drive_ == DriveType::kDifferential) {
    if (v.vy != 0.0) out.was_clamped = true;
    v.vy = 0.0;
    prev.vy = 0.0;
  }

  // Velocity limits. Scaling all axes by one factor keeps the direction of motion and, for a
  // differential drive, the curvature v/omega: clamping axes separately would bend the path.
  double scale = 1.0;
  const double vx_limit = v.vx >= 0.0 ? limits_.max_forward_mps : limits_.max_backward_mps;
  if (std::abs(v.vx) > vx_limit) scale = std::min(scale, vx_limit / std::abs(v.vx));
  if (std::abs(v.vy) > limits_.max_lateral_mps) {
    scale = std::min(scale, limits_.max_lateral_mps / std::abs(v.vy));
  }
  if (std::abs(v.omega) > limits_.max_angular_radps) {
    scale = std::min(scale, limits_.max_angular_radps / std::abs(v.omega));
  }
  if (scale < 1.0) {
    out.was_clamped = true;
    v.vx *= scale;
    v.vy *= scale;
    v.omega *= scale;
  }

  // Acceleration limits relative to the previous command. Moving towards zero on an axis is
  // never limited (slowing down is always allowed); speeding up or reversing is.
  const double dt = std::clamp(dt_s, 0.0, 1.0);
  auto limit_axis = [&](double want, double before, double accel) {
    const double max_delta = accel * dt;
    const bool slowing = std::abs(want) <= std::abs(before) && want * before >= 0.0;
    if (slowing) return want;
    const double lo = before - max_delta;
    const double hi = before + max_delta;
    const double limited = std::clamp(want, lo, hi);
    if (limited != want) out.was_clamped = true;
    return limited;
  };
  v.vx = limit_axis(v.vx, prev.vx, limits_.max_forward_accel_mps2);
  v.vy = limit_axis(v.vy, prev.vy, limits_.max_lateral_accel_mps2);
  v.omega = limit_axis(v.omega, prev.omega, limits_.max_angular_accel_radps2);

  // The acceleration step can only have moved values towards `prev`, which was itself within
  // limits if it came from here; re-clamp anyway so a bad `previous` cannot leak through.
  v.vx = std::clamp(v.vx, -limits_.max_backward_mps, limits_.max_forward_mps);
  v.vy = std::clamp(v.vy, -limits_.max_lateral_mps, limits_.max_lateral_mps);
  v.omega = std::clamp(v.omega, -limits_.max_angular_radps, limits_.max_angular_radps);
  out.command = v;
  return out;
}

}  // namespace coopnav::daemon
