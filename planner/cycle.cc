#include "planner/cycle.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace coopnav::planner {

namespace {

SolverOptions InnerSolverOptions(const CycleOptions& options) {
  SolverOptions solver = options.solver;
  solver.max_iterations = options.inner_iterations;
  return solver;
}

bool InputIsValid(const CycleInput& input) {
  if (!IsFinite(input.robot_pose_in_map)) return false;
  if (input.has_goal && !IsFinite(input.goal_in_map)) return false;
  for (const HumanInput& human : input.humans) {
    if (!IsFinite(human.pose_in_map)) return false;
    double last_t = 0.0;
    for (const PredictedSample& s : human.predicted_path) {
      if (!std::isfinite(s.t_s) || !std::isfinite(s.position.x) || !std::isfinite(s.position.y) ||
          s.t_s < last_t) {
        return false;
      }
      last_t = s.t_s;
    }
  }
  return true;
}

// Head-on: the person walks towards the robot and the robot drives towards the person, both
// within ~25 degrees. That is the nearly symmetric case in which the joint problem has almost no
// lateral gradient and re-initialisations flip the passing side; a crossing or overtaking
// person already breaks the symmetry and gets no bias.
bool IsHeadOn(Vec2 robot, Vec2 robot_goal, Vec2 human, Vec2 human_band_end) {
  constexpr double kCosHeadOn = 0.9;
  const Vec2 to_human = human - robot;
  const Vec2 drive = robot_goal - robot;
  const Vec2 walk = human_band_end - human;
  const double d = to_human.Norm();
  if (d < 1e-6 || drive.Norm() < 1e-6 || walk.Norm() < 1e-6) return false;
  return drive.Dot(to_human) > kCosHeadOn * drive.Norm() * d &&
         walk.Dot(to_human) < -kCosHeadOn * walk.Norm() * d;
}

// A person behind the robot (relative to its line to the local goal) whose prediction takes
// them further away: nothing left to negotiate, and a band would still pull the robot's shared
// time intervals towards that person's pace.
bool IsBehindAndLeaving(const CycleInput& input, const HumanInput& human) {
  const Vec2 robot = input.robot_pose_in_map.Position();
  const Vec2 drive = input.goal_in_map.Position() - robot;
  const Vec2 from_robot = human.pose_in_map.Position() - robot;
  if (drive.Dot(from_robot) >= 0.0) return false;
  if (human.predicted_path.empty()) return false;
  const Vec2 end = human.predicted_path.back().position;
  return (end - robot).Norm() >= from_robot.Norm();
}

}  // namespace

CyclePlanner::CyclePlanner(const CycleOptions& options, BandTermProvider* provider,
                           const Clock* clock)
    : options_(options),
      provider_(provider),
      clock_(clock),
      bands_(options.max_humans_in_band + 1, options.max_poses),
      previous_(options.max_humans_in_band + 1, options.max_poses),
      solver_(InnerSolverOptions(options)) {
  assert(provider_ != nullptr && clock_ != nullptr);
  assert(options.max_humans_in_band >= 0 &&
         options.max_humans_in_band <= CycleOptions::kMaxHumansInBand);
  assert(options.min_poses >= 2 && options.max_poses >= options.min_poses);
  human_ids_.reserve(options.max_humans_in_band);
  pose_blocks_.assign(static_cast<size_t>(options.max_humans_in_band + 1) * options.max_poses, -1);
  dt_blocks_.reserve(options.max_poses);
}

int CyclePlanner::SelectHumans(const CycleInput& input,
                               std::array<int, CycleOptions::kMaxHumansInBand>& out) const {
  // The K nearest by distance to the robot: an insertion into a sorted list of at most K,
  // O(N K) and allocation free for any number of tracks. The others are left to the term
  // provider as moving obstacles (it sees every input human in Update).
  const int k_max = options_.max_humans_in_band;
  std::array<double, CycleOptions::kMaxHumansInBand> best_distance{};
  int count = 0;
  const Vec2 robot = input.robot_pose_in_map.Position();
  for (int h = 0; h < static_cast<int>(input.humans.size()); ++h) {
    const double d = (input.humans[h].pose_in_map.Position() - robot).Norm();
    if (d > options_.human_band_radius_m || IsBehindAndLeaving(input, input.humans[h])) continue;
    if (count == k_max && (k_max == 0 || d >= best_distance[count - 1])) continue;
    int pos = count < k_max ? count++ : count - 1;
    while (pos > 0 && best_distance[pos - 1] > d) {
      best_distance[pos] = best_distance[pos - 1];
      out[pos] = out[pos - 1];
      --pos;
    }
    best_distance[pos] = d;
    out[pos] = h;
  }
  // Slots in track-id order: a stable assignment, so a human keeps its band (and warm start)
  // while the set of the K nearest changes around it.
  std::sort(out.begin(), out.begin() + count,
            [&](int a, int b) { return input.humans[a].track_id < input.humans[b].track_id; });
  return count;
}

BandGraph CyclePlanner::Graph() const {
  return BandGraph(bands_, human_ids_, pose_blocks_, dt_blocks_,
                   WeightScaleFor(options_.effort_sharing));
}

void CyclePlanner::RebuildProblem() {
  problem_.Clear();
  dt_blocks_.clear();
  const int n = bands_.num_poses();
  // Block keys give the solver's variable orderings: time index = grid index, shared
  // intervals belong to no agent (-1), so in time-major order dt_i precedes the poses at t_i.
  for (int i = 0; i + 1 < n; ++i) {
    dt_blocks_.push_back(problem_.AddTimeBlock(bands_.dt(i), {-1, i}, options_.min_dt_s));
  }
  for (int a = 0; a < bands_.num_agents(); ++a) {
    for (int i = 0; i < bands_.num_poses(a); ++i) {
      pose_blocks_[static_cast<size_t>(a) * bands_.max_poses() + i] =
          problem_.AddPoseBlock(bands_.pose(a, i), {a, i});
    }
    // Measured start poses are fixed; so is the robot's (local) goal.
    problem_.SetFixed(pose_blocks_[static_cast<size_t>(a) * bands_.max_poses()], true);
  }
  problem_.SetFixed(pose_blocks_[n - 1], true);
  provider_->AddTerms(Graph(), problem_);
  structure_dirty_ = false;
}

int CyclePlanner::ReachPoseCap() const {
  const int n = bands_.num_poses();
  const double distance =
      (bands_.pose2d(0, n - 1).Position() - bands_.pose2d(0, 0).Position()).Norm();
  const double step = std::max(options_.cruise_speed_mps * options_.dt_ref_s, 1e-3);
  const double cap = std::ceil(options_.reach_pose_factor * distance / step) + 1.0;
  return static_cast<int>(std::clamp(cap, static_cast<double>(std::max(options_.min_poses, 2)),
                                     static_cast<double>(options_.max_poses)));
}

VelocityCommand CyclePlanner::CommandFromBand() const {
  const Pose2D p0 = bands_.pose2d(0, 0);
  const Pose2D p1 = bands_.pose2d(0, 1);
  const double dt = std::max(bands_.dt_value(0), 1e-6);
  const Vec2 delta = p1.Position() - p0.Position();
  const double forward = delta.Dot({std::cos(p0.theta), std::sin(p0.theta)});
  VelocityCommand command;
  command.linear_mps = (forward >= 0.0 ? 1.0 : -1.0) * delta.Norm() / dt;
  command.angular_rps = NormalizeAngle(p1.theta - p0.theta) / dt;
  command.linear_mps =
      std::clamp(command.linear_mps, -options_.max_backward_speed_mps, options_.max_speed_mps);
  command.angular_rps = std::clamp(command.angular_rps, -options_.max_angular_speed_rps,
                                   options_.max_angular_speed_rps);
  return command;
}

CycleResult CyclePlanner::Plan(const CycleInput& input) {
  const Time start = clock_->Now();
  CycleResult result;
  auto finish = [&](CycleStatus status) {
    result.status = status;
    if (!IsUsable(status)) result.command = VelocityCommand{};
    result.humans_in_band = bands_.num_agents() - 1;
    result.num_poses = bands_.num_poses();
    result.elapsed = clock_->Now() - start;
    return result;
  };
  if (!InputIsValid(input)) return finish(CycleStatus::kInvalidInput);
  if (!input.has_goal) {
    have_plan_ = false;
    return finish(CycleStatus::kNoGoal);
  }

  // Robot band: warm start (prune what the elapsed time has consumed, pose 0 := measured) or
  // fresh initialisation when there is no usable previous plan or the goal jumped.
  const double elapsed_s = (input.stamp - last_stamp_).Seconds();
  bool reinit = !have_plan_ || (input.goal_in_map.Position() - last_goal_.Position()).Norm() >
                                   options_.reinit_goal_moved_m;
  if (!reinit && options_.reinit_slow_factor > 0.0) {
    const double fresh_s =
        (input.goal_in_map.Position() - input.robot_pose_in_map.Position()).Norm() /
        std::max(options_.cruise_speed_mps, 1e-3);
    reinit = bands_.duration_s() - std::max(elapsed_s, 0.0) >
             options_.reinit_slow_factor * fresh_s + options_.dt_ref_s;
  }
  if (reinit) {
    bands_.InitializeRobot(input.robot_pose_in_map, input.goal_in_map, options_.cruise_speed_mps,
                           options_.dt_ref_s, options_.min_poses);
    structure_dirty_ = true;
    result.reinitialized = true;
    solver_.ResetDamping();  // a new problem: the last cycle's damping says nothing about it
  } else {
    if (elapsed_s > 0.0 &&
        bands_.PrunePassed(elapsed_s, options_.min_poses, input.robot_pose_in_map.Position())) {
      structure_dirty_ = true;
    }
    bands_.SetPose(0, 0, input.robot_pose_in_map);
    bands_.SetPose(0, bands_.num_poses() - 1, input.goal_in_map);
  }

  // Human bands: the K nearest, re-slotted by track id; a human that was already in the band
  // set keeps its (pruned) band, others start from their prediction.
  std::array<int, CycleOptions::kMaxHumansInBand> selected{};
  const int count = SelectHumans(input, selected);
  bool same_humans = count == static_cast<int>(human_ids_.size());
  for (int s = 0; same_humans && s < count; ++s) {
    same_humans = input.humans[selected[s]].track_id == human_ids_[s];
  }
  std::array<bool, CycleOptions::kMaxHumansInBand> fresh{};
  if (!same_humans) {
    previous_ = bands_;  // same capacity: copies into the existing storage
    const int old_count = static_cast<int>(human_ids_.size());
    bands_.SetNumHumans(count);
    for (int s = 0; s < count; ++s) {
      const int64_t id = input.humans[selected[s]].track_id;
      int old_slot = -1;
      for (int o = 0; o < old_count; ++o) {
        if (human_ids_[o] == id) old_slot = o;
      }
      if (old_slot >= 0 && !reinit) {
        bands_.CopyAgentFrom(previous_, old_slot + 1, s + 1);
      } else {
        fresh[s] = true;
      }
    }
    human_ids_.clear();
    for (int s = 0; s < count; ++s) human_ids_.push_back(input.humans[selected[s]].track_id);
    structure_dirty_ = true;
  }
  bool fresh_head_on = false;  // a fresh human band walks head-on towards the robot
  for (int s = 0; s < count; ++s) {
    const HumanInput& human = input.humans[selected[s]];
    const int agent = s + 1;
    const double jump = (human.pose_in_map.Position() - bands_.pose2d(agent, 0).Position()).Norm();
    if (reinit || fresh[s] || jump > options_.human_jump_m) {
      const int before = bands_.num_poses(agent);
      bands_.InitializeHuman(agent, human.pose_in_map, human.predicted_path,
                             options_.human_horizon_s);
      const int m = bands_.num_poses(agent);
      if (IsHeadOn(input.robot_pose_in_map.Position(), input.goal_in_map.Position(),
                   human.pose_in_map.Position(), bands_.pose2d(agent, m - 1).Position())) {
        fresh_head_on = true;
        bands_.BulgeRight(agent, options_.keep_right_m);  // no-op at 0
      }
      if (bands_.num_poses(agent) != before) structure_dirty_ = true;
    } else {
      bands_.SetPose(agent, 0, human.pose_in_map);
      // Pruning shortened the band: extend it along the new prediction to the horizon.
      if (bands_.ExtendHuman(agent, human.predicted_path, options_.human_horizon_s)) {
        structure_dirty_ = true;
      }
      // A standing step's heading from the last cycle (the walk before, or jitter) would hold
      // the shared intervals through the human angular limits (band.h).
      bands_.HoldStandingHumanHeadings(agent);
    }
  }

  if (reinit && fresh_head_on) bands_.BulgeRight(0, options_.keep_right_m);
  if (fresh_head_on && options_.group_pass_right_m > 0.0)
    BulgeRightOfAGroup(input, count, selected);
  if (structure_dirty_) {
    RebuildProblem();
    ++result.structure_rebuilds;
  }
  provider_->Update(input, Graph());
  if (provider_->NeedsRebuild(Graph())) {
    RebuildProblem();
    provider_->Update(input, Graph());
    ++result.structure_rebuilds;
  }

  // Outer loop: resize (every band together, on the shared grid), rebuild if the structure
  // changed, then the inner LM iterations within what is left of the budget.
  bool timed_out = false;
  for (int outer = 0; outer < options_.outer_iterations; ++outer) {
    if (outer > 0) {
      std::array<int, CycleOptions::kMaxHumansInBand + 1> before{};
      for (int a = 0; a < bands_.num_agents(); ++a) before[a] = bands_.num_poses(a);
      if (bands_.Resize(options_.dt_ref_s, options_.dt_hysteresis_s, options_.min_poses,
                        ReachPoseCap())) {
        // Poses moved; the structure changed only if a band's length did (a split and a merge
        // in one pass keep every length: then only the per-pose data is refreshed).
        bool lengths_changed = false;
        for (int a = 0; a < bands_.num_agents(); ++a) {
          lengths_changed = lengths_changed || before[a] != bands_.num_poses(a);
        }
        if (lengths_changed) {
          RebuildProblem();
          ++result.structure_rebuilds;
        }
        provider_->Update(input, Graph());
      }
      // The last inner solve may have moved bands close enough to need new terms.
      if (provider_->NeedsRebuild(Graph())) {
        RebuildProblem();
        provider_->Update(input, Graph());
        ++result.structure_rebuilds;
      }
    }
    const Duration remaining = options_.budget - (clock_->Now() - start);
    if (remaining <= Duration::Zero()) {
      timed_out = true;
      break;
    }
    const SolverSummary summary = solver_.Solve(problem_, *clock_, remaining);
    ++result.outer_iterations;
    result.lm_iterations += summary.iterations;
    if (summary.structure_rebuilt) ++result.solver_structure_builds;
    result.final_cost = summary.final_cost;
    if (summary.status == SolverStatus::kNumericalFailure) {
      have_plan_ = false;  // start afresh next cycle
      return finish(CycleStatus::kSolverFailure);
    }
    if (summary.status == SolverStatus::kTimeout) {
      timed_out = true;
      break;
    }
  }

  have_plan_ = true;
  last_stamp_ = input.stamp;
  last_goal_ = input.goal_in_map;
  result.command = CommandFromBand();
  const int check = std::min(options_.feasibility_check_poses, bands_.num_poses());
  if (!provider_->IsFeasible(bands_, check)) return finish(CycleStatus::kInfeasible);
  return finish(timed_out ? CycleStatus::kTimeout : CycleStatus::kOk);
}

void CyclePlanner::BulgeRightOfAGroup(const CycleInput& input, int count,
                                      std::span<const int> selected) {
  const Vec2 robot = input.robot_pose_in_map.Position();
  const Vec2 drive = input.goal_in_map.Position() - robot;
  const double length = drive.Norm();
  if (length < 1e-6) return;
  const Vec2 right{drive.y / length, -drive.x / length};
  // The nearest head-on people's lines on each side of the robot's, and the outermost ones.
  double nearest_left = -kPassLaneHalfWidthM, nearest_right = kPassLaneHalfWidthM;
  double right_most = 0.0, left_most = 0.0;
  bool left = false, right_side = false;
  for (int s = 0; s < count; ++s) {
    const HumanInput& human = input.humans[selected[s]];
    const Vec2 at = human.pose_in_map.Position();
    // On the person's own prediction: a warm band is bent by the last proposal.
    if (human.predicted_path.empty() ||
        !IsHeadOn(robot, input.goal_in_map.Position(), at, human.predicted_path.back().position)) {
      continue;
    }
    const double lateral = (at - robot).Dot(right);
    if (std::abs(lateral) >= kPassLaneHalfWidthM) continue;
    if (lateral < 0.0) {
      left = true;
      nearest_left = std::max(nearest_left, lateral);
      left_most = std::min(left_most, lateral);
    } else {
      right_side = true;
      nearest_right = std::min(nearest_right, lateral);
      right_most = std::max(right_most, lateral);
    }
  }
  const double clearance = PassClearanceM(options_.robot_radius_m);
  if (!left || !right_side || nearest_right - nearest_left >= 2.0 * clearance) return;
  // Round the group on the side pass_right_m's via-points take.
  if (!KeepsRightOf(left_most, right_most, options_.robot_radius_m)) return;
  // Already right of the group: nothing to do (a band bulged by an earlier fresh band).
  const double offset = right_most + options_.group_pass_right_m;
  for (int i = 0; i < bands_.num_poses(); ++i) {
    if ((bands_.pose2d(0, i).Position() - robot).Dot(right) > offset - 0.1) return;
  }
  bands_.BulgeRight(0, offset);
}

}  // namespace coopnav::planner
