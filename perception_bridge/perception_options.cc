#include "perception_bridge/perception_options.h"

#include <numbers>

namespace coopnav::perception {
namespace {

constexpr double kPi = std::numbers::pi;

TrackFilterOptions ReadTrackFilter(OptionsReader r) {
  TrackFilterOptions o;
  o.output_rate_hz = r.GetDouble("output_rate_hz", 0.5, 100.0);
  o.window_s = r.GetDouble("window_s", 0.01, 5.0);
  o.max_samples_per_track = static_cast<size_t>(r.GetInt("max_samples_per_track", 2, 10000));
  o.min_samples_for_velocity = static_cast<size_t>(r.GetInt("min_samples_for_velocity", 2, 10000));
  o.min_velocity_span_s = r.GetDouble("min_velocity_span_s", 0.0, 5.0);
  o.lost_timeout_s = r.GetDouble("lost_timeout_s", 0.05, 60.0);
  o.max_humans = static_cast<size_t>(r.GetInt("max_humans", 1, 1000));
  o.max_human_speed_mps = r.GetDouble("max_human_speed_mps", 0.5, 15.0);
  o.jump_tolerance_m = r.GetDouble("jump_tolerance_m", 0.0, 5.0);
  o.jumps_before_reset = static_cast<size_t>(r.GetInt("jumps_before_reset", 1, 1000));
  o.robot_radius_m = r.GetDouble("robot_radius_m", 0.0, 5.0);
  o.static_speed_mps = r.GetDouble("static_speed_mps", 0.0, 2.0);
  o.static_min_duration_s = r.GetDouble("static_min_duration_s", 0.0, 60.0);
  o.min_radius_m = r.GetDouble("min_radius_m", 0.01, 5.0);
  o.max_radius_m = r.GetDouble("max_radius_m", 0.01, 5.0);
  o.turn_rate_smoothing = r.GetDouble("turn_rate_smoothing", 0.01, 1.0);
  if (o.min_velocity_span_s > o.window_s) {
    r.AddError("min_velocity_span_s", "must not exceed window_s");
  }
  if (o.min_radius_m > o.max_radius_m) r.AddError("min_radius_m", "must not exceed max_radius_m");
  return o;
}

OdometryHistoryOptions ReadOdometry(OptionsReader r) {
  OdometryHistoryOptions o;
  o.capacity = static_cast<size_t>(r.GetInt("capacity", 2, 100000));
  o.max_extrapolation_s = r.GetDouble("max_extrapolation_s", 0.0, 1.0);
  o.max_gap_s = r.GetDouble("max_gap_s", 0.001, 10.0);
  return o;
}

ObstacleMapOptions ReadObstacleMap(OptionsReader r) {
  ObstacleMapOptions o;
  o.resolution_m = r.GetDouble("resolution_m", 0.01, 1.0);
  {
    OptionsReader m = r.Child("laser_mount_in_base");
    o.laser_mount_in_base.x = m.GetDouble("x_m", -10.0, 10.0);
    o.laser_mount_in_base.y = m.GetDouble("y_m", -10.0, 10.0);
    o.laser_mount_in_base.theta = m.GetDouble("yaw_rad", -kPi, kPi);
  }
  o.max_insert_range_m = r.GetDouble("max_insert_range_m", 0.1, 100.0);
  o.clear_on_no_return = r.GetBool("clear_on_no_return");
  o.human_margin_m = r.GetDouble("human_margin_m", 0.0, 2.0);
  o.max_human_extrapolation_s = r.GetDouble("max_human_extrapolation_s", 0.0, 5.0);
  o.prob_hit = r.GetDouble("prob_hit", 0.5001, 0.9999);
  o.prob_miss = r.GetDouble("prob_miss", 0.0001, 0.4999);
  o.clamp_min = r.GetDouble("clamp_min", 0.0001, 0.9999);
  o.clamp_max = r.GetDouble("clamp_max", 0.0001, 0.9999);
  o.occupancy_threshold = r.GetDouble("occupancy_threshold", 0.0001, 0.9999);
  o.static_occupied_threshold = static_cast<int>(r.GetInt("static_occupied_threshold", 1, 100));
  o.static_unknown_is_obstacle = r.GetBool("static_unknown_is_obstacle");
  o.shadow_size_m = r.GetDouble("shadow_size_m", 1.0, 200.0);
  o.deskew_beams = r.GetBool("deskew_beams");
  if (!(o.clamp_min < o.occupancy_threshold && o.occupancy_threshold < o.clamp_max)) {
    r.AddError("occupancy_threshold", "must lie strictly between clamp_min and clamp_max");
  }
  return o;
}

LocalObstaclesOptions ReadLocalObstacles(OptionsReader r) {
  LocalObstaclesOptions o;
  o.window_half_size_m = r.GetDouble("window_half_size_m", 0.5, 25.0);
  return o;
}

GridSearchOptions ReadGrid(OptionsReader r) {
  GridSearchOptions o;
  o.inflation_m = r.GetDouble("inflation_m", 0.0, 2.0);
  o.occupied_threshold = static_cast<int>(r.GetInt("occupied_threshold", 1, 100));
  o.unknown_is_obstacle = r.GetBool("unknown_is_obstacle");
  o.max_expansions = static_cast<size_t>(r.GetInt("max_expansions", 100, 100000000));
  o.goal_search_radius_m = r.GetDouble("goal_search_radius_m", 0.0, 10.0);
  return o;
}

PredictionOptions ReadPrediction(OptionsReader r) {
  PredictionOptions o;
  o.mode =
      r.GetEnum<PredictionMode>("mode", {{"auto", PredictionMode::kAuto},
                                         {"constant_velocity", PredictionMode::kConstantVelocity},
                                         {"behind_robot", PredictionMode::kBehindRobot},
                                         {"known_goals", PredictionMode::kKnownGoals},
                                         {"external", PredictionMode::kExternal}});
  o.horizon_s = r.GetDouble("horizon_s", 0.1, 60.0);
  o.dt_s = r.GetDouble("dt_s", 0.01, 5.0);
  o.static_speed_mps = r.GetDouble("static_speed_mps", 0.0, 2.0);
  o.min_turn_rate_radps = r.GetDouble("min_turn_rate_radps", 0.0, 10.0);
  o.turn_time_constant_s = r.GetDouble("turn_time_constant_s", 0.0, 60.0);
  o.nominal_speed_mps = r.GetDouble("nominal_speed_mps", 0.1, 3.0);
  o.behind_distance_m = r.GetDouble("behind_distance_m", 0.0, 50.0);
  o.interaction_range_m = r.GetDouble("interaction_range_m", 0.0, 100.0);
  o.facing_angle_rad = r.GetDouble("facing_angle_rad", 0.0, kPi);
  o.confined_width_m = r.GetDouble("confined_width_m", 0.0, 50.0);
  o.route_around_robot_within_m = r.GetDouble("route_around_robot_within_m", 0.0, 100.0);
  for (OptionsReader g : r.ChildList("known_goals")) {
    o.known_goals.push_back({g.GetDouble("x_m", -1e6, 1e6), g.GetDouble("y_m", -1e6, 1e6)});
  }
  o.goal_cone_rad = r.GetDouble("goal_cone_rad", 0.0, kPi);
  o.progress_weight = r.GetDouble("progress_weight", 0.0, 100.0);
  o.goal_reached_m = r.GetDouble("goal_reached_m", 0.0, 10.0);
  o.external_timeout_s = r.GetDouble("external_timeout_s", 0.0, 60.0);
  o.grid = ReadGrid(r.Child("grid_search"));
  if (o.dt_s > o.horizon_s) r.AddError("dt_s", "must not exceed horizon_s");
  return o;
}

}  // namespace

PerceptionOptions ReadPerceptionOptions(OptionsReader& r) {
  PerceptionOptions o;
  o.track_filter = ReadTrackFilter(r.Child("track_filter"));
  o.odometry = ReadOdometry(r.Child("odometry"));
  o.obstacle_map = ReadObstacleMap(r.Child("obstacle_map"));
  o.local_obstacles = ReadLocalObstacles(r.Child("local_obstacles"));
  o.prediction = ReadPrediction(r.Child("prediction"));
  return o;
}

}  // namespace coopnav::perception
