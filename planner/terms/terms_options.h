// Options of every optimiser cost term: enabled flag, weight (gamma in paper eq. 1; the graph
// multiplies each residual by sqrt(weight)) and the term's thresholds. Defaults are those of
// the `planner.terms` section of the planner: section of config/coopnavd.yaml (planner-formulas.md,
// "Default values seen in reference configurations"; where the table gives a range the chosen value
// is stated in the yaml). robot_model, robot_footprint and the robot's velocity / acceleration
// limits are not configuration of the planner: CooperativePlanner sets them from the RobotProfile.
// The graph builds each term from its own sub-struct (never passes the whole struct to a term).
#pragma once

#include <vector>

#include "common/geometry.h"
#include "common/options.h"
#include "planner/social/footprint.h"

namespace coopnav::planner {

enum class RobotDriveModel { kDifferentialDrive, kHolonomic };
enum class FootprintType { kCircle, kPolygon };

struct RobotFootprintOptions {
  FootprintType type = FootprintType::kCircle;
  double radius_m = 0.34;       // circle radius (circular PR2 footprint)
  std::vector<Vec2> polygon_m;  // polygon vertices in the robot frame (type polygon only)
  friend bool operator==(const RobotFootprintOptions&, const RobotFootprintOptions&) = default;
};

// A term with no parameter besides its weight.
struct WeightOptions {
  bool enabled = true;
  double weight = 1.0;
  friend bool operator==(const WeightOptions&, const WeightOptions&) = default;
};

struct TermsOptions {
  double penalty_epsilon = 0.05;  // eps of every hinge (0.01-0.1 in known configs)
  RobotDriveModel robot_model = RobotDriveModel::kDifferentialDrive;
  RobotFootprintOptions robot_footprint;
  double human_radius_m = 0.3;  // disc of every human (0.2-0.35 seen; 0.3 most common)

  // ---- robot band ----
  struct RobotVelocity {
    bool enabled = true;
    double weight = 2.0;
    double max_forward_mps = 0.7;
    double max_backward_mps = 0.4;
    double max_lateral_mps = 0.4;  // holonomic model only
    double max_angular_radps = 1.2;
    friend bool operator==(const RobotVelocity&, const RobotVelocity&) = default;
  } robot_velocity;
  struct Acceleration {
    bool enabled = true;
    double weight = 1.0;
    double max_linear_mps2 = 0.3;
    double max_angular_radps2 = 0.4;
    friend bool operator==(const Acceleration&, const Acceleration&) = default;
  } robot_acceleration;
  WeightOptions kinematics{true, 1000.0};       // differential drive only
  WeightOptions forward_drive{true, 1000.0};    // every drive; hinge eps is 0
  WeightOptions heading_alignment{true, 20.0};  // omnidirectional only
  WeightOptions robot_time_optimal{true, 1.0};
  WeightOptions robot_via_point{true, 1.0};
  struct Obstacle {
    bool enabled = true;
    double weight = 50.0;
    double min_distance_m = 0.2;
    double shape_s = 1.0;  // S of paper eq. 3 (0: plain hinge)
    friend bool operator==(const Obstacle&, const Obstacle&) = default;
  } robot_obstacle;

  // ---- human bands ----
  struct HumanVelocity {
    bool enabled = true;
    double weight = 2.0;
    double max_speed_mps = 1.3;
    double max_angular_radps = 1.1;
    friend bool operator==(const HumanVelocity&, const HumanVelocity&) = default;
  } human_velocity;
  struct NominalSpeed {
    bool enabled = true;
    double weight = 1.0;
    double nominal_speed_mps = 1.1;
    // A person seen walking at their own pace (perception's FilteredTrack::pace_mps) who has
    // slowed down is proposed at least this fraction of it (cooperative_terms.cc).
    double min_pace_fraction = 0.5;
    friend bool operator==(const NominalSpeed&, const NominalSpeed&) = default;
  } human_nominal_speed;
  // The proposal does not send a person back the way they came (human_progress_term.h).
  struct HumanProgress {
    bool enabled = false;
    double weight = 30.0;
    double max_backward_mps = 0.0;
    friend bool operator==(const HumanProgress&, const HumanProgress&) = default;
  } human_progress;
  Acceleration human_acceleration{true, 1.0, 0.6, 0.8};
  WeightOptions human_time_optimal{true, 3.0};
  WeightOptions human_via_point{true, 1.0};
  Obstacle human_obstacle{true, 30.0, 0.2, 0.0};

  // ---- social ----
  struct Safety {
    bool enabled = true;
    double weight = 20.0;
    double min_distance_m = 0.6;
    friend bool operator==(const Safety&, const Safety&) = default;
  } human_robot_safety{true, 200.0,
                       0.6};  // weight tuned, see the planner: section of config/coopnavd.yaml
  Safety human_human_safety{true, 20.0, 0.2};
  struct TimeToCollision {
    bool enabled = true;
    double weight = 20.0;
    double threshold_s = 5.0;  // tau
    double alpha = 1.0;
    double graze_band = 0.1;  // taper near grazing passes (ttc_term.h); 0: printed eq. 5
    friend bool operator==(const TimeToCollision&, const TimeToCollision&) = default;
  } time_to_collision;
  struct Directional {
    bool enabled = true;
    double weight = 20.0;
    double threshold_per_s =
        1.0;  // tuned for the corrected sign, see the planner: section of config/coopnavd.yaml
    friend bool operator==(const Directional&, const Directional&) = default;
  } directional;
  struct RelativeVelocity {
    bool enabled = false;
    double weight = 20.0;
    double threshold = 1.5;
    friend bool operator==(const RelativeVelocity&, const RelativeVelocity&) = default;
  } relative_velocity;
  // Speed and separation (passing_speed_term.h): the robot's speed limit falls from its
  // forward limit (the profile's, filled in by CooperativePlanner) beyond far_distance_m to
  // near_speed_mps within near_distance_m of a person (surface distances).
  struct PassingSpeed {
    bool enabled = true;
    double weight = 20.0;
    double near_distance_m = 0.45;
    double far_distance_m = 1.2;
    double near_speed_mps = 0.3;
    friend bool operator==(const PassingSpeed&, const PassingSpeed&) = default;
  } passing_speed;
  struct Visibility {
    bool enabled = false;
    double weight = 10.0;
    double field_of_view_rad = 2.0943951023931953;  // 120 degrees
    double range_m = 3.0;
    friend bool operator==(const Visibility&, const Visibility&) = default;
  } visibility;

  friend bool operator==(const TermsOptions&, const TermsOptions&) = default;
};

// Reads every key of the terms section (`planner.terms` in the planner: section of
// config/coopnavd.yaml) from `reader`, range checking each value; errors are collected in the
// reader (its root's Finish() throws).
TermsOptions ReadTermsOptions(OptionsReader& reader);

// The footprint object the robot terms share.
social::RobotFootprint MakeRobotFootprint(const RobotFootprintOptions& options);

}  // namespace coopnav::planner
