#include "daemon/make_room.h"

#include <cmath>

namespace coopnav::daemon {
namespace {
constexpr double kMinAxisCos = 0.5;  // a differential drive backs away within 60 degrees
}  // namespace

MakeRoomResult MakeRoom(const MakeRoomOptions& options, const Pose2D& robot_pose_in_map,
                        double robot_radius_m, bool omnidirectional,
                        std::span<const GuardHuman> humans,
                        std::span<const Vec2> obstacles_in_map) {
  MakeRoomResult none;
  if (!options.enabled || options.speed_mps <= 0.0) return none;
  const Vec2 centre = robot_pose_in_map.Position();
  Vec2 away{0.0, 0.0};
  for (const GuardHuman& h : humans) {
    const Vec2 d = centre - h.position_in_map;
    const double n = d.Norm();
    if (n < 1e-9 || n - robot_radius_m - h.radius_m >= options.contact_m) continue;
    away = away + (1.0 / n) * d;
  }
  const double away_norm = away.Norm();
  if (away_norm < 1e-9) return none;
  const Vec2 u = (1.0 / away_norm) * away;
  const Vec2 heading{std::cos(robot_pose_in_map.theta), std::sin(robot_pose_in_map.theta)};
  Vec2 direction = u;
  if (!omnidirectional) {
    const double along = u.Dot(heading);
    if (std::abs(along) < kMinAxisCos) return none;
    direction = (along > 0.0 ? 1.0 : -1.0) * heading;
  }
  const Vec2 velocity = options.speed_mps * direction;
  const Vec2 moved = centre + options.horizon_s * velocity;
  for (const Vec2& o : obstacles_in_map) {
    const double after = (moved - o).Norm();
    if (after < robot_radius_m + options.wall_clearance_m && after < (centre - o).Norm()) {
      return none;
    }
  }
  for (const GuardHuman& h : humans) {
    const double now = (centre - h.position_in_map).Norm();
    if (now - robot_radius_m - h.radius_m >= options.contact_m) continue;
    if ((moved - h.position_in_map).Norm() <= now) return none;  // sandwiched
  }
  MakeRoomResult r;
  r.active = true;
  r.command.vx = velocity.Dot(heading);
  r.command.vy = omnidirectional ? velocity.Dot(Vec2{-heading.y, heading.x}) : 0.0;
  r.command.omega = 0.0;
  return r;
}

}  // namespace coopnav::daemon
