#include "tools/sim/sensors.h"

#include <cmath>
#include <limits>

namespace coopnav::sim {

void SimulateScan(const World& world, std::span<const Disc> humans, const Pose2D& laser_pose,
                  const LaserSpec& spec, Time stamp, std::mt19937_64* rng, LaserScanMsg* out) {
  out->header = {stamp, "base_laser"};
  const double full = 2.0 * 3.141592653589793;
  // A full circle must not measure the same direction twice: n beams, n gaps.
  const bool closed = spec.fov_rad >= full - 1e-9;
  const double increment = closed ? spec.fov_rad / spec.beams : spec.fov_rad / (spec.beams - 1);
  out->angle_min_rad = static_cast<float>(-0.5 * spec.fov_rad);
  out->angle_increment_rad = static_cast<float>(increment);
  out->angle_max_rad = static_cast<float>(-0.5 * spec.fov_rad + increment * (spec.beams - 1));
  out->time_increment_s = 0.0f;  // the whole scan at its stamp
  out->scan_time_s = static_cast<float>(1.0 / spec.rate_hz);
  out->range_min_m = static_cast<float>(spec.range_min_m);
  out->range_max_m = static_cast<float>(spec.range_max_m);
  out->ranges_m.resize(static_cast<size_t>(spec.beams));
  out->intensities.clear();
  std::normal_distribution<double> noise(0.0, spec.noise_m);
  const Vec2 origin = laser_pose.Position();
  for (int i = 0; i < spec.beams; ++i) {
    const double a = laser_pose.theta - 0.5 * spec.fov_rad + i * increment;
    const Vec2 dir{std::cos(a), std::sin(a)};
    double r = world.CastRay(origin, dir, spec.range_max_m + 1.0);
    for (const Disc& h : humans) r = std::min(r, RayCircle(origin, dir, h.centre, h.radius_m));
    if (spec.noise_m > 0.0) r += noise(*rng);
    out->ranges_m[static_cast<size_t>(i)] = r > spec.range_max_m
                                                ? std::numeric_limits<float>::infinity()
                                                : static_cast<float>(std::max(r, spec.range_min_m));
  }
}

OdometryMsg MakeOdometry(const Pose2D& pose_in_map, const Twist2D& velocity_in_base, Time stamp) {
  OdometryMsg o;
  o.header = {stamp, "map"};
  o.child_frame_id = "base_link";
  o.pose = pose_in_map;
  o.twist = velocity_in_base;
  return o;
}

TrackedHumansMsg MakeTracks(std::span<const TrackedAgent> humans, Vec2 robot, double range_m,
                            double noise_m, Time stamp, std::mt19937_64* rng) {
  TrackedHumansMsg m;
  m.header = {stamp, "map"};
  std::normal_distribution<double> noise(0.0, noise_m);
  for (const TrackedAgent& a : humans) {
    if ((a.pose_in_map.Position() - robot).Norm() > range_m) continue;
    HumanTrack t;
    t.id = a.id;
    t.pose = a.pose_in_map;
    if (noise_m > 0.0) {
      t.pose.x += noise(*rng);
      t.pose.y += noise(*rng);
    }
    t.velocity = {a.velocity_in_map.x, a.velocity_in_map.y, a.yaw_rate_radps};
    t.radius_m = a.radius_m;
    t.confidence = 1.0;
    const double var = noise_m * noise_m;
    t.covariance = {var, 0, 0, 0, var, 0, 0, 0, 0.01};
    m.humans.push_back(t);
  }
  return m;
}

}  // namespace coopnav::sim
