// Scenario files (config/scenarios/*.yaml, format in docs/scenarios.md): the map, the robot's
// start and goal, the humans with their models, the sensors and the time limit. Read strictly
// like coopnavd.yaml (common/options.h): unknown keys are rejected, every value is range
// checked and every error names its key. Keys marked optional in docs/scenarios.md may be left
// out; their defaults are the values below.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.h"

namespace coopnav::sim {

// +- half-widths of uniform per-seed randomisation (0 = fixed).
struct Jitter {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

struct RobotSpec {
  std::string profile;  // a file in the daemon's robot profiles dir; "" = coopnavd.yaml's choice
  Pose2D start_in_map;
  Pose2D goal_in_map;
  Jitter start_jitter;
  Jitter goal_jitter;
  // The base brakes at this multiple of the profile's acceleration limits (speeding up is
  // limited to the profile's limits exactly).
  double brake_accel_factor = 2.0;
};

enum class HumanModel { kPathFollower, kCooperative, kRefusing, kSocialForce };
const char* ToString(HumanModel model);

struct HumanSpec {
  uint64_t id = 1;
  HumanModel model = HumanModel::kPathFollower;
  double radius_m = 0.3;
  double speed_mps = 1.0;
  Vec2 start_in_map;
  Vec2 goal_in_map;
  // Intermediate points of the human's global path; empty = A* on the map.
  std::vector<Vec2> waypoints_in_map;
  double start_delay_s = 0.0;
  Jitter start_jitter;  // yaw unused
  Jitter goal_jitter;
  double speed_jitter_mps = 0.0;
  double start_delay_jitter_s = 0.0;
  // refusing: lateral offset of the side it takes instead of the proposed one.
  double refuse_offset_m = 0.8;
  // cooperative: per seed, the person refuses (model refusing) with this probability.
  double refuse_probability = 0.0;
};

// Real pedestrians replayed from an ETH/UCY file (non-reactive).
struct ReplaySpec {
  bool enabled = false;
  std::string file;             // resolved against the scenario file's directory
  double frame_period_s = 0.4;  // seconds per 10 annotation frames
  double window_start_s = 0.0;  // file time that becomes simulation time 0
  double window_length_s = 30.0;
  double rotate_rad = 0.0;  // about the file's origin, then the offset
  Vec2 offset_in_map;
  double radius_m = 0.3;
  double window_start_jitter_s = 0.0;
  uint64_t first_track_id = 1000;  // pedestrian p gets track id first_track_id + p
};

struct Rectangle {
  Vec2 min_corner;
  Vec2 max_corner;
};

struct WorldSpec {
  Vec2 min_corner_in_map;  // the simulated area (outside counts as wall for the map)
  Vec2 max_corner_in_map;
  double resolution_m = 0.05;
  std::vector<Rectangle> rectangles;
  std::vector<std::vector<Vec2>> polygons;  // closed, any orientation
  std::string map_file;  // optional map_server YAML; its occupied cells are walls as well
};

struct LaserSpec {
  int beams = 720;
  double rate_hz = 40.0;
  double fov_rad = 6.283185307179586;  // centred on the robot's heading
  double range_max_m = 20.0;
  double range_min_m = 0.05;
  double noise_m = 0.01;  // Gaussian range noise, standard deviation
};

struct SensorSpec {
  LaserSpec laser;
  double odom_rate_hz = 50.0;
  double tracks_rate_hz = 100.0;
  double tracks_noise_m = 0.01;    // Gaussian position noise of the mocap tracks
  double tracks_range_m = 1000.0;  // humans farther from the robot are not reported
};

struct Scenario {
  std::string name;  // the file stem
  std::string description;
  double time_limit_s = 60.0;
  double step_s = 0.005;          // physics step (a divisor of every sensor period at defaults)
  double sample_period_s = 0.05;  // RunLog samples
  WorldSpec world;
  RobotSpec robot;
  std::vector<HumanSpec> humans;
  ReplaySpec replay;
  SensorSpec sensors;
};

// Reads a scenario file. False with `error` listing every problem (each naming its key).
bool LoadScenario(const std::string& path, Scenario* scenario, std::string* error);
// Same from text; `name` becomes the scenario's name and `base_dir` resolves relative files.
bool ParseScenario(const std::string& text, const std::string& name, const std::string& base_dir,
                   Scenario* scenario, std::string* error);

}  // namespace coopnav::sim
