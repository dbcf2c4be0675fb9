#include "planner/terms/terms_options.h"

#include <utility>

namespace coopnav::planner {
namespace {

constexpr double kMaxWeight = 1e4;

void ReadEnabledWeight(OptionsReader& r, bool* enabled, double* weight) {
  *enabled = r.GetBool("enabled");
  *weight = r.GetDouble("weight", 0.0, kMaxWeight);
}

WeightOptions ReadWeight(OptionsReader& parent, const std::string& key) {
  OptionsReader r = parent.Child(key);
  WeightOptions o;
  ReadEnabledWeight(r, &o.enabled, &o.weight);
  return o;
}

TermsOptions::Acceleration ReadAcceleration(OptionsReader& parent, const std::string& key) {
  OptionsReader r = parent.Child(key);
  TermsOptions::Acceleration o;
  ReadEnabledWeight(r, &o.enabled, &o.weight);
  o.max_linear_mps2 = r.GetDouble("max_linear_mps2", 0.01, 10.0);
  o.max_angular_radps2 = r.GetDouble("max_angular_radps2", 0.01, 20.0);
  return o;
}

TermsOptions::Obstacle ReadObstacle(OptionsReader& parent, const std::string& key) {
  OptionsReader r = parent.Child(key);
  TermsOptions::Obstacle o;
  ReadEnabledWeight(r, &o.enabled, &o.weight);
  o.min_distance_m = r.GetDouble("min_distance_m", 0.0, 5.0);
  o.shape_s = r.GetDouble("shape_s", 0.0, 100.0);
  return o;
}

TermsOptions::Safety ReadSafety(OptionsReader& parent, const std::string& key) {
  OptionsReader r = parent.Child(key);
  TermsOptions::Safety o;
  ReadEnabledWeight(r, &o.enabled, &o.weight);
  o.min_distance_m = r.GetDouble("min_distance_m", 0.0, 5.0);
  return o;
}

}  // namespace

TermsOptions ReadTermsOptions(OptionsReader& reader) {
  TermsOptions o;
  o.penalty_epsilon = reader.GetDouble("penalty_epsilon", 0.0, 0.5);
  o.human_radius_m = reader.GetDouble("human_radius_m", 0.05, 2.0);

  // The robot's drive model, footprint and velocity / acceleration limits are the robot
  // profile's (common/robot_profile.h); CooperativePlanner fills them in. Only the weights are
  // planner configuration.
  {
    OptionsReader r = reader.Child("robot_velocity");
    ReadEnabledWeight(r, &o.robot_velocity.enabled, &o.robot_velocity.weight);
  }
  {
    OptionsReader r = reader.Child("robot_acceleration");
    ReadEnabledWeight(r, &o.robot_acceleration.enabled, &o.robot_acceleration.weight);
  }
  o.kinematics = ReadWeight(reader, "kinematics");
  o.forward_drive = ReadWeight(reader, "forward_drive");
  o.heading_alignment = ReadWeight(reader, "heading_alignment");
  o.robot_time_optimal = ReadWeight(reader, "robot_time_optimal");
  o.robot_via_point = ReadWeight(reader, "robot_via_point");
  o.robot_obstacle = ReadObstacle(reader, "robot_obstacle");

  {
    OptionsReader r = reader.Child("human_velocity");
    auto& v = o.human_velocity;
    ReadEnabledWeight(r, &v.enabled, &v.weight);
    v.max_speed_mps = r.GetDouble("max_speed_mps", 0.01, 10.0);
    v.max_angular_radps = r.GetDouble("max_angular_radps", 0.01, 20.0);
  }
  {
    OptionsReader r = reader.Child("human_nominal_speed");
    auto& v = o.human_nominal_speed;
    ReadEnabledWeight(r, &v.enabled, &v.weight);
    v.nominal_speed_mps = r.GetDouble("nominal_speed_mps", 0.0, 10.0);
    if (v.nominal_speed_mps > o.human_velocity.max_speed_mps) {
      r.AddError("nominal_speed_mps", "is above human_velocity.max_speed_mps");
    }
    v.min_pace_fraction = r.GetDouble("min_pace_fraction", 0.0, 1.0);
  }
  {
    OptionsReader r = reader.Child("human_progress");
    auto& v = o.human_progress;
    ReadEnabledWeight(r, &v.enabled, &v.weight);
    v.max_backward_mps = r.GetDouble("max_backward_mps", 0.0, 10.0);
  }
  o.human_acceleration = ReadAcceleration(reader, "human_acceleration");
  o.human_time_optimal = ReadWeight(reader, "human_time_optimal");
  o.human_via_point = ReadWeight(reader, "human_via_point");
  o.human_obstacle = ReadObstacle(reader, "human_obstacle");

  o.human_robot_safety = ReadSafety(reader, "human_robot_safety");
  o.human_human_safety = ReadSafety(reader, "human_human_safety");
  {
    OptionsReader r = reader.Child("time_to_collision");
    auto& v = o.time_to_collision;
    ReadEnabledWeight(r, &v.enabled, &v.weight);
    v.threshold_s = r.GetDouble("threshold_s", 0.1, 60.0);
    v.alpha = r.GetDouble("alpha", 0.0, 100.0);
    v.graze_band = r.GetDouble("graze_band", 0.0, 1.0);
  }
  {
    OptionsReader r = reader.Child("directional");
    auto& v = o.directional;
    ReadEnabledWeight(r, &v.enabled, &v.weight);
    v.threshold_per_s = r.GetDouble("threshold_per_s", 0.0, 100.0);
  }
  {
    OptionsReader r = reader.Child("relative_velocity");
    auto& v = o.relative_velocity;
    ReadEnabledWeight(r, &v.enabled, &v.weight);
    v.threshold = r.GetDouble("threshold", 0.0, 100.0);
  }
  {
    OptionsReader r = reader.Child("passing_speed");
    auto& v = o.passing_speed;
    ReadEnabledWeight(r, &v.enabled, &v.weight);
    v.near_distance_m = r.GetDouble("near_distance_m", 0.0, 10.0);
    v.far_distance_m = r.GetDouble("far_distance_m", 0.0, 20.0);
    v.near_speed_mps = r.GetDouble("near_speed_mps", 0.0, 10.0);
    if (v.far_distance_m <= v.near_distance_m) {
      r.AddError("far_distance_m", "must be greater than near_distance_m");
    }
  }
  {
    OptionsReader r = reader.Child("visibility");
    auto& v = o.visibility;
    ReadEnabledWeight(r, &v.enabled, &v.weight);
    v.field_of_view_rad = r.GetDouble("field_of_view_rad", 0.1, 6.283185307179586);
    v.range_m = r.GetDouble("range_m", 0.1, 50.0);
  }
  return o;
}

social::RobotFootprint MakeRobotFootprint(const RobotFootprintOptions& options) {
  if (options.type == FootprintType::kPolygon) {
    return social::RobotFootprint::Polygon(options.polygon_m);
  }
  return social::RobotFootprint::Circle(options.radius_m);
}

}  // namespace coopnav::planner
