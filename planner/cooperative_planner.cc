#include "planner/cooperative_planner.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <string>

#include "planner/robot_command.h"

namespace coopnav::planner {

const char* ToString(EffortPreset preset) {
  switch (preset) {
    case EffortPreset::kRobotTakesLoad:
      return "robot_takes_load";
    case EffortPreset::kEqual:
      return "equal";
    case EffortPreset::kRude:
      return "rude";
  }
  return "unknown";
}

namespace {

// (robot band scale, human band scale) for a preset.
std::pair<double, double> BandScales(EffortPreset preset, double ratio) {
  switch (preset) {
    case EffortPreset::kRobotTakesLoad:
      return {1.0, ratio};
    case EffortPreset::kEqual:
      return {1.0, 1.0};
    case EffortPreset::kRude:
      return {ratio, 1.0};
  }
  return {1.0, 1.0};
}

SolverOptions ReadSolverOptions(OptionsReader& r) {
  SolverOptions o;
  o.gradient_tolerance = r.GetDouble("gradient_tolerance", 0.0, 1.0);
  o.step_tolerance = r.GetDouble("step_tolerance", 0.0, 1.0);
  o.relative_cost_tolerance = r.GetDouble("relative_cost_tolerance", 0.0, 1.0);
  o.initial_damping_factor = r.GetDouble("initial_damping_factor", 1e-12, 1e6);
  o.initial_damping_quantile = r.GetDouble("initial_damping_quantile", 0.5, 1.0);
  o.initial_damping_outlier_ratio = r.GetDouble("initial_damping_outlier_ratio", 1.0, 1e12);
  o.keep_damping = r.GetBool("keep_damping");
  o.line_search_steps = static_cast<int>(r.GetInt("line_search_steps", 0, 20));
  o.linear_solver = r.GetEnum<LinearSolverType>(
      "linear_solver", {{"eigen_simplicial_ldlt", LinearSolverType::kEigenSimplicialLdlt},
                        {"cholmod_simplicial", LinearSolverType::kCholmodSimplicial},
                        {"cholmod_supernodal", LinearSolverType::kCholmodSupernodal},
                        {"envelope_ldlt", LinearSolverType::kEnvelopeLdlt}});
  o.ordering = r.GetEnum<VariableOrdering>(
      "ordering", {{"amd", VariableOrdering::kAmd},
                   {"time_major", VariableOrdering::kTimeMajor},
                   {"agent_major", VariableOrdering::kAgentMajor},
                   {"metis", VariableOrdering::kMetis},
                   {"nested_dissection", VariableOrdering::kNestedDissection},
                   {"amd_intervals_last", VariableOrdering::kAmdIntervalsLast},
                   {"people_first", VariableOrdering::kPeopleFirst},
                   {"auto", VariableOrdering::kAuto}});
  o.structure_cache_size = static_cast<int>(r.GetInt("structure_cache_size", 1, 16));
  return o;
}

CycleOptions ReadCycleOptions(OptionsReader& r) {
  CycleOptions o;
  o.max_humans_in_band =
      static_cast<int>(r.GetInt("max_humans_in_band", 0, CycleOptions::kMaxHumansInBand));
  o.human_band_radius_m = r.GetDouble("human_band_radius_m", 0.5, 1000.0);
  o.max_poses = static_cast<int>(r.GetInt("max_poses", 3, 1000));
  o.min_poses = static_cast<int>(r.GetInt("min_poses", 2, 100));
  o.reach_pose_factor = r.GetDouble("reach_pose_factor", 1.0, 100.0);
  if (o.min_poses > o.max_poses) r.AddError("min_poses", "is above max_poses");
  o.dt_ref_s = r.GetDouble("dt_ref_s", 0.05, 2.0);
  o.dt_hysteresis_s = r.GetDouble("dt_hysteresis_s", 0.0, 1.0);
  if (o.dt_hysteresis_s >= o.dt_ref_s) r.AddError("dt_hysteresis_s", "must be below dt_ref_s");
  o.min_dt_s = r.GetDouble("min_dt_s", 0.001, 1.0);
  if (o.min_dt_s >= o.dt_ref_s - o.dt_hysteresis_s) {
    r.AddError("min_dt_s", "must be below dt_ref_s - dt_hysteresis_s");
  }
  o.outer_iterations = static_cast<int>(r.GetInt("outer_iterations", 1, 50));
  o.inner_iterations = static_cast<int>(r.GetInt("inner_iterations", 1, 200));
  o.budget = Duration::FromMilliseconds(r.GetDouble("budget_ms", 1.0, 1000.0));
  o.cruise_speed_mps = r.GetDouble("cruise_speed_mps", 0.01, 10.0);
  o.reinit_goal_moved_m = r.GetDouble("reinit_goal_moved_m", 0.01, 100.0);
  o.reinit_slow_factor = r.GetDouble("reinit_slow_factor", 0.0, 100.0);
  o.keep_right_m = r.GetDouble("keep_right_m", 0.0, 5.0);
  o.human_jump_m = r.GetDouble("human_jump_m", 0.01, 100.0);
  o.feasibility_check_poses = static_cast<int>(r.GetInt("feasibility_check_poses", 1, 100));
  OptionsReader solver = r.Child("solver");
  o.solver = ReadSolverOptions(solver);
  return o;
}

bool AllFinite(const PlannerInput& input) {
  if (!IsFinite(input.robot_pose_in_map) || !IsFinite(input.robot_velocity_in_base) ||
      !IsFinite(input.goal_in_map)) {
    return false;
  }
  for (const Pose2D& p : input.global_path_in_map) {
    if (!IsFinite(p)) return false;
  }
  for (const Vec2& o : input.obstacles_in_map) {
    if (!IsFinite(o)) return false;
  }
  for (const PlannerHuman& h : input.humans) {
    if (!IsFinite(h.pose_in_map) || !IsFinite(h.velocity_in_map) || !std::isfinite(h.radius_m) ||
        h.radius_m <= 0.0) {
      return false;
    }
  }
  return true;
}

}  // namespace

PlannerOptions ReadPlannerOptions(OptionsReader& r) {
  PlannerOptions o;
  {
    OptionsReader cycle = r.Child("cycle");
    o.cycle = ReadCycleOptions(cycle);
  }
  o.effort = r.GetEnum<EffortPreset>("effort", {{"robot_takes_load", EffortPreset::kRobotTakesLoad},
                                                {"equal", EffortPreset::kEqual},
                                                {"rude", EffortPreset::kRude}});
  o.effort_ratio = r.GetDouble("effort_ratio", 1.0, 1000.0);
  o.local_window_m = r.GetDouble("local_window_m", 0.5, 50.0);
  o.obstacles_per_pose = static_cast<int>(r.GetInt("obstacles_per_pose", 0, 16));
  o.moving_obstacles_per_pose = static_cast<int>(r.GetInt("moving_obstacles_per_pose", 0, 8));
  o.human_pair_relevance_m = r.GetDouble("human_pair_relevance_m", 0.0, 100.0);
  o.human_pair_hysteresis_m = r.GetDouble("human_pair_hysteresis_m", 0.0, 10.0);
  o.human_pair_curvature = r.GetEnum<Problem::Curvature>(
      "human_pair_curvature", {{"auto", Problem::Curvature::kWithinAgentWhenSeparated},
                               {"full", Problem::Curvature::kFull},
                               {"within_person", Problem::Curvature::kWithinAgent}});
  o.obstacle_crossing_radius_m = r.GetDouble("obstacle_crossing_radius_m", 0.0, 1.0);
  o.pass_right_m = r.GetDouble("pass_right_m", 0.0, 2.0);
  o.backward_creep_mps = r.GetDouble("backward_creep_mps", 0.0, 0.5);
  o.max_tracked_humans = static_cast<int>(r.GetInt("max_tracked_humans", 1, 10000));
  o.prediction_horizon_s = r.GetDouble("prediction_horizon_s", 0.5, 30.0);
  o.prediction_samples = static_cast<int>(r.GetInt("prediction_samples", 1, 100));
  OptionsReader terms = r.Child("terms");
  o.terms = ReadTermsOptions(terms);
  return o;
}

CooperativePlanner::CooperativePlanner(const RobotProfile& robot, const PlannerOptions& options,
                                       const Clock* clock)
    : robot_(robot), options_(options), clock_(clock) {
  assert(clock_ != nullptr);
  // The robot's drive, footprint and limits are the profile's.
  const VelocityLimits& l = robot_.limits;
  TermsOptions& t = options_.terms;
  t.robot_model = robot_.drive == DriveType::kOmnidirectional ? RobotDriveModel::kHolonomic
                                                              : RobotDriveModel::kDifferentialDrive;
  t.robot_footprint.radius_m = robot_.footprint.radius_m;
  t.robot_footprint.polygon_m = robot_.footprint.polygon;
  t.robot_footprint.type =
      robot_.footprint.polygon.size() >= 3 ? FootprintType::kPolygon : FootprintType::kCircle;
  t.robot_velocity.max_forward_mps = l.max_forward_mps;
  t.robot_velocity.max_backward_mps = l.max_backward_mps;
  t.robot_velocity.max_lateral_mps = l.max_lateral_mps;
  t.robot_velocity.max_angular_radps = l.max_angular_radps;
  t.robot_acceleration.max_linear_mps2 = l.max_forward_accel_mps2;
  t.robot_acceleration.max_angular_radps2 = l.max_angular_accel_radps2;
  CycleOptions& c = options_.cycle;
  c.max_speed_mps = l.max_forward_mps;
  c.max_backward_speed_mps = l.max_backward_mps;
  c.max_angular_speed_rps = l.max_angular_radps;
  c.cruise_speed_mps = std::min(c.cruise_speed_mps, l.max_forward_mps);

  CooperativeTermsOptions terms_options;
  terms_options.obstacles_per_pose = options_.obstacles_per_pose;
  terms_options.moving_obstacles_per_pose = options_.moving_obstacles_per_pose;
  terms_options.human_pair_relevance_m = options_.human_pair_relevance_m;
  terms_options.human_pair_hysteresis_m = options_.human_pair_hysteresis_m;
  terms_options.human_pair_curvature = options_.human_pair_curvature;
  terms_options.obstacle_crossing_radius_m = options_.obstacle_crossing_radius_m;
  terms_options.pass_right_m = options_.pass_right_m;
  const auto [robot_scale, human_scale] = BandScales(options_.effort, options_.effort_ratio);
  terms_options.robot_band_scale = robot_scale;
  terms_options.human_band_scale = human_scale;
  c.robot_radius_m = robot_.footprint.radius_m;
  c.group_pass_right_m = robot_scale + human_scale > 0.0
                             ? options_.pass_right_m * human_scale / (robot_scale + human_scale)
                             : 0.0;
  terms_ = std::make_unique<CooperativeTerms>(options_.terms, terms_options,
                                              c.max_humans_in_band + 1, c.max_poses);
  cycle_ = std::make_unique<CyclePlanner>(c, terms_.get(), clock_);

  const size_t humans = static_cast<size_t>(options_.max_tracked_humans);
  cycle_humans_.reserve(humans);
  humans_.reserve(humans);
  predictions_.assign(humans * options_.prediction_samples, PredictedSample{});
  local_path_.reserve(1024);
}

CooperativePlanner::~CooperativePlanner() = default;

void CooperativePlanner::SetEffort(EffortPreset preset) {
  options_.effort = preset;
  const auto [robot_scale, human_scale] = BandScales(preset, options_.effort_ratio);
  terms_->SetBandScales(robot_scale, human_scale);
}

void CooperativePlanner::BuildLocalPath(const PlannerInput& input) {
  local_path_.clear();
  const Vec2 robot = input.robot_pose_in_map.Position();
  const std::span<const Pose2D> path = input.global_path_in_map;
  const double window = options_.local_window_m;
  bool reaches_goal = true;
  if (path.size() < 2) {
    // No path (or a single point): straight towards the goal, clipped to the window.
    const Vec2 goal = path.empty() ? input.goal_in_map.Position() : path.front().Position();
    const Vec2 d = goal - robot;
    const double len = d.Norm();
    local_path_.push_back(robot);
    if (len > window) {
      local_path_.push_back(robot + (window / len) * d);
      reaches_goal = false;
    } else {
      local_path_.push_back(goal);
    }
  } else {
    // Start at the point of the path nearest to the robot, then follow it for `window` metres.
    size_t best = 0;
    Vec2 start = path.front().Position();
    double best_d2 = (start - robot).SquaredNorm();
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      const Vec2 a = path[k].Position();
      const Vec2 ab = path[k + 1].Position() - a;
      const double len2 = ab.SquaredNorm();
      const double f = len2 > 1e-12 ? std::clamp((robot - a).Dot(ab) / len2, 0.0, 1.0) : 0.0;
      const Vec2 q = a + f * ab;
      const double d2 = (q - robot).SquaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = k;
        start = q;
      }
    }
    local_path_.push_back(start);
    double remaining = window;
    Vec2 current = start;
    for (size_t k = best + 1; k < path.size(); ++k) {
      const Vec2 next = path[k].Position();
      const double len = (next - current).Norm();
      if (len >= remaining) {
        local_path_.push_back(current + (remaining / std::max(len, 1e-12)) * (next - current));
        reaches_goal = false;
        break;
      }
      remaining -= len;
      local_path_.push_back(next);
      current = next;
    }
  }
  if (reaches_goal) {
    local_goal_ = input.goal_in_map;
    if ((local_path_.back() - local_goal_.Position()).Norm() > 1e-3) {
      local_path_.push_back(local_goal_.Position());
    }
    return;
  }
  const Vec2 end = local_path_.back();
  const Vec2 before = local_path_[local_path_.size() - 2];
  const Vec2 d = end - before;
  local_goal_ = {end.x, end.y,
                 d.SquaredNorm() > 1e-12 ? std::atan2(d.y, d.x) : input.robot_pose_in_map.theta};
}

Twist2D CooperativePlanner::CommandFromBand() const {
  return RobotCommandFromBand(cycle_->bands(),
                              options_.terms.robot_model == RobotDriveModel::kHolonomic,
                              robot_.limits, options_.backward_creep_mps);
}

PlannerOutput CooperativePlanner::Plan(const PlannerInput& input) {
  const Time start = clock_->Now();
  PlannerOutput out;
  try {
    if (!AllFinite(input)) {
      out.status = CycleStatus::kInvalidInput;
      out.elapsed = clock_->Now() - start;
      return out;
    }
    // Humans, each with a predicted path (constant velocity over the horizon if it has none).
    humans_.clear();
    cycle_humans_.clear();
    const int samples = options_.prediction_samples;
    for (size_t k = 0; k < input.humans.size(); ++k) {
      PlannerHuman h = input.humans[k];
      if (h.predicted_path.empty() && !h.is_static &&
          k < static_cast<size_t>(options_.max_tracked_humans)) {
        PredictedSample* out_samples = &predictions_[k * samples];
        for (int s = 0; s < samples; ++s) {
          const double t = options_.prediction_horizon_s * (s + 1) / samples;
          out_samples[s].t_s = t;
          out_samples[s].position = {h.pose_in_map.x + h.velocity_in_map.vx * t,
                                     h.pose_in_map.y + h.velocity_in_map.vy * t};
        }
        h.predicted_path = {out_samples, static_cast<size_t>(samples)};
      }
      humans_.push_back(h);
      cycle_humans_.push_back({static_cast<int64_t>(h.id), h.pose_in_map, h.predicted_path});
    }
    BuildLocalPath(input);

    CooperativeCycleData data;
    data.robot_velocity_in_base = input.robot_velocity_in_base;
    const bool final_goal = (local_goal_.Position() - input.goal_in_map.Position()).Norm() < 1e-6;
    data.goal_speed_mps = final_goal ? 0.0 : options_.cycle.cruise_speed_mps;
    data.local_path_in_map = local_path_;
    data.obstacles_in_map = input.obstacles_in_map;
    data.humans = humans_;
    terms_->SetCycleData(data);

    CycleInput cycle_input;
    cycle_input.stamp = input.stamp;
    cycle_input.robot_pose_in_map = input.robot_pose_in_map;
    cycle_input.has_goal = true;
    cycle_input.goal_in_map = local_goal_;
    cycle_input.humans = cycle_humans_;
    const CycleResult result = cycle_->Plan(cycle_input);
    out.status = result.status;
    out.humans_in_band = result.humans_in_band;
    out.lm_iterations = result.lm_iterations;
    out.solver_structure_builds = result.solver_structure_builds;
    out.final_cost = result.final_cost;
    if (IsUsable(result.status)) out.command_in_base = CommandFromBand();
  } catch (...) {
    // Nothing here is expected to throw (buffers are pre-sized); an allocation failure while
    // growing for an unusually large input must still not leave the planning loop.
    out = PlannerOutput{};
    out.status = CycleStatus::kSolverFailure;
  }
  out.elapsed = clock_->Now() - start;
  return out;
}

void CooperativePlanner::FillPlanMessage(const Header& header, CooperativePlanMsg* out) const {
  out->header = header;
  const BandSet& bands = cycle_->bands();
  const int n = bands.num_poses();
  const bool holonomic = options_.terms.robot_model == RobotDriveModel::kHolonomic;
  out->robot.resize(n);
  double t = 0.0;
  for (int i = 0; i < n; ++i) {
    TrajectoryPointMsg& p = out->robot[i];
    p.pose = bands.pose2d(0, i);
    p.time_from_start = Duration::FromSeconds(t);
    if (i + 1 < n) {
      p.velocity =
          PairVelocityInBase(bands.pose(0, i), bands.pose(0, i + 1), bands.dt_value(i), holonomic);
      t += bands.dt_value(i);
    } else {
      p.velocity = Twist2D{};  // the band's end (the local goal)
    }
  }
  const int humans = n > 0 ? bands.num_agents() - 1 : 0;
  out->humans.resize(humans);
  for (int a = 1; a <= humans; ++a) {
    HumanTrajectoryMsg& h = out->humans[a - 1];
    h.human_id = terms_->band_human_id(a);
    // A human band covers only its prediction horizon: the first num_poses(a) grid poses.
    const int na = bands.num_poses(a);
    h.points.resize(na);
    t = 0.0;
    for (int i = 0; i < na; ++i) {
      TrajectoryPointMsg& p = h.points[i];
      p.pose = bands.pose2d(a, i);
      p.time_from_start = Duration::FromSeconds(t);
      if (i + 1 < na) {
        const double dt = std::max(bands.dt_value(i), 1e-6);
        const double* p0 = bands.pose(a, i);
        const double* p1 = bands.pose(a, i + 1);
        p.velocity = {(p1[0] - p0[0]) / dt, (p1[1] - p0[1]) / dt,
                      NormalizeAngle(p1[2] - p0[2]) / dt};
        t += bands.dt_value(i);
      } else {
        p.velocity = i > 0 ? h.points[i - 1].velocity : Twist2D{};
      }
    }
  }
  // Weighted cost per term name, in order of first appearance.
  const Problem& problem = cycle_->problem();
  size_t used = 0;
  for (Problem::TermId id = 0; id < problem.num_terms(); ++id) {
    const char* name = problem.term(id).term->name();
    size_t k = 0;
    while (k < used && out->costs[k].name != name) ++k;
    if (k == used) {
      if (used < out->costs.size()) {
        out->costs[used].name = name;
        out->costs[used].cost = 0.0;
      } else {
        out->costs.push_back({name, 0.0});
      }
      ++used;
    }
    const double cost = problem.TermCost(id);
    if (std::isfinite(cost)) out->costs[k].cost += cost;
  }
  out->costs.resize(used);
}

}  // namespace coopnav::planner
