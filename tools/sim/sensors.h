// Simulated sensors: the laser (ray casting against the world and the human discs), odometry
// (pose in the map frame, as the daemon expects, and the measured base-frame velocity) and
// motion-capture people tracks, each with seeded Gaussian noise.
#pragma once

#include <random>
#include <span>
#include <vector>

#include "common/messages.h"
#include "tools/sim/scenario.h"
#include "tools/sim/world.h"

namespace coopnav::sim {

struct Disc {
  Vec2 centre;
  double radius_m = 0.3;
};

// Beam i points at angle_min + i * increment in the laser (= base) frame, the scan centred on
// the heading over fov_rad. Ranges beyond range_max are +inf (REP 117: no return).
void SimulateScan(const World& world, std::span<const Disc> humans, const Pose2D& laser_pose,
                  const LaserSpec& spec, Time stamp, std::mt19937_64* rng, LaserScanMsg* out);

OdometryMsg MakeOdometry(const Pose2D& pose_in_map, const Twist2D& velocity_in_base, Time stamp);

struct TrackedAgent {
  uint64_t id = 0;
  Pose2D pose_in_map;
  Vec2 velocity_in_map;
  double yaw_rate_radps = 0.0;
  double radius_m = 0.3;
};

// Tracks within range_m of the robot, positions with noise_m Gaussian noise.
TrackedHumansMsg MakeTracks(std::span<const TrackedAgent> humans, Vec2 robot, double range_m,
                            double noise_m, Time stamp, std::mt19937_64* rng);

}  // namespace coopnav::sim
