// The cooperative planner as the daemon uses it: one call per control cycle with the robot's
// state, the global path, the tracked humans and the obstacle points; returns the velocity
// command, and fills the plan message (the robot band, the band proposed to each human, the
// per-term costs).
//
// Inside: a CyclePlanner (bands on one shared time grid, outer loop, warm start) with the
// CooperativeTerms provider. The facade adds what the cycle does not know about:
//   - the local goal: the part of the global path within `local_window_m` of path length ahead
//     of the robot becomes the robot band's via-points, its end the band's (fixed) last pose;
//   - the robot's limits, drive type and footprint from the RobotProfile (never duplicated in
//     the planner's options);
//   - effort sharing presets (paper Fig. 6);
//   - constant-velocity predictions for humans that come without a predicted path;
//   - the command in the base frame with vy for an omnidirectional robot.
// Plan() never throws, and a steady-state warm-started cycle does not allocate.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"
#include "common/options.h"
#include "common/robot_profile.h"
#include "common/status.h"
#include "common/time.h"
#include "planner/band.h"
#include "planner/cooperative_terms.h"
#include "planner/cycle.h"
#include "planner/terms/terms_options.h"

namespace coopnav::planner {

// Who takes the effort of avoiding a collision (paper Fig. 6): the ratio of the weights of the
// robot band's and the human bands' own kinodynamic and path terms.
//   kRobotTakesLoad  human bands effort_ratio x tighter: the robot moves aside (default)
//   kEqual           same weights
//   kRude            robot band effort_ratio x tighter: expects people to move (never deploy)
enum class EffortPreset { kRobotTakesLoad, kEqual, kRude };
const char* ToString(EffortPreset preset);

struct PlannerOptions {
  // The cycle's limits (max_speed_mps, max_backward_speed_mps, max_angular_speed_rps) are
  // overwritten from the RobotProfile; they are not read from the configuration.
  CycleOptions cycle;
  // robot_model, robot_footprint and the robot velocity / acceleration limits are likewise
  // taken from the RobotProfile.
  TermsOptions terms;
  EffortPreset effort = EffortPreset::kRobotTakesLoad;
  double effort_ratio = 8.0;          // weight ratio of the tight band to the loose one
  double local_window_m = 4.0;        // path length of the global path used as local goal
  int obstacles_per_pose = 3;         // nearest obstacle points with a term, per band pose
  int moving_obstacles_per_pose = 2;  // nearest humans without a band, per robot pose
  // Human-human safety terms only for pairs of bands that come within this surface distance
  // (kept up to + hysteresis); see CooperativeTermsOptions.
  double human_pair_relevance_m = 1.0;
  double human_pair_hysteresis_m = 0.5;
  Problem::Curvature human_pair_curvature =  // see CooperativeTermsOptions
      Problem::Curvature::kWithinAgentWhenSeparated;
  double obstacle_crossing_radius_m = 0.04;  // see CooperativeTermsOptions
  double pass_right_m = 0.45;                // see CooperativeTermsOptions
  // A band that drifts back slower than this on average over its next second is not commanded
  // backwards (vx = 0): the forward-drive preference is a soft (quadratic) penalty, so a band
  // that waits while a person approaches keeps a creep of a few cm/s away from them, which
  // over seconds of waiting adds up. 0 = off.
  double backward_creep_mps = 0.08;
  int max_tracked_humans = 64;        // buffers sized for this many input humans
  double prediction_horizon_s = 5.0;  // constant-velocity prediction when a human has none
  int prediction_samples = 10;
};

// Reads the `planner:` section (the planner: section of config/coopnavd.yaml): keys cycle, effort, terms, ...; every key
// range checked, errors collected in the reader (its root's Finish() throws).
PlannerOptions ReadPlannerOptions(OptionsReader& planner_section);

struct PlannerInput {
  Time stamp;
  Pose2D robot_pose_in_map;
  Twist2D robot_velocity_in_base;
  Pose2D goal_in_map;
  std::span<const Pose2D> global_path_in_map;
  std::span<const PlannerHuman> humans;
  std::span<const Vec2> obstacles_in_map;
};

struct PlannerOutput {
  CycleStatus status = CycleStatus::kSolverFailure;
  Twist2D command_in_base;  // vx, vy (omnidirectional only), omega; zero unless usable
  int humans_in_band = 0;
  int lm_iterations = 0;
  int solver_structure_builds = 0;  // CycleResult::solver_structure_builds
  double final_cost = 0.0;
  Duration elapsed;
};

class CooperativePlanner {
 public:
  // clock must outlive the planner.
  CooperativePlanner(const RobotProfile& robot, const PlannerOptions& options, const Clock* clock);
  ~CooperativePlanner();
  CooperativePlanner(const CooperativePlanner&) = delete;
  CooperativePlanner& operator=(const CooperativePlanner&) = delete;

  PlannerOutput Plan(const PlannerInput& input);

  // The robot band and each human band (time_from_start, velocities: the robot's in its base
  // frame, the humans' in the map frame), plus the weighted cost per term name. Reuses out's
  // capacity.
  void FillPlanMessage(const Header& header, CooperativePlanMsg* out) const;

  // Changes the effort preset between cycles (no structure change).
  void SetEffort(EffortPreset preset);

  const PlannerOptions& options() const { return options_; }  // with the robot's limits applied
  const BandSet& bands() const { return cycle_->bands(); }
  const Problem& problem() const { return cycle_->problem(); }
  const LevenbergMarquardt& solver() const { return cycle_->solver(); }
  // Track id of human band agent (1..humans_in_band).
  uint64_t human_id(int agent) const { return terms_->band_human_id(agent); }
  // The local goal and path of the last cycle.
  const Pose2D& local_goal() const { return local_goal_; }
  std::span<const Vec2> local_path() const { return local_path_; }

 private:
  void BuildLocalPath(const PlannerInput& input);
  Twist2D CommandFromBand() const;

  RobotProfile robot_;
  PlannerOptions options_;
  const Clock* clock_;
  std::unique_ptr<CooperativeTerms> terms_;
  std::unique_ptr<CyclePlanner> cycle_;

  // Buffers sized once.
  std::vector<HumanInput> cycle_humans_;
  std::vector<PlannerHuman> humans_;  // input humans, with a prediction where they had none
  std::vector<PredictedSample> predictions_;  // [human][sample] for humans without a path
  std::vector<Vec2> local_path_;
  Pose2D local_goal_;
};

}  // namespace coopnav::planner
