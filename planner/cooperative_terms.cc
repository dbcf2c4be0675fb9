#include "planner/cooperative_terms.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include "planner/terms/directional_term.h"
#include "planner/terms/forward_drive_term.h"
#include "planner/terms/heading_alignment_term.h"
#include "planner/terms/human_acceleration_term.h"
#include "planner/terms/human_human_safety_term.h"
#include "planner/terms/human_nominal_speed_term.h"
#include "planner/terms/human_obstacle_term.h"
#include "planner/terms/human_progress_term.h"
#include "planner/terms/human_robot_safety_term.h"
#include "planner/terms/human_start_acceleration_term.h"
#include "planner/terms/human_velocity_term.h"
#include "planner/terms/kinematics_term.h"
#include "planner/terms/passing_speed_term.h"
#include "planner/terms/relative_velocity_term.h"
#include "planner/terms/robot_acceleration_term.h"
#include "planner/terms/robot_goal_acceleration_term.h"
#include "planner/terms/robot_holonomic_acceleration_term.h"
#include "planner/terms/robot_holonomic_boundary_acceleration_term.h"
#include "planner/terms/robot_holonomic_velocity_term.h"
#include "planner/terms/robot_obstacle_term.h"
#include "planner/terms/robot_start_acceleration_term.h"
#include "planner/terms/robot_velocity_term.h"
#include "planner/terms/time_optimal_term.h"
#include "planner/terms/ttc_term.h"
#include "planner/terms/via_point_term.h"
#include "planner/terms/visibility_term.h"

namespace coopnav::planner {
namespace {

// Below this tracked speed a person counts as standing.
constexpr double kStandingSpeedMps = 0.1;
// A standing person whose prediction ends farther away than this walks on.
constexpr double kMinWalkForDirectionM = 0.5;

// From where the person is to where their prediction ends (zero without one).
Vec2 PredictedWalk(const PlannerHuman& human) {
  return human.predicted_path.empty()
             ? Vec2{}
             : human.predicted_path.back().position - human.pose_in_map.Position();
}

}  // namespace

double ProposedPaceMps(const PlannerHuman& human, double nominal_mps, double min_pace_fraction) {
  const double tracked = std::hypot(human.velocity_in_map.vx, human.velocity_in_map.vy);
  const bool standing = human.is_static || tracked < kStandingSpeedMps;
  if (standing && PredictedWalk(human).Norm() <= kMinWalkForDirectionM) return 0.0;
  if (human.pace_mps <= 0.0) return nominal_mps;
  if (standing) return std::min(nominal_mps, human.pace_mps);
  return std::min(nominal_mps, std::max(tracked, min_pace_fraction * human.pace_mps));
}

Vec2 PredictedPositionAt(Vec2 measured, std::span<const PredictedSample> path, double t_s) {
  if (path.empty() || t_s <= 0.0) return measured;
  if (t_s <= path.front().t_s) {
    const double f = path.front().t_s > 0.0 ? t_s / path.front().t_s : 1.0;
    return measured + f * (path.front().position - measured);
  }
  if (t_s >= path.back().t_s) {
    // Beyond the prediction the person keeps walking at the last predicted velocity (a held
    // point would let the band zig-zag at its nominal pace around it).
    const Vec2 before = path.size() >= 2 ? path[path.size() - 2].position : measured;
    const double t_before = path.size() >= 2 ? path[path.size() - 2].t_s : 0.0;
    const double span = path.back().t_s - t_before;
    if (span <= 1e-9) return path.back().position;
    return path.back().position +
           ((t_s - path.back().t_s) / span) * (path.back().position - before);
  }
  size_t k = 1;
  while (k < path.size() && path[k].t_s < t_s) ++k;
  const PredictedSample& a = path[k - 1];
  const PredictedSample& b = path[k];
  const double f = (t_s - a.t_s) / std::max(b.t_s - a.t_s, 1e-9);
  return a.position + f * (b.position - a.position);
}

// Pass right (PassRightShift): full shift until the person is kPassFullUntilM behind the
// via-point, none from kPassNoneFromM behind: the robot keeps right through the pass and
// returns after it.
constexpr double kPassFullUntilM = -1.0;
constexpr double kPassNoneFromM = -2.0;
constexpr double kTowardsMps = 0.2;  // walking towards the robot at least this fast
constexpr double kCosHeadOn = 0.9;

Vec2 PolylineTangentNear(std::span<const Vec2> polyline, Vec2 p) {
  Vec2 best{1.0, 0.0};
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t k = 1; k < polyline.size(); ++k) {
    const Vec2 a = polyline[k - 1];
    const Vec2 ab = polyline[k] - a;
    const double len2 = ab.SquaredNorm();
    if (len2 < 1e-12) continue;
    const double f = std::clamp((p - a).Dot(ab) / len2, 0.0, 1.0);
    const double d2 = (a + f * ab - p).SquaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = (1.0 / std::sqrt(len2)) * ab;
    }
  }
  return best;
}

CooperativeTerms::CooperativeTerms(const TermsOptions& terms,
                                   const CooperativeTermsOptions& options, int max_agents,
                                   int max_poses)
    : terms_(terms),
      options_(options),
      max_agents_(max_agents),
      max_poses_(max_poses),
      footprint_(
          std::make_unique<social::RobotFootprint>(MakeRobotFootprint(terms.robot_footprint))) {
  assert(options.obstacles_per_pose >= 0 && options.moving_obstacles_per_pose >= 0);
  const double eps = terms_.penalty_epsilon;
  const auto& rv = terms_.robot_velocity;
  const auto& ra = terms_.robot_acceleration;
  if (terms_.robot_model == RobotDriveModel::kHolonomic) {
    robot_velocity_ = Make<RobotHolonomicVelocityTerm>(
        rv.max_forward_mps, rv.max_backward_mps, rv.max_lateral_mps, rv.max_angular_radps, eps);
    robot_acceleration_ =
        Make<RobotHolonomicAccelerationTerm>(ra.max_linear_mps2, ra.max_angular_radps2, eps);
    holonomic_start_ = Make<RobotHolonomicBoundaryAccelerationTerm>(
        RobotHolonomicBoundaryAccelerationTerm::Boundary::kStart, ra.max_linear_mps2,
        ra.max_angular_radps2, eps);
    holonomic_goal_ = Make<RobotHolonomicBoundaryAccelerationTerm>(
        RobotHolonomicBoundaryAccelerationTerm::Boundary::kGoal, ra.max_linear_mps2,
        ra.max_angular_radps2, eps);
    heading_alignment_ = Make<HeadingAlignmentTerm>();
  } else {
    robot_velocity_ =
        Make<RobotVelocityTerm>(rv.max_forward_mps, rv.max_backward_mps, rv.max_angular_radps, eps);
    robot_acceleration_ =
        Make<RobotAccelerationTerm>(ra.max_linear_mps2, ra.max_angular_radps2, eps);
    robot_start_ = Make<RobotStartAccelerationTerm>(ra.max_linear_mps2, ra.max_angular_radps2, eps);
    robot_goal_ = Make<RobotGoalAccelerationTerm>(ra.max_linear_mps2, ra.max_angular_radps2, eps);
    kinematics_ = Make<KinematicsTerm>();
  }
  // Forward drive is a one-sided preference with no tolerance band: eps = 0 (terms engineer).
  // Omnidirectional bases get it too: without it the PR2 backed up to 1.4 m from an oncoming
  // person in the confined corridor (velocity limits alone allow 0.2 m/s backwards).
  forward_drive_ = Make<ForwardDriveTerm>(0.0);
  robot_time_ = Make<TimeOptimalTerm>("robot_time_optimal");
  human_velocity_ = Make<HumanVelocityTerm>(terms_.human_velocity.max_speed_mps,
                                            terms_.human_velocity.max_angular_radps, eps);
  human_acceleration_ = Make<HumanAccelerationTerm>(
      terms_.human_acceleration.max_linear_mps2, terms_.human_acceleration.max_angular_radps2, eps);
  directional_ = Make<DirectionalTerm>(terms_.directional.threshold_per_s, eps);
  relative_velocity_ = Make<RelativeVelocityTerm>(terms_.relative_velocity.threshold, eps);
  {
    const auto& ps = terms_.passing_speed;
    const double far_speed = rv.max_forward_mps;
    passing_speed_ = Make<PassingSpeedTerm>(
        footprint_->circumscribed_radius_m(), terms_.human_radius_m, ps.near_distance_m,
        ps.far_distance_m, std::min(ps.near_speed_mps, far_speed), far_speed, eps);
  }
  visibility_ =
      Make<VisibilityTerm>(terms_.visibility.field_of_view_rad, terms_.visibility.range_m, eps);
  // The shared terms above went to owned_ through Make; keep them for the object's life.
  shared_ = std::move(owned_);

  const int m = options_.moving_obstacles_per_pose;
  moving_values_.assign(static_cast<size_t>(max_poses_) * std::max(m, 1) * 3, 0.0);
  grid_times_.assign(max_poses_, 0.0);
  const int k = std::max({options_.obstacles_per_pose, m, 1});
  nearest_index_.assign(k, -1);
  nearest_distance_.assign(k, 0.0);
  behind_.assign(static_cast<size_t>(max_agents_) * max_poses_, 0);
  pose_nearest_count_.assign(static_cast<size_t>(max_agents_) * max_poses_, 0);
  pose_nearest_.assign(
      static_cast<size_t>(max_agents_) * max_poses_ * std::max(options_.obstacles_per_pose, 1), -1);
  human_slots_.reserve(max_agents_);
  pass_committed_.reserve(max_agents_);
  pass_committed_next_.reserve(max_agents_);
  pair_active_.assign(static_cast<size_t>(max_agents_) * max_agents_, 0);
}

CooperativeTerms::~CooperativeTerms() = default;

template <typename T, typename... Args>
T* CooperativeTerms::Make(Args&&... args) {
  return owned_.New<T>(std::forward<Args>(args)...);
}

void CooperativeTerms::SetCycleData(const CooperativeCycleData& data) {
  data_ = data;
  pass_committed_next_.clear();
  if (options_.pass_right_m > 0.0 && !data_.local_path_in_map.empty()) {
    const Vec2 robot = data_.local_path_in_map.front();
    const Vec2 tangent = PolylineTangentNear(data_.local_path_in_map, robot);
    const Vec2 right{tangent.y, -tangent.x};
    for (const PlannerHuman& h : data_.humans) {
      if (pass_committed_next_.size() == pass_committed_next_.capacity()) break;
      const Vec2 d = h.pose_in_map.Position() - robot;
      const double along = d.Dot(tangent);
      const bool kept = IsPassCommitted(h.id) && along > kPassNoneFromM;
      const bool fresh =
          along > 0.0 && std::abs(d.Dot(right)) <= kPassLaneHalfWidthM && WalksHeadOn(h, tangent);
      if (kept || fresh) pass_committed_next_.push_back(h.id);
    }
  }
  pass_committed_.swap(pass_committed_next_);
}

bool CooperativeTerms::IsPassCommitted(uint64_t id) const {
  return std::find(pass_committed_.begin(), pass_committed_.end(), id) != pass_committed_.end();
}

bool CooperativeTerms::WalksHeadOn(const PlannerHuman& h, Vec2 tangent) {
  const Vec2 v{h.velocity_in_map.vx, h.velocity_in_map.vy};
  if (v.Dot(tangent) > -kTowardsMps) return false;
  // Head-on only: the predicted walk and the tracked velocity within ~25 degrees of straight
  // against the path (as cycle.cc's IsHeadOn). A person crossing or turning has a side
  // already (the door: through it and on to the robot's right; keeping right there, door
  // seeds 1-20: 11 successes instead of 16; on the predicted walk alone 15 but a 1.26 path
  // ratio; with the velocity too 14, path ratio <= 1.12).
  if (!h.predicted_path.empty()) {
    const Vec2 walk = h.predicted_path.back().position - h.pose_in_map.Position();
    if (walk.Dot(tangent) > -kCosHeadOn * walk.Norm()) return false;
  }
  return v.Dot(tangent) <= -kCosHeadOn * v.Norm();
}

void CooperativeTerms::SetBandScales(double robot_band_scale, double human_band_scale) {
  options_.robot_band_scale = robot_band_scale;
  options_.human_band_scale = human_band_scale;
  if (problem_ == nullptr) return;
  for (const ScaledTerm& s : scaled_) {
    problem_->SetWeight(s.id, s.base_weight * (s.robot ? robot_band_scale : human_band_scale));
  }
}

void CooperativeTerms::AddScaled(Problem& problem, const Term* term, double weight, bool robot,
                                 std::span<const Problem::BlockId> blocks) {
  const double scale = robot ? options_.robot_band_scale : options_.human_band_scale;
  const Problem::TermId id = problem.AddTerm(term, weight * scale, blocks);
  scaled_.push_back({id, weight, robot});
}

void CooperativeTerms::AddTerms(const BandGraph& graph, Problem& problem) {
  owned_.Clear();
  obstacle_slots_.clear();
  via_slots_.clear();
  moving_slots_.clear();
  human_slots_.clear();
  pair_slots_.clear();
  scaled_.clear();
  problem_ = &problem;
  AddRobotTerms(graph, problem);
  for (int a = 1; a < graph.num_agents(); ++a) {
    AddHumanTerms(graph, problem, a);
    AddSocialTerms(graph, problem, a);
  }
  const auto& hh = terms_.human_human_safety;
  std::fill(pair_active_.begin(), pair_active_.end(), 0);
  std::vector<std::pair<uint64_t, uint64_t>> active_ids;
  if (hh.enabled) {
    for (int k = 1; k < graph.num_agents(); ++k) {
      for (int l = k + 1; l < graph.num_agents(); ++l) {
        // Only pairs that come near each other (see CooperativeTermsOptions); a pair that had
        // terms keeps them up to the hysteresis.
        const uint64_t ik = human_slots_[k - 1].id;
        const uint64_t il = human_slots_[l - 1].id;
        const std::pair<uint64_t, uint64_t> ids{std::min(ik, il), std::max(ik, il)};
        const bool had =
            std::find(active_ids_.begin(), active_ids_.end(), ids) != active_ids_.end();
        const double limit =
            options_.human_pair_relevance_m + (had ? options_.human_pair_hysteresis_m : 0.0);
        if (PairDistance(graph.bands(), k, l) > limit) continue;
        pair_active_[static_cast<size_t>(k) * max_agents_ + l] = 1;
        active_ids.push_back(ids);
        // Human bands cover only their prediction horizon (band.h): pair where both exist.
        const int n = std::min(graph.bands().num_poses(k), graph.bands().num_poses(l));
        auto* term = Make<HumanHumanSafetyTerm>(terms_.human_radius_m, terms_.human_radius_m,
                                                hh.min_distance_m, terms_.penalty_epsilon);
        pair_slots_.push_back({term, k, l});
        for (int i = 1; i < n; ++i) {
          problem.AddTerm(term, hh.weight, {graph.pose_block(k, i), graph.pose_block(l, i)},
                          options_.human_pair_curvature);
        }
      }
    }
  }
  active_ids_ = std::move(active_ids);
}

double CooperativeTerms::PairDistance(const BandSet& bands, int k, int l) const {
  const int n = std::min(bands.num_poses(k), bands.num_poses(l));
  double best = std::numeric_limits<double>::infinity();
  for (int i = 1; i < n; ++i) {
    const double* pk = bands.pose(k, i);
    const double* pl = bands.pose(l, i);
    best = std::min(best, std::hypot(pk[0] - pl[0], pk[1] - pl[1]));
  }
  return best - human_slots_[k - 1].radius_m - human_slots_[l - 1].radius_m;
}

bool CooperativeTerms::NeedsRebuild(const BandGraph& graph) const {
  if (!terms_.human_human_safety.enabled) return false;
  if (static_cast<int>(human_slots_.size()) + 1 != graph.num_agents()) return false;  // not built
  for (int k = 1; k < graph.num_agents(); ++k) {
    for (int l = k + 1; l < graph.num_agents(); ++l) {
      if (pair_active_[static_cast<size_t>(k) * max_agents_ + l] != 0) continue;
      if (PairDistance(graph.bands(), k, l) <= options_.human_pair_relevance_m) return true;
    }
  }
  return false;
}

void CooperativeTerms::AddRobotTerms(const BandGraph& graph, Problem& problem) {
  const TermsOptions& o = terms_;
  const int n = graph.num_poses();
  const bool holonomic = o.robot_model == RobotDriveModel::kHolonomic;
  for (int i = 0; i + 1 < n; ++i) {
    const Problem::BlockId p = graph.pose_block(0, i);
    const Problem::BlockId q = graph.pose_block(0, i + 1);
    const Problem::BlockId t = graph.dt_block(i);
    if (o.robot_velocity.enabled) {
      const Problem::BlockId b[] = {p, q, t};
      AddScaled(problem, robot_velocity_, o.robot_velocity.weight, true, b);
    }
    if (!holonomic && o.kinematics.enabled)
      problem.AddTerm(kinematics_, o.kinematics.weight, {p, q});
    if (o.forward_drive.enabled) problem.AddTerm(forward_drive_, o.forward_drive.weight, {p, q});
    if (holonomic && o.heading_alignment.enabled) {
      problem.AddTerm(heading_alignment_, o.heading_alignment.weight, {p, q});
    }
    if (o.robot_time_optimal.enabled)
      problem.AddTerm(robot_time_, o.robot_time_optimal.weight, {t});
  }
  if (o.robot_acceleration.enabled && n >= 2) {
    const double w = o.robot_acceleration.weight;
    const Term* start = holonomic ? static_cast<const Term*>(holonomic_start_) : robot_start_;
    const Term* goal = holonomic ? static_cast<const Term*>(holonomic_goal_) : robot_goal_;
    const Problem::BlockId first[] = {graph.pose_block(0, 0), graph.pose_block(0, 1),
                                      graph.dt_block(0)};
    AddScaled(problem, start, w, true, first);
    for (int i = 0; i + 2 < n; ++i) {
      const Problem::BlockId b[] = {graph.pose_block(0, i), graph.pose_block(0, i + 1),
                                    graph.pose_block(0, i + 2), graph.dt_block(i),
                                    graph.dt_block(i + 1)};
      AddScaled(problem, robot_acceleration_, w, true, b);
    }
    if (n >= 3) {
      const Problem::BlockId last[] = {graph.pose_block(0, n - 2), graph.pose_block(0, n - 1),
                                       graph.dt_block(n - 2)};
      AddScaled(problem, goal, w, true, last);
    }
  }
  // Pose 0 (measured) and pose n-1 (the local goal) are fixed: via-points and obstacles only
  // on the poses that can move.
  for (int i = 1; i + 1 < n; ++i) {
    const Problem::BlockId p = graph.pose_block(0, i);
    if (o.robot_via_point.enabled) {
      auto* term = Make<ViaPointTerm>("robot_via_point");
      const Problem::BlockId b[] = {p};
      AddScaled(problem, term, o.robot_via_point.weight, true, b);
      via_slots_.push_back({scaled_.back().id, 0, i, term});
    }
    if (o.robot_obstacle.enabled) {
      for (int k = 0; k < options_.obstacles_per_pose; ++k) {
        auto* term = Make<RobotObstacleTerm>(footprint_.get(), o.robot_obstacle.min_distance_m,
                                             o.robot_obstacle.shape_s, o.penalty_epsilon);
        const Problem::TermId id = problem.AddTerm(term, o.robot_obstacle.weight, {p});
        obstacle_slots_.push_back({id, 0, i, term, nullptr});
      }
    }
    if (o.human_robot_safety.enabled) {
      const int m = options_.moving_obstacles_per_pose;
      for (int s = 0; s < m; ++s) {
        double* values = &moving_values_[(static_cast<size_t>(i) * m + s) * 3];
        const Problem::BlockId crowd = problem.AddPoseBlock(values, {max_agents_ + s, i});
        problem.SetFixed(crowd, true);
        auto* term =
            Make<HumanRobotSafetyTerm>(footprint_.get(), o.human_radius_m,
                                       o.human_robot_safety.min_distance_m, o.penalty_epsilon);
        const Problem::TermId id = problem.AddTerm(term, 0.0, {p, crowd});
        moving_slots_.push_back({id, i, term, values});
      }
    }
  }
}

void CooperativeTerms::AddHumanTerms(const BandGraph& graph, Problem& problem, int agent) {
  const TermsOptions& o = terms_;
  // A human band has only the grid poses within its prediction horizon (band.h).
  const int n = graph.bands().num_poses(agent);
  const double eps = o.penalty_epsilon;
  HumanSlot slot;
  slot.id = static_cast<uint64_t>(graph.human_track_id(agent));
  const int input = FindInput(slot.id);
  slot.radius_m = input >= 0 ? data_.humans[input].radius_m : o.human_radius_m;
  slot.start = Make<HumanStartAccelerationTerm>(o.human_acceleration.max_linear_mps2,
                                                o.human_acceleration.max_angular_radps2, eps);
  slot.nominal = Make<HumanNominalSpeedTerm>(o.human_nominal_speed.nominal_speed_mps);
  slot.progress = Make<HumanProgressTerm>(o.human_progress.max_backward_mps);
  for (int i = 0; i + 1 < n; ++i) {
    const Problem::BlockId b[] = {graph.pose_block(agent, i), graph.pose_block(agent, i + 1),
                                  graph.dt_block(i)};
    if (o.human_velocity.enabled)
      AddScaled(problem, human_velocity_, o.human_velocity.weight, false, b);
    if (o.human_nominal_speed.enabled) {
      AddScaled(problem, slot.nominal, o.human_nominal_speed.weight, false, b);
    }
    if (o.human_progress.enabled) {
      AddScaled(problem, slot.progress, o.human_progress.weight, false, b);
    }
  }
  if (o.human_acceleration.enabled && n >= 2) {
    const double w = o.human_acceleration.weight;
    const Problem::BlockId first[] = {graph.pose_block(agent, 0), graph.pose_block(agent, 1),
                                      graph.dt_block(0)};
    AddScaled(problem, slot.start, w, false, first);
    for (int i = 0; i + 2 < n; ++i) {
      const Problem::BlockId b[] = {graph.pose_block(agent, i), graph.pose_block(agent, i + 1),
                                    graph.pose_block(agent, i + 2), graph.dt_block(i),
                                    graph.dt_block(i + 1)};
      AddScaled(problem, human_acceleration_, w, false, b);
    }
  }
  for (int i = 1; i < n; ++i) {
    const Problem::BlockId p = graph.pose_block(agent, i);
    if (o.human_via_point.enabled) {
      auto* term = Make<ViaPointTerm>("human_via_point");
      const Problem::BlockId b[] = {p};
      AddScaled(problem, term, o.human_via_point.weight, false, b);
      via_slots_.push_back({scaled_.back().id, agent, i, term});
    }
    if (o.human_obstacle.enabled) {
      for (int k = 0; k < options_.obstacles_per_pose; ++k) {
        auto* term = Make<HumanObstacleTerm>(o.human_radius_m, o.human_obstacle.min_distance_m,
                                             o.human_obstacle.shape_s, eps);
        const Problem::TermId id = problem.AddTerm(term, o.human_obstacle.weight, {p});
        obstacle_slots_.push_back({id, agent, i, nullptr, term});
      }
    }
  }
  human_slots_.push_back(slot);
}

void CooperativeTerms::AddSocialTerms(const BandGraph& graph, Problem& problem, int agent) {
  const TermsOptions& o = terms_;
  // Social terms pair robot pose i with human pose i (same time t_i) where the human band has
  // that pose: within its prediction horizon.
  const int n = graph.bands().num_poses(agent);
  const double eps = o.penalty_epsilon;
  HumanSlot& slot = human_slots_[agent - 1];
  if (o.human_robot_safety.enabled) {
    slot.safety = Make<HumanRobotSafetyTerm>(footprint_.get(), o.human_radius_m,
                                             o.human_robot_safety.min_distance_m, eps);
  }
  if (o.time_to_collision.enabled) {
    const auto& t = o.time_to_collision;
    slot.ttc = Make<TtcTerm>(footprint_->circumscribed_radius_m(), o.human_radius_m, t.threshold_s,
                             t.alpha, t.graze_band, eps);
  }
  // Robot pose i and human pose i are at the same time t_i (one shared grid, band.h). The
  // six-block terms read the shared interval dt_i for both agents.
  for (int i = 0; i + 1 < n; ++i) {
    const Problem::BlockId r0 = graph.pose_block(0, i);
    const Problem::BlockId r1 = graph.pose_block(0, i + 1);
    const Problem::BlockId h0 = graph.pose_block(agent, i);
    const Problem::BlockId h1 = graph.pose_block(agent, i + 1);
    const Problem::BlockId t = graph.dt_block(i);
    if (slot.ttc != nullptr)
      problem.AddTerm(slot.ttc, o.time_to_collision.weight, {r0, r1, t, h0, h1, t});
    if (o.directional.enabled)
      problem.AddTerm(directional_, o.directional.weight, {r0, r1, t, h0, h1, t});
    if (o.relative_velocity.enabled) {
      problem.AddTerm(relative_velocity_, o.relative_velocity.weight, {r0, r1, t, h0, h1, t});
    }
    if (o.passing_speed.enabled) {
      problem.AddTerm(passing_speed_, o.passing_speed.weight, {r0, r1, t, h0, h1, t});
    }
  }
  for (int i = 1; i < n; ++i) {
    const Problem::BlockId r = graph.pose_block(0, i);
    const Problem::BlockId h = graph.pose_block(agent, i);
    if (slot.safety != nullptr) problem.AddTerm(slot.safety, o.human_robot_safety.weight, {r, h});
    if (o.visibility.enabled) problem.AddTerm(visibility_, o.visibility.weight, {r, h});
  }
}

int CooperativeTerms::FindInput(uint64_t id) const {
  for (size_t k = 0; k < data_.humans.size(); ++k) {
    if (data_.humans[k].id == id) return static_cast<int>(k);
  }
  return -1;
}

void CooperativeTerms::Update(const CycleInput& /*input*/, const BandGraph& graph) {
  const BandSet& bands = graph.bands();
  const int n = graph.num_poses();
  double t = 0.0;
  for (int i = 0; i < n; ++i) {
    grid_times_[i] = t;
    if (i + 1 < n) t += bands.dt_value(i);
  }

  // Per-human data: radius, tracked start velocity, nominal pace (a standing person's is 0),
  // walking direction.
  for (int a = 1; a < graph.num_agents(); ++a) {
    HumanSlot& slot = human_slots_[a - 1];
    slot.id = static_cast<uint64_t>(graph.human_track_id(a));
    slot.input_index = FindInput(slot.id);
    const PlannerHuman* human = slot.input_index >= 0 ? &data_.humans[slot.input_index] : nullptr;
    const double radius = human != nullptr ? human->radius_m : terms_.human_radius_m;
    slot.radius_m = radius;
    if (slot.safety != nullptr) slot.safety->set_human_radius(radius);
    if (slot.ttc != nullptr) slot.ttc->set_human_radius(radius);
    if (human != nullptr) {
      const Twist2D& v = human->velocity_in_map;
      slot.start->set_start_velocity(std::hypot(v.vx, v.vy), v.omega);
      const double tracked = std::hypot(v.vx, v.vy);
      slot.nominal->set_nominal_speed(
          ProposedPaceMps(*human, terms_.human_nominal_speed.nominal_speed_mps,
                          terms_.human_nominal_speed.min_pace_fraction));
      const Vec2 walk = PredictedWalk(*human);
      const double walk_m = walk.Norm();
      const bool walks_on = walk_m > kMinWalkForDirectionM;
      // The way they are going: walking, their velocity; standing, their prediction's end (a
      // person who stopped for the robot still means to go on); neither, none.
      Vec2 direction{};
      if (!terms_.human_progress.enabled) {
        // the term is not in the problem (shipped off)
      } else if (!human->is_static && tracked >= kStandingSpeedMps) {
        direction = Vec2{v.vx / tracked, v.vy / tracked};
      } else if (!human->is_static && walks_on) {
        direction = (1.0 / walk_m) * walk;
      }
      slot.progress->set_direction(direction);
    }
  }
  for (const PairSlot& pair : pair_slots_) {
    const int ik = human_slots_[pair.agent_k - 1].input_index;
    const int il = human_slots_[pair.agent_l - 1].input_index;
    pair.term->set_radii(ik >= 0 ? data_.humans[ik].radius_m : terms_.human_radius_m,
                         il >= 0 ? data_.humans[il].radius_m : terms_.human_radius_m);
  }

  // Robot boundary velocities: measured now, wanted at the band's end.
  const Twist2D& v0 = data_.robot_velocity_in_base;
  if (robot_start_ != nullptr) robot_start_->set_start_velocity(v0.vx, v0.omega);
  if (robot_goal_ != nullptr) robot_goal_->set_goal_velocity(data_.goal_speed_mps, 0.0);
  if (holonomic_start_ != nullptr) holonomic_start_->set_reference_velocity(v0);
  if (holonomic_goal_ != nullptr)
    holonomic_goal_->set_reference_velocity({data_.goal_speed_mps, 0.0, 0.0});

  // Via-points: the robot's on the local path nearest to each pose (moved right while a person
  // walks towards it, pass_right_m); a human's on its predicted path at the pose's time (it
  // keeps its timing unless the optimiser finds a reason).
  const double scale_sum = options_.robot_band_scale + options_.human_band_scale;
  const double pass_right =
      scale_sum > 0.0 ? options_.pass_right_m * options_.human_band_scale / scale_sum : 0.0;
  for (const ViaSlot& via : via_slots_) {
    const double* p = bands.pose(via.agent, via.pose);
    Vec2 target{p[0], p[1]};
    if (via.agent == 0) {
      target = NearestPointOnPolyline(data_.local_path_in_map, target);
      if (pass_right > 0.0) target = target + PassRightShift(graph, target, via.pose, pass_right);
    } else {
      const int idx = human_slots_[via.agent - 1].input_index;
      if (idx >= 0) {
        const PlannerHuman& h = data_.humans[idx];
        target =
            PredictedPositionAt(h.pose_in_map.Position(), h.predicted_path, grid_times_[via.pose]);
      }
    }
    via.term->set_via_point(target);
  }
  for (const ObstacleSlot& s : obstacle_slots_) {
    if (s.human == nullptr) continue;
    const int idx = human_slots_[s.agent - 1].input_index;
    s.human->set_human_radius(idx >= 0 ? data_.humans[idx].radius_m : terms_.human_radius_m);
  }
  UpdateObstacles(bands);
  UpdateMovingObstacles(graph);
}

Vec2 CooperativeTerms::PassRightShift(const BandGraph& graph, Vec2 via, int pose,
                                      double pass_right_m) const {
  const Vec2 tangent = PolylineTangentNear(data_.local_path_in_map, via);
  const Vec2 right{tangent.y, -tangent.x};
  double fade = 0.0;  // the nearest-to-pass person's (1 until they are by)
  double right_most = -kPassLaneHalfWidthM, left_most = kPassLaneHalfWidthM;
  for (int a = 1; a < graph.num_agents(); ++a) {
    const int idx = human_slots_[a - 1].input_index;
    if (idx < 0) continue;
    const PlannerHuman& h = data_.humans[idx];
    if (!IsPassCommitted(h.id) && !WalksHeadOn(h, tangent)) continue;
    const Vec2 at =
        PredictedPositionAt(h.pose_in_map.Position(), h.predicted_path, grid_times_[pose]);
    const double lateral = (at - via).Dot(right);  // to the right of the path; < 0: left
    if (std::abs(lateral) > kPassLaneHalfWidthM) continue;
    const double along = (at - via).Dot(tangent);
    const double f =
        std::clamp((along - kPassNoneFromM) / (kPassFullUntilM - kPassNoneFromM), 0.0, 1.0);
    if (f <= 0.0) continue;
    fade = std::max(fade, f);
    right_most = std::max(right_most, lateral);
    left_most = std::min(left_most, lateral);
  }
  if (fade <= 0.0) return {};
  // Right of them all or left of them all: the side the robot gets past with the shorter move
  // aside, the right unless the left is shorter by more than kKeepRightBiasM. People already to
  // the right of the path (the refusing person of the open area who took the robot's side, or
  // two side by side straddling the path) are passed on the right of their line, not of the
  // path; people well to the right are passed on the left, with no shift at all (the safety
  // terms move the robot). Before, every such person moved the robot 0.4 m right of the path:
  // into the lane of the right-hand one of a pair, who was then asked to step round it.
  if (!KeepsRightOf(left_most, right_most, terms_.robot_footprint.radius_m)) return {};
  const double shift = fade * (pass_right_m + std::max(0.0, right_most));
  return shift * right;
}

void CooperativeTerms::UpdateObstacles(const BandSet& bands) {
  const int k_max = options_.obstacles_per_pose;
  if (k_max == 0) return;
  const std::span<const Vec2> obstacles = data_.obstacles_in_map;
  FindNearestObstacles(bands);
  // Slots come in groups of k_max consecutive entries per (agent, pose).
  for (size_t g = 0; g + k_max <= obstacle_slots_.size(); g += k_max) {
    const ObstacleSlot& first = obstacle_slots_[g];
    const size_t at = static_cast<size_t>(first.agent) * max_poses_ + first.pose;
    const int count = pose_nearest_count_[at];
    const bool behind = behind_[at] != 0;
    const double weight =
        first.agent == 0 ? terms_.robot_obstacle.weight : terms_.human_obstacle.weight;
    for (int k = 0; k < k_max; ++k) {
      const ObstacleSlot& s = obstacle_slots_[g + k];
      if (k < count) {
        const Vec2 o = obstacles[pose_nearest_[at * k_max + k]];
        if (s.robot != nullptr) s.robot->set_obstacle(o, behind);
        if (s.human != nullptr) s.human->set_obstacle(o, behind);
        problem_->SetWeight(s.id, weight);
      } else {
        problem_->SetWeight(s.id, 0.0);  // fewer obstacles than slots
      }
    }
  }
}

void CooperativeTerms::FindNearestObstacles(const BandSet& bands) {
  const int k_max = options_.obstacles_per_pose;
  const double r_cross = options_.obstacle_crossing_radius_m;
  const std::span<const Vec2> obstacles = data_.obstacles_in_map;
  // Beyond this from every point a pose is clear of them all (its clearance terms are zero on
  // the free side), wherever it came from.
  const double zone =
      std::max({terms_.robot_footprint.radius_m, terms_.human_radius_m, 0.5}) +
      std::max(terms_.robot_obstacle.min_distance_m, terms_.human_obstacle.min_distance_m) +
      terms_.penalty_epsilon;
  for (int a = 0; a < bands.num_agents(); ++a) {
    const size_t base = static_cast<size_t>(a) * max_poses_;
    const int n = bands.num_poses(a);
    for (int i = 0; i < n; ++i) {
      // One pass over the points per pose: its k nearest, and whether the segment from the
      // previous pose passes between two ends within r_cross of one (a crossing: a band that
      // touches the surface at a pose and turns back has not gone through it).
      const double* p1 = bands.pose(a, i);
      const Vec2 to{p1[0], p1[1]};
      const double* p0 = bands.pose(a, i > 0 ? i - 1 : 0);
      const Vec2 from{p0[0], p0[1]};
      const Vec2 seg = to - from;
      const double len2 = seg.SquaredNorm();
      const bool check_crossing = i > 0 && r_cross > 0.0;
      bool crossed = false;
      int count = 0;
      for (int o = 0; o < static_cast<int>(obstacles.size()); ++o) {
        if (check_crossing && !crossed) {
          const Vec2 rel = obstacles[o] - from;
          const double u = len2 > 1e-18 ? std::clamp(rel.Dot(seg) / len2, 0.0, 1.0) : 0.0;
          const Vec2 off = rel - u * seg;
          crossed = u > 1e-9 && u < 1.0 - 1e-9 && off.SquaredNorm() < r_cross * r_cross;
        }
        const double d = (obstacles[o] - to).SquaredNorm();
        if (count == k_max && d >= nearest_distance_[count - 1]) continue;
        int pos = count < k_max ? count++ : count - 1;
        while (pos > 0 && nearest_distance_[pos - 1] > d) {
          nearest_distance_[pos] = nearest_distance_[pos - 1];
          nearest_index_[pos] = nearest_index_[pos - 1];
          --pos;
        }
        nearest_distance_[pos] = d;
        nearest_index_[pos] = o;
      }
      pose_nearest_count_[base + i] = count;
      for (int k = 0; k < count; ++k) pose_nearest_[(base + i) * k_max + k] = nearest_index_[k];
      // The measured pose 0 is free (the agent is there); then the side flips at each crossing,
      // and a pose clear of every point is outside whatever it came through.
      uint8_t behind = i == 0 || r_cross <= 0.0 ? 0 : behind_[base + i - 1];
      if (crossed) behind ^= 1;
      if (count == 0 || nearest_distance_[0] > zone * zone) behind = 0;
      behind_[base + i] = behind;
    }
  }
}

void CooperativeTerms::UpdateMovingObstacles(const BandGraph& graph) {
  const int m = options_.moving_obstacles_per_pose;
  if (m == 0 || moving_slots_.empty()) return;
  const BandSet& bands = graph.bands();
  for (size_t g = 0; g + m <= moving_slots_.size(); g += m) {
    const int i = moving_slots_[g].pose;
    const double* rp = bands.pose(0, i);
    const Vec2 robot{rp[0], rp[1]};
    int count = 0;
    for (int h = 0; h < static_cast<int>(data_.humans.size()); ++h) {
      bool in_band = false;
      for (const HumanSlot& slot : human_slots_) in_band = in_band || slot.input_index == h;
      if (in_band) continue;
      const PlannerHuman& human = data_.humans[h];
      const Vec2 at =
          PredictedPositionAt(human.pose_in_map.Position(), human.predicted_path, grid_times_[i]);
      const double d = (at - robot).SquaredNorm();
      if (count == m && d >= nearest_distance_[count - 1]) continue;
      int pos = count < m ? count++ : count - 1;
      while (pos > 0 && nearest_distance_[pos - 1] > d) {
        nearest_distance_[pos] = nearest_distance_[pos - 1];
        nearest_index_[pos] = nearest_index_[pos - 1];
        --pos;
      }
      nearest_distance_[pos] = d;
      nearest_index_[pos] = h;
    }
    for (int s = 0; s < m; ++s) {
      const MovingSlot& slot = moving_slots_[g + s];
      if (s < count) {
        const PlannerHuman& human = data_.humans[nearest_index_[s]];
        const Vec2 at =
            PredictedPositionAt(human.pose_in_map.Position(), human.predicted_path, grid_times_[i]);
        slot.values[0] = at.x;
        slot.values[1] = at.y;
        slot.values[2] = human.pose_in_map.theta;
        slot.term->set_human_radius(human.radius_m);
        problem_->SetWeight(slot.id, terms_.human_robot_safety.weight);
      } else {
        problem_->SetWeight(slot.id, 0.0);
      }
    }
  }
}

bool CooperativeTerms::IsFeasible(const BandSet& bands, int poses) const {
  // A person in contact with the robot now (their disc overlapping its footprint, not their
  // centre inside it) does not make every plan infeasible: a zero command then keeps the
  // contact for as long as they stand there, and a person who waits for the robot to make room
  // never moves (open area, seed 2: infeasible from 10 s to the 40 s limit, the person 5 cm from
  // the robot's circle, inside its square's corner). The rule is the approach guard's: a plan
  // is infeasible where it brings the robot closer to a person than they are now, or than the
  // standing robot would be to their prediction at that time, and the two overlap. A centre
  // inside the footprint is infeasible whatever the plan: a collision or a tracking fault that
  // no motion of the robot undoes on its own.
  //
  // Obstacles likewise: a surface point inside the footprint by more than kContactDepthM is a
  // collision or a mapping fault and infeasible whatever the plan; a shallower one is contact
  // (the robot grazing a wall, as the measured pose and footprint see it), and a plan that takes
  // the footprint no deeper into any such point is feasible. Before, contact alone made every
  // plan infeasible, the command stayed zero and the robot stood at the wall for good (confined
  // corridor: a square footprint turned 0.3 rad 0.2 m from the wall, 27 s to the time limit).
  constexpr double kContactDepthM = 0.05;
  const int n = std::min(poses, bands.num_poses());
  const double* stopped = bands.pose(0, 0);
  double t = 0.0;
  for (int i = 0; i < n; ++i) {
    const double* rp = bands.pose(0, i);
    for (const Vec2& o : data_.obstacles_in_map) {
      const double d = footprint_->SignedDistance(rp, o, nullptr, nullptr);
      if (d >= 0.0) continue;
      if (d < -kContactDepthM) return false;
      if (i > 0 && d < footprint_->SignedDistance(stopped, o, nullptr, nullptr)) return false;
    }
    // The proposed human bands at the same time, and every human's own prediction.
    for (int a = 1; a < bands.num_agents(); ++a) {
      if (i >= bands.num_poses(a)) continue;  // past this human band's horizon
      const double* hp = bands.pose(a, i);
      const int idx =
          a - 1 < static_cast<int>(human_slots_.size()) ? human_slots_[a - 1].input_index : -1;
      const double radius = idx >= 0 ? data_.humans[idx].radius_m : terms_.human_radius_m;
      const double d = footprint_->SignedDistance(rp, {hp[0], hp[1]}, nullptr, nullptr);
      if (d >= radius) continue;
      const double* h0 = bands.pose(a, 0);
      const double now = footprint_->SignedDistance(stopped, {h0[0], h0[1]}, nullptr, nullptr);
      if (now < 0.0 || d < now) return false;
    }
    for (const PlannerHuman& human : data_.humans) {
      const Vec2 at = PredictedPositionAt(human.pose_in_map.Position(), human.predicted_path, t);
      const double d = footprint_->SignedDistance(rp, at, nullptr, nullptr);
      if (d >= human.radius_m) continue;
      if (d < 0.0 || d < footprint_->SignedDistance(stopped, at, nullptr, nullptr)) return false;
    }
    if (i + 1 < bands.num_poses()) t += bands.dt_value(i);
  }
  return true;
}

}  // namespace coopnav::planner
