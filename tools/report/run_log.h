// What one simulation run leaves behind: the world as drawn, every agent at every simulation
// sample, the human trajectories the robot proposed, and the planner's timing. The simulator
// (tools/sim) fills it; the metrics, the pictures and the evaluation summary (tools/report)
// read it. Plain value types, map frame, SI units.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.h"

namespace coopnav::report {

// A closed polygon (the last vertex connects to the first), an obstacle of the static map.
struct Polygon {
  std::vector<Vec2> vertices_in_map;
};

struct WorldGeometry {
  Vec2 min_corner_in_map;  // bounds of the scene (what the picture shows)
  Vec2 max_corner_in_map;
  std::vector<Polygon> obstacles;
};

// One agent at one sample.
struct AgentSample {
  bool active = true;  // a replayed pedestrian exists only within its time window
  Pose2D pose_in_map;
  Vec2 velocity_in_map;
  // The robot: signed speed along its heading (negative = backward) and yaw rate, as measured
  // by the simulator (not the command). A human: |velocity| and its yaw rate.
  double forward_speed_mps = 0.0;
  double angular_speed_radps = 0.0;
};

struct HumanInfo {
  uint64_t track_id = 0;
  double radius_m = 0.3;
  std::string model;  // path_follower | cooperative | refusing | social_force | replay
  // The same human's run without the robot (for detour and delay): its path length and the
  // time it needs from its first to its last sample of that path. Zero for replayed humans
  // (they do not react, so they have neither).
  double nominal_path_length_m = 0.0;
  double nominal_time_s = 0.0;
  bool reaches_goal = false;      // it had a goal (not a replay) and reached it in this run
  double goal_reached_time_s = 0.0;
  double start_time_s = 0.0;      // when it started to move (its start delay)
};

struct Sample {
  double time_s = 0.0;               // simulated time since the start of the run
  AgentSample robot;
  std::vector<AgentSample> humans;   // same order as RunLog::humans
  double closest_surface_m = 1e9;    // closest human, surface to surface (1e9: none active)
};

// A proposal the cooperative planner published: the human band for one human, as positions
// with their absolute simulated time.
struct Proposal {
  double time_s = 0.0;    // when it was published
  uint64_t track_id = 0;  // the human it is for
  std::vector<Vec2> positions_in_map;
  std::vector<double> times_s;  // absolute simulated time of each position
};

struct PlannerTiming {
  std::vector<double> plan_ms;  // one per planning cycle
  uint64_t cycles = 0;
  uint64_t overruns = 0;        // cycles whose plan exceeded the loop period
};

struct RunLog {
  std::string scenario;   // the scenario's name (file stem)
  std::string planner;    // cooperative | reactive | social-force
  uint64_t seed = 0;

  WorldGeometry world;
  double robot_radius_m = 0.25;
  Pose2D robot_start_in_map;
  Pose2D robot_goal_in_map;
  double goal_tolerance_m = 0.2;
  double time_limit_s = 60.0;
  double sample_dt_s = 0.05;   // simulation step; samples are every step

  std::vector<HumanInfo> humans;
  std::vector<Sample> samples;  // the robot stays logged after it reaches its goal (humans go on)
  std::vector<Proposal> proposals;  // at most one per human per second (the picture's markers)
  PlannerTiming timing;
};

}  // namespace coopnav::report
