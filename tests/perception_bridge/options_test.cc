#include <gtest/gtest.h>

#include "perception_bridge/perception_options.h"

namespace coopnav::perception {
namespace {

// Field-by-field so a mismatch names the key.
void ExpectPoseEq(const Pose2D& a, const Pose2D& b) {
  EXPECT_DOUBLE_EQ(a.x, b.x);
  EXPECT_DOUBLE_EQ(a.y, b.y);
  EXPECT_DOUBLE_EQ(a.theta, b.theta);
}

TEST(PerceptionOptions, ShippedYamlEqualsStructDefaults) {
  OptionsReader root = OptionsReader::FromFile(COOPNAV_SOURCE_DIR "/config/coopnavd.yaml");
  root.SkipAllExcept("perception");
  OptionsReader section = root.Child("perception");
  const PerceptionOptions o = ReadPerceptionOptions(section);
  ASSERT_NO_THROW(root.Finish());
  const PerceptionOptions d;

  const auto& t = o.track_filter;
  const auto& td = d.track_filter;
  EXPECT_DOUBLE_EQ(t.output_rate_hz, td.output_rate_hz);
  EXPECT_DOUBLE_EQ(t.window_s, td.window_s);
  EXPECT_EQ(t.max_samples_per_track, td.max_samples_per_track);
  EXPECT_EQ(t.min_samples_for_velocity, td.min_samples_for_velocity);
  EXPECT_DOUBLE_EQ(t.min_velocity_span_s, td.min_velocity_span_s);
  EXPECT_DOUBLE_EQ(t.lost_timeout_s, td.lost_timeout_s);
  EXPECT_EQ(t.max_humans, td.max_humans);
  EXPECT_DOUBLE_EQ(t.max_human_speed_mps, td.max_human_speed_mps);
  EXPECT_DOUBLE_EQ(t.jump_tolerance_m, td.jump_tolerance_m);
  EXPECT_EQ(t.jumps_before_reset, td.jumps_before_reset);
  EXPECT_DOUBLE_EQ(t.robot_radius_m, td.robot_radius_m);
  EXPECT_DOUBLE_EQ(t.static_speed_mps, td.static_speed_mps);
  EXPECT_DOUBLE_EQ(t.static_min_duration_s, td.static_min_duration_s);
  EXPECT_DOUBLE_EQ(t.min_radius_m, td.min_radius_m);
  EXPECT_DOUBLE_EQ(t.max_radius_m, td.max_radius_m);
  EXPECT_DOUBLE_EQ(t.turn_rate_smoothing, td.turn_rate_smoothing);

  EXPECT_EQ(o.odometry.capacity, d.odometry.capacity);
  EXPECT_DOUBLE_EQ(o.odometry.max_extrapolation_s, d.odometry.max_extrapolation_s);
  EXPECT_DOUBLE_EQ(o.odometry.max_gap_s, d.odometry.max_gap_s);

  const auto& m = o.obstacle_map;
  const auto& md = d.obstacle_map;
  EXPECT_DOUBLE_EQ(m.resolution_m, md.resolution_m);
  ExpectPoseEq(m.laser_mount_in_base, md.laser_mount_in_base);
  EXPECT_DOUBLE_EQ(m.max_insert_range_m, md.max_insert_range_m);
  EXPECT_EQ(m.clear_on_no_return, md.clear_on_no_return);
  EXPECT_DOUBLE_EQ(m.human_margin_m, md.human_margin_m);
  EXPECT_DOUBLE_EQ(m.max_human_extrapolation_s, md.max_human_extrapolation_s);
  EXPECT_DOUBLE_EQ(m.prob_hit, md.prob_hit);
  EXPECT_DOUBLE_EQ(m.prob_miss, md.prob_miss);
  EXPECT_DOUBLE_EQ(m.clamp_min, md.clamp_min);
  EXPECT_DOUBLE_EQ(m.clamp_max, md.clamp_max);
  EXPECT_DOUBLE_EQ(m.occupancy_threshold, md.occupancy_threshold);
  EXPECT_EQ(m.static_occupied_threshold, md.static_occupied_threshold);
  EXPECT_EQ(m.static_unknown_is_obstacle, md.static_unknown_is_obstacle);
  EXPECT_DOUBLE_EQ(m.shadow_size_m, md.shadow_size_m);
  EXPECT_EQ(m.deskew_beams, md.deskew_beams);

  EXPECT_DOUBLE_EQ(o.local_obstacles.window_half_size_m, d.local_obstacles.window_half_size_m);

  const auto& p = o.prediction;
  const auto& pd = d.prediction;
  EXPECT_EQ(p.mode, pd.mode);
  EXPECT_DOUBLE_EQ(p.horizon_s, pd.horizon_s);
  EXPECT_DOUBLE_EQ(p.dt_s, pd.dt_s);
  EXPECT_DOUBLE_EQ(p.static_speed_mps, pd.static_speed_mps);
  EXPECT_DOUBLE_EQ(p.min_turn_rate_radps, pd.min_turn_rate_radps);
  EXPECT_DOUBLE_EQ(p.turn_time_constant_s, pd.turn_time_constant_s);
  EXPECT_DOUBLE_EQ(p.nominal_speed_mps, pd.nominal_speed_mps);
  EXPECT_DOUBLE_EQ(p.behind_distance_m, pd.behind_distance_m);
  EXPECT_DOUBLE_EQ(p.interaction_range_m, pd.interaction_range_m);
  EXPECT_DOUBLE_EQ(p.facing_angle_rad, pd.facing_angle_rad);
  EXPECT_DOUBLE_EQ(p.confined_width_m, pd.confined_width_m);
  EXPECT_DOUBLE_EQ(p.route_around_robot_within_m, pd.route_around_robot_within_m);
  EXPECT_EQ(p.known_goals.size(), pd.known_goals.size());
  EXPECT_DOUBLE_EQ(p.goal_cone_rad, pd.goal_cone_rad);
  EXPECT_DOUBLE_EQ(p.progress_weight, pd.progress_weight);
  EXPECT_DOUBLE_EQ(p.goal_reached_m, pd.goal_reached_m);
  EXPECT_DOUBLE_EQ(p.external_timeout_s, pd.external_timeout_s);
  EXPECT_DOUBLE_EQ(p.grid.inflation_m, pd.grid.inflation_m);
  EXPECT_EQ(p.grid.occupied_threshold, pd.grid.occupied_threshold);
  EXPECT_EQ(p.grid.unknown_is_obstacle, pd.grid.unknown_is_obstacle);
  EXPECT_EQ(p.grid.max_expansions, pd.grid.max_expansions);
  EXPECT_DOUBLE_EQ(p.grid.goal_search_radius_m, pd.grid.goal_search_radius_m);
}

std::string ErrorsOf(const std::string& yaml_edit_from, const std::string& yaml_edit_to) {
  OptionsReader file = OptionsReader::FromFile(COOPNAV_SOURCE_DIR "/config/coopnavd.yaml");
  YAML::Emitter e;
  e << file.node();
  std::string text = e.c_str();
  const size_t at = text.find(yaml_edit_from);
  EXPECT_NE(at, std::string::npos) << yaml_edit_from;
  if (at != std::string::npos) text.replace(at, yaml_edit_from.size(), yaml_edit_to);
  OptionsReader root = OptionsReader::FromString(text);
  root.SkipAllExcept("perception");
  OptionsReader section = root.Child("perception");
  ReadPerceptionOptions(section);
  try {
    root.Finish();
  } catch (const ConfigError& err) {
    return err.what();
  }
  return "";
}

TEST(PerceptionOptions, ErrorsNameTheKey) {
  EXPECT_NE(ErrorsOf("output_rate_hz: 10", "output_rate_hz: 0")
                .find("perception.track_filter.output_rate_hz"),
            std::string::npos);
  EXPECT_NE(ErrorsOf("mode: auto", "mode: psychic").find("perception.prediction.mode"),
            std::string::npos);
  EXPECT_NE(ErrorsOf("window_s: 0.5", "window_s: 0.1").find("min_velocity_span_s"),
            std::string::npos);
  EXPECT_NE(ErrorsOf("clamp_max: 0.97", "clamp_max: 0.4").find("occupancy_threshold"),
            std::string::npos);
  EXPECT_NE(ErrorsOf("human_margin_m: 0.2", "human_margin_mm: 0.2").find("unknown key"),
            std::string::npos);
  EXPECT_EQ(ErrorsOf("known_goals: []", "known_goals: [{x_m: 1, y_m: 2}]"), "");
}

}  // namespace
}  // namespace coopnav::perception
