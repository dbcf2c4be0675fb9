// The cost terms of the cooperative planner, added to the band graph (planner/cycle.h).
//
// CooperativeTerms is the BandTermProvider of the real planner: from TermsOptions it builds
//   robot band   velocity, acceleration (start / interior / goal), kinematics + forward drive
//                (differential drive) or the holonomic variants, time optimal, via-points along
//                the local part of the global path, obstacle clearance against the nearest
//                `obstacles_per_pose` obstacle points of each pose;
//   human bands  velocity, nominal speed, acceleration (start against the tracked velocity,
//                interior), via-points on the predicted path *at the grid times*, obstacle
//                clearance (nearest points per pose);
//   social       between robot pose i and human pose i, which are at the SAME time because all
//                bands share one time grid (band.h): safety (eq. 4), time to collision (eq. 5),
//                directional (eqs. 6-7, bounded from above), relative velocity and visibility
//                when enabled; human-human safety between every pair of human bands;
//   crowd        humans without a band (beyond the K nearest) are moving obstacles: each robot
//                pose i gets a safety term against the `moving_obstacles_per_pose` nearest of
//                them at time t_i, on their predicted paths (fixed pose blocks owned here). The
//                references drop every human beyond the second.
// Weights go to Problem::AddTerm as given (the graph applies sqrt(weight) to the residual).
//
// Effort sharing (paper Fig. 6): the weights of each band's own kinodynamic and path terms
// (velocity, acceleration, nominal speed, via-points) are multiplied by robot_band_scale and
// human_band_scale; a tighter band moves less, so the looser agent takes the load.
//
// One shared grid means a human band cannot have its own time variables, so the human
// time-optimal term (a term on dt only) would just be a second, larger robot time-optimal term
// on the shared intervals; it is therefore not added. The human's pace is the nominal-speed
// term's job (its poses move along the shared time).
//
// Real time: terms without per-cycle data are shared by every edge; the others (obstacle
// points, via-points, start velocities, radii) are per edge or per human slot, created in
// AddTerms (a structure change, may allocate) and updated in Update (never allocates).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/geometry.h"
#include "planner/band.h"
#include "planner/cycle.h"
#include "planner/social/footprint.h"
#include "planner/solver/problem.h"
#include "planner/solver/term_arena.h"
#include "planner/terms/terms_options.h"

namespace coopnav::planner {

class RobotObstacleTerm;
class HumanObstacleTerm;
class ViaPointTerm;
class HumanRobotSafetyTerm;
class HumanHumanSafetyTerm;
class TtcTerm;
class HumanStartAccelerationTerm;
class HumanNominalSpeedTerm;
class HumanProgressTerm;
class RobotStartAccelerationTerm;
class RobotGoalAccelerationTerm;
class RobotHolonomicBoundaryAccelerationTerm;

// A tracked human as the planner sees it (map frame).
struct PlannerHuman {
  uint64_t id = 0;
  Pose2D pose_in_map;
  Twist2D velocity_in_map;  // vx, vy [m/s] in the map frame, omega [rad/s]
  double radius_m = 0.3;
  bool is_static = false;
  // Their own walking pace [m/s] (perception: FilteredTrack::pace_mps); 0 = not known yet.
  double pace_mps = 0.0;
  std::span<const PredictedSample> predicted_path;  // times after the cycle's stamp
};

struct CooperativeTermsOptions {
  int obstacles_per_pose = 3;         // nearest obstacle points per band pose
  int moving_obstacles_per_pose = 2;  // nearest humans without a band per robot pose
  double robot_band_scale = 1.0;      // effort sharing, see above
  double human_band_scale = 1.0;
  // Human-human pairs: a pair of human bands gets its safety terms only while the two bands
  // come within this surface distance of each other at some common grid time (the terms are
  // zero beyond min_distance + eps, so a far pair adds nothing but fill to the factor: all
  // pairs make every time slice a clique of all humans, the cubic growth in h). A pair with
  // terms keeps them until it is farther than relevance + hysteresis at a rebuild, so the
  // structure does not flap; a pair without terms that comes within the relevance distance
  // asks for a rebuild (NeedsRebuild) before the next inner solve.
  double human_pair_relevance_m = 1.0;
  double human_pair_hysteresis_m = 0.5;
  // How the human-human terms' curvature enters the solver's Gauss-Newton matrix
  // (Problem::Curvature): kWithinAgent leaves their cross-person blocks out, so no two human
  // bands are coupled in the linear system and on the people-first order the factor grows
  // linearly in the number of people instead of cubically; kWithinAgentWhenSeparated does so
  // only where the solver's order is people-first (or a fill-reducing block order), and keeps
  // the exact curvature on the time-major order, where it costs nothing. The cost and gradient
  // are exact in every case.
  Problem::Curvature human_pair_curvature = Problem::Curvature::kFull;
  // Obstacle points lie on surfaces (a wall is a row of cells). A band segment passing within
  // this distance of a point has crossed the surface: from there on the band's poses are behind
  // it (until a segment crosses back, or the pose is clear of every obstacle) and their
  // clearance terms count the depth (human_obstacle_term.h). 0 = off.
  double obstacle_crossing_radius_m = 0.04;
  // Keep right: the robot's via-points move this far to the right of the local path at the
  // poses where a person with a band walks head-on towards the robot (predicted walk and
  // tracked velocity within ~25 degrees of straight against the path) in its lane (within
  // kPassLaneHalfWidthM of the via-point at that pose's time) and has not yet passed it by more
  // than 1 m (fading out by 2 m behind), times the robot's share of the avoidance under the
  // effort preset, h / (r + h) of the band scales (robot_takes_load with ratio 8: 8/9). The
  // head-on encounter is otherwise laterally symmetric: the robot had no reason to move aside
  // before the safety term acted, at the encounter itself, and stopped in the middle. With a
  // person (or several) to the right of the path, the shift is from the right-most one's line;
  // when passing left of them all is shorter by more than kKeepRightBiasM (cycle.h), there is
  // no shift (PassRightShift). A person who once walked head-on in the lane keeps counting as
  // head-on until 2 m behind the robot (the pass commitment, SetCycleData). 0 = off.
  double pass_right_m = 0.45;
};

// Data for one cycle, valid from SetCycleData until the cycle's Plan returns.
struct CooperativeCycleData {
  Twist2D robot_velocity_in_base;
  double goal_speed_mps = 0.0;              // wanted speed at the band's last pose
  std::span<const Vec2> local_path_in_map;  // via-points of the robot band (>= 1 point)
  std::span<const Vec2> obstacles_in_map;
  std::span<const PlannerHuman> humans;  // every tracked human, in band or not
};

class CooperativeTerms final : public BandTermProvider {
 public:
  // robot_model, footprint and robot limits must already be those of the robot (the facade
  // takes them from the RobotProfile). max_agents / max_poses: the band set's capacity.
  CooperativeTerms(const TermsOptions& terms, const CooperativeTermsOptions& options,
                   int max_agents, int max_poses);
  ~CooperativeTerms() override;
  CooperativeTerms(const CooperativeTerms&) = delete;
  CooperativeTerms& operator=(const CooperativeTerms&) = delete;

  // Also updates the pass commitments (PassRightShift): once per cycle.
  void SetCycleData(const CooperativeCycleData& data);
  void SetBandScales(double robot_band_scale, double human_band_scale);

  void AddTerms(const BandGraph& graph, Problem& problem) override;
  void Update(const CycleInput& input, const BandGraph& graph) override;
  bool NeedsRebuild(const BandGraph& graph) const override;
  bool IsFeasible(const BandSet& bands, int poses) const override;

  const TermsOptions& terms_options() const { return terms_; }
  // Track id of human band agent (1..) as of the last Update.
  uint64_t band_human_id(int agent) const { return human_slots_[agent - 1].id; }
  const social::RobotFootprint& footprint() const { return *footprint_; }
  // Human pairs with safety terms in the current structure.
  int num_human_pairs() const { return static_cast<int>(pair_slots_.size()); }

 private:
  struct ObstacleSlot {
    Problem::TermId id = -1;
    int agent = 0;
    int pose = 0;
    RobotObstacleTerm* robot = nullptr;
    HumanObstacleTerm* human = nullptr;
  };
  struct ViaSlot {
    Problem::TermId id = -1;
    int agent = 0;
    int pose = 0;
    ViaPointTerm* term = nullptr;
  };
  struct MovingSlot {
    Problem::TermId id = -1;
    int pose = 0;
    HumanRobotSafetyTerm* term = nullptr;
    double* values = nullptr;  // the fixed pose block this slot reads
  };
  // Per human band slot (agent a = slot + 1): the terms that carry the human's own data.
  struct HumanSlot {
    HumanRobotSafetyTerm* safety = nullptr;
    TtcTerm* ttc = nullptr;
    HumanStartAccelerationTerm* start = nullptr;
    HumanNominalSpeedTerm* nominal = nullptr;
    HumanProgressTerm* progress = nullptr;
    int input_index = -1;  // into data_.humans this cycle
    uint64_t id = 0;       // the track in this slot
    double radius_m = 0.3;
  };
  // Terms whose weight depends on the effort scales, with their base weight.
  struct ScaledTerm {
    Problem::TermId id = -1;
    double base_weight = 0.0;
    bool robot = true;
  };

  template <typename T, typename... Args>
  T* Make(Args&&... args);
  void AddScaled(Problem& problem, const Term* term, double weight, bool robot,
                 std::span<const Problem::BlockId> blocks);
  void AddRobotTerms(const BandGraph& graph, Problem& problem);
  void AddHumanTerms(const BandGraph& graph, Problem& problem, int agent);
  void AddSocialTerms(const BandGraph& graph, Problem& problem, int agent);
  // Where the robot via-point `via` of robot pose `pose` moves for pass_right_m (already times
  // the robot's share): right of the path, or of the line of a person walking towards the robot
  // on its right; {0, 0} when nobody walks towards it (or did: the pass commitment).
  Vec2 PassRightShift(const BandGraph& graph, Vec2 via, int pose, double pass_right_m) const;
  void UpdateObstacles(const BandSet& bands);
  // For every pose of every band: its obstacles_per_pose nearest obstacle points and behind_
  // (CooperativeTermsOptions::obstacle_crossing_radius_m), in one pass over the points.
  void FindNearestObstacles(const BandSet& bands);
  void UpdateMovingObstacles(const BandGraph& graph);
  int FindInput(uint64_t id) const;
  // Walks head-on towards the robot, against the local path's direction `tangent`: tracked
  // velocity towards it at kTowardsMps or more, velocity and predicted walk within ~25 degrees.
  static bool WalksHeadOn(const PlannerHuman& h, Vec2 tangent);
  bool IsPassCommitted(uint64_t id) const;
  // Smallest surface distance of human bands k and l over their common poses 1.. .
  double PairDistance(const BandSet& bands, int k, int l) const;

  TermsOptions terms_;
  CooperativeTermsOptions options_;
  int max_agents_;
  int max_poses_;
  // Footprints shared by pointer by the robot terms (they outlive every term: members here).
  std::unique_ptr<social::RobotFootprint> footprint_;         // obstacle clearance
  std::unique_ptr<social::RobotFootprint> social_footprint_;  // human-robot distances
  CooperativeCycleData data_;
  Problem* problem_ = nullptr;  // the problem the terms were last added to

  // Shared terms (no per-cycle data), created once.
  TermArena shared_;
  const Term* robot_velocity_ = nullptr;
  const Term* robot_acceleration_ = nullptr;
  const Term* kinematics_ = nullptr;
  const Term* forward_drive_ = nullptr;
  const Term* heading_alignment_ = nullptr;  // omnidirectional only
  const Term* robot_time_ = nullptr;
  const Term* human_velocity_ = nullptr;
  const Term* human_acceleration_ = nullptr;
  const Term* directional_ = nullptr;
  const Term* relative_velocity_ = nullptr;
  const Term* passing_speed_ = nullptr;
  const Term* visibility_ = nullptr;
  RobotStartAccelerationTerm* robot_start_ = nullptr;
  RobotGoalAccelerationTerm* robot_goal_ = nullptr;
  RobotHolonomicBoundaryAccelerationTerm* holonomic_start_ = nullptr;
  RobotHolonomicBoundaryAccelerationTerm* holonomic_goal_ = nullptr;

  // Per-structure terms, recreated in AddTerms.
  TermArena owned_;  // storage reused across rebuilds (term_arena.h)
  std::vector<ObstacleSlot> obstacle_slots_;
  std::vector<ViaSlot> via_slots_;
  std::vector<MovingSlot> moving_slots_;
  std::vector<HumanSlot> human_slots_;
  // Pass commitments: the track ids of the people who walked head-on towards the robot in its
  // lane at some cycle and are not yet 2 m behind it. They keep counting for pass_right_m
  // whatever their heading now: a person who follows the proposal (steps aside, slows down)
  // is no longer head-on, and when the shift went with it the robot returned to the path,
  // which was then asked of the people again; in the open area the via-points' shift was on
  // and off from cycle to cycle and the robot threaded between a pair, who split round it
  // (seed 19: 6 cm). Capacity max_agents (reserved, no allocation).
  std::vector<uint64_t> pass_committed_;
  std::vector<uint64_t> pass_committed_next_;
  struct PairSlot {
    HumanHumanSafetyTerm* term = nullptr;
    int agent_k = 0;
    int agent_l = 0;
  };
  std::vector<PairSlot> pair_slots_;
  // [k * max_agents + l]: pair (k, l) has terms in the current structure (sized once).
  std::vector<uint8_t> pair_active_;
  // Track-id pairs (smaller id first) that had terms before the last AddTerms: hysteresis.
  std::vector<std::pair<uint64_t, uint64_t>> active_ids_;
  std::vector<ScaledTerm> scaled_;
  std::vector<double> moving_values_;  // [pose][slot][x, y, theta], sized once
  std::vector<double> grid_times_;     // t_i, sized once
  // Nearest-k scratch, sized once.
  std::vector<int> nearest_index_;
  std::vector<double> nearest_distance_;
  // [agent * max_poses + i]: pose i of the agent's band is behind a surface, and how many nearest
  // obstacle points it has in pose_nearest_ ([(agent * max_poses + i) * obstacles_per_pose + k],
  // nearest first). Sized once.
  std::vector<uint8_t> behind_;
  std::vector<int> pose_nearest_count_;
  std::vector<int> pose_nearest_;
};

// The pace [m/s] the band proposed to a person keeps (HumanNominalSpeedTerm), at most
// nominal_mps:
//   - standing (static, or tracked below 0.1 m/s) with a prediction that stays put: 0;
//   - their pace not known yet (pace_mps 0: perception has not seen them walk a full fit
//     window): nominal_mps. The velocity fit of a person who has just started still averages
//     their standing in, and a cooperative person slows down to the slow pace proposed, which
//     the next cycle measured and proposed again (lockstep door seed 4: 0.28 m/s at the start,
//     then 0.2 m/s for 12 s while the robot went through the door first);
//   - standing, predicted to walk on (waiting for the robot): their pace;
//   - walking: the tracked speed, but not below min_pace_fraction of their pace. Much of a
//     slowing down is our own proposal being followed; their full pace was worse (coopnavd.yaml).
double ProposedPaceMps(const PlannerHuman& human, double nominal_mps, double min_pace_fraction);

// Position on a predicted path at time t after the stamp: linear interpolation from the
// measured position to the first sample and between samples (band.h's convention), and
// beyond the last sample extrapolated with the last segment's velocity.
Vec2 PredictedPositionAt(Vec2 measured, std::span<const PredictedSample> path, double t_s);

// Unit direction of the polyline's segment nearest to p ({1, 0} for fewer than two points).
Vec2 PolylineTangentNear(std::span<const Vec2> polyline, Vec2 p);

}  // namespace coopnav::planner
