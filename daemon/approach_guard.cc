#include "daemon/approach_guard.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace coopnav::daemon {
namespace {

constexpr int kBisectionSteps = 8;  // scale resolution 1/256 of the command
constexpr double kToleranceM = 1e-6;

}  // namespace

ApproachGuard::ApproachGuard(const ApproachGuardOptions& options, double robot_radius_m)
    : options_(options), robot_radius_m_(robot_radius_m) {
  assert(options_.step_s > 0.0 && options_.horizon_s >= 0.0 && robot_radius_m_ >= 0.0);
}

bool ApproachGuard::Passes(const Twist2D& u, double scale, const Pose2D& start,
                           std::span<const GuardHuman> humans) const {
  const double dt = options_.step_s;
  const int steps = static_cast<int>(std::ceil(options_.horizon_s / dt - 1e-9));
  double x = start.x;
  double y = start.y;
  double theta = start.theta;
  for (int k = 1; k <= steps; ++k) {
    // Midpoint heading over the step: exact enough for 50 ms at the robot's turn rates.
    const double mid = theta + 0.5 * scale * u.omega * dt;
    const double c = std::cos(mid);
    const double s = std::sin(mid);
    x += scale * (c * u.vx - s * u.vy) * dt;
    y += scale * (s * u.vx + c * u.vy) * dt;
    theta += scale * u.omega * dt;
    const double t = k * dt;
    for (const GuardHuman& h : humans) {
      const double hx = h.position_in_map.x + h.velocity_in_map.x * t;
      const double hy = h.position_in_map.y + h.velocity_in_map.y * t;
      const double reach = robot_radius_m_ + h.radius_m;
      const double moving = std::hypot(x - hx, y - hy) - reach;
      if (moving >= options_.min_surface_distance_m) continue;
      const double stopped = std::hypot(start.x - hx, start.y - hy) - reach;
      if (moving < std::min(options_.min_surface_distance_m, stopped) - kToleranceM) return false;
    }
  }
  return true;
}

ApproachGuard::Result ApproachGuard::Guard(const Twist2D& command, const Pose2D& pose,
                                           std::span<const GuardHuman> humans) const {
  Result r{command, 1.0};
  if (!options_.enabled || humans.empty() || Passes(command, 1.0, pose, humans)) return r;
  // The largest scale that passes, by bisection (0 always passes, and lo only ever takes a
  // scale that passed, so the result passes even where passing is not monotone in the scale).
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (Passes(command, mid, pose, humans)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  r.scale = lo;
  r.command = {lo * command.vx, lo * command.vy, lo * command.omega};
  return r;
}

}  // namespace coopnav::daemon
