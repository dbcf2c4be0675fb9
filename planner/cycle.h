// One planning cycle: choose the humans that get bands, warm-start or initialise the bands,
// keep them on the shared time grid (band.h), run the outer loop (resize, rebuild what changed,
// inner Levenberg-Marquardt iterations) within the cycle's wall-clock budget, and turn the
// first interval of the robot band into a velocity command.
//
// The cost terms are not known here: a BandTermProvider adds them for the current bands
// whenever the structure changes, and updates their per-cycle data every cycle. The planner
// owns the bands, the problem graph and the solver; it never throws and reports a CycleStatus.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "common/geometry.h"
#include "common/status.h"
#include "common/time.h"
#include "planner/band.h"
#include "planner/solver/levenberg_marquardt.h"
#include "planner/solver/problem.h"

namespace coopnav::planner {

// Effort sharing, the paper's "band tightness" (Fig. 6): the ratio of the robot's and the
// humans' weights on their *own* kinodynamic and path terms. A tight band (large weight)
// resists deformation, so the other side gives way. kRude (the human gives way) exists for
// experiments only and must never be deployed.
enum class EffortSharing : uint8_t {
  kRobotTakesLoad = 0,  // default: the robot's band is loose, the humans' tight
  kEqual = 1,
  kRude = 2,
};

// Factors a term provider applies to the weights of the robot's own and the humans' own
// kinodynamic and path terms (not to the social terms).
struct BandWeightScale {
  double robot = 1.0;
  double human = 1.0;
};
constexpr BandWeightScale WeightScaleFor(EffortSharing preset) {
  switch (preset) {
    case EffortSharing::kRobotTakesLoad:
      return {1.0, 5.0};
    case EffortSharing::kEqual:
      return {1.0, 1.0};
    case EffortSharing::kRude:
      return {5.0, 1.0};
  }
  return {1.0, 1.0};
}

// Half width of the robot's lane for pass_right_m: a person predicted farther to the side of a
// robot via-point at that pose's time is not walking towards the robot.
inline constexpr double kPassLaneHalfWidthM = 1.5;
// pass_right_m's choice of side (CooperativeTerms::PassRightShift) and the group bulge
// (CycleOptions::group_pass_right_m): keep right of the people walking towards the
// robot unless passing left of them all is shorter by more than kKeepRightBiasM, each side
// clearing them by the robot's radius + kNominalHumanRadiusM + kPassMarginM.
inline constexpr double kKeepRightBiasM = 0.5;
inline constexpr double kNominalHumanRadiusM = 0.3;
inline constexpr double kPassMarginM = 0.3;
inline double PassClearanceM(double robot_radius_m) {
  return robot_radius_m + kNominalHumanRadiusM + kPassMarginM;
}
// Whether the robot passes right of head-on people whose lines lie from left_most to
// right_most (metres to the right of its path; < 0: left) rather than left of them all.
inline bool KeepsRightOf(double left_most, double right_most, double robot_radius_m) {
  const double clearance = PassClearanceM(robot_radius_m);
  return std::max(0.0, right_most + clearance) <=
         std::max(0.0, clearance - left_most) + kKeepRightBiasM;
}

// A tracked human and its predicted path (times relative to the cycle's stamp).
struct HumanInput {
  int64_t track_id = 0;
  Pose2D pose_in_map;
  std::span<const PredictedSample> predicted_path;
};

struct CycleInput {
  Time stamp;  // when the inputs were valid; the grid's t = 0
  Pose2D robot_pose_in_map;
  bool has_goal = false;
  Pose2D goal_in_map;  // the local goal (from the global plan)
  std::span<const HumanInput> humans;
};

struct VelocityCommand {
  double linear_mps = 0.0;   // forward (+) / backward (-) along the robot's heading
  double angular_rps = 0.0;  // counter-clockwise (+)
};

struct CycleOptions {
  static constexpr int kMaxHumansInBand = 32;  // capacity of the band set (storage is static)

  int max_humans_in_band = 8;  // K nearest humans get bands (issue: no hard cap below this)
  // ... among those within this distance of the robot and not behind it walking away
  // (IsBehindAndLeaving in cycle.cc). A band's intervals are the robot's (one shared time grid),
  // so any person's band pulls the robot's timing: one who had passed and stood 11 m behind held
  // the PR2 at 0.1-0.3 m/s in the corridor, one 14 m ahead delayed its start by 1.5 s. The
  // others are moving obstacles on their predicted paths.
  double human_band_radius_m = 8.0;
  int max_poses = 100;  // per band (capacity)
  // Resizing does not split the robot band beyond this many times the poses a straight drive
  // to the local goal at cruise speed needs (dt_ref apart). Without the cap the band grows to
  // max_poses in a steady state: the time-optimal cost sum dt^2 of a band of duration T over n
  // equal intervals is T^2 / n, so every split weakens it, the band slows, intervals grow past
  // dt_ref + hysteresis and split again (docs/planner_solver.md).
  double reach_pose_factor = 2.0;
  int min_poses = 3;
  double dt_ref_s = 0.3;
  double dt_hysteresis_s = 0.1;
  double min_dt_s = 0.01;  // lower bound on every interval
  int outer_iterations = 4;
  int inner_iterations = 20;  // the paper's 5 is far from converged (config/coopnavd.yaml)
  Duration budget = Duration::FromMilliseconds(50.0);
  double cruise_speed_mps = 0.7;  // spacing of a freshly initialised robot band
  double max_speed_mps = 0.7;
  double max_backward_speed_mps = 0.2;
  double max_angular_speed_rps = 1.2;
  double reinit_goal_moved_m = 1.0;  // re-initialise the robot band when the goal jumps
  // Re-initialise the robot band when its duration exceeds this many times a fresh band's
  // (straight at cruise speed): a warm start that slowed into "retreat and wait" stays in that
  // local minimum after the reason is gone (0: never).
  double reinit_slow_factor = 1.5;
  // When a person walks head-on towards the robot (IsHeadOn in cycle.cc), that person's fresh
  // band, and a fresh robot band, start bulged this far to their right (keep right, both
  // agents): the head-on joint problem is nearly symmetric and otherwise flips sides between
  // re-initialisations. 0 = off
  double keep_right_m = 0.0;
  // Two or more people walking head-on towards the robot with its path through the gap between
  // them, too narrow for it (the open area's pair side by side): when one of them gets a fresh
  // band, the robot band is bulged to the right of the right-hand one's line by this plus that
  // line's offset, where the via-points already are (pass_right_m, cooperative_terms.h).
  // Otherwise the robot stayed between them, the safety terms of the two cancelling, and asked
  // them to split around it. Set by the planner from pass_right_m and the effort share (not a
  // key of its own). 0 = off
  double group_pass_right_m = 0.0;
  double robot_radius_m = 0.3;   // of the footprint's circle, for the gap above
  double human_jump_m = 1.0;     // re-initialise a human band when its track jumps
  double human_horizon_s = 5.0;  // human bands cover their prediction up to this time
  EffortSharing effort_sharing = EffortSharing::kRobotTakesLoad;
  int feasibility_check_poses = 3;  // poses of the robot band checked before commanding
  SolverOptions solver;             // max_iterations is set from inner_iterations
};

// What a term provider sees: the bands, which track each human slot holds, and where each
// variable sits in the problem.
class BandGraph {
 public:
  BandGraph(const BandSet& bands, std::span<const int64_t> human_track_ids,
            std::span<const Problem::BlockId> pose_blocks,
            std::span<const Problem::BlockId> dt_blocks, BandWeightScale weight_scale)
      : bands_(bands),
        ids_(human_track_ids),
        pose_blocks_(pose_blocks),
        dt_blocks_(dt_blocks),
        weight_scale_(weight_scale) {}
  // Effort sharing: multiply the own-band terms' weights of the robot / the humans by these.
  BandWeightScale weight_scale() const { return weight_scale_; }
  const BandSet& bands() const { return bands_; }
  int num_agents() const { return bands_.num_agents(); }
  int num_poses() const { return bands_.num_poses(); }                 // of the grid (robot band)
  int num_poses(int agent) const { return bands_.num_poses(agent); }   // of one band
  int64_t human_track_id(int agent) const { return ids_[agent - 1]; }  // agent >= 1
  Problem::BlockId pose_block(int agent, int i) const {
    return pose_blocks_[static_cast<size_t>(agent) * bands_.max_poses() + i];
  }
  Problem::BlockId dt_block(int i) const { return dt_blocks_[i]; }

 private:
  const BandSet& bands_;
  std::span<const int64_t> ids_;
  std::span<const Problem::BlockId> pose_blocks_;
  std::span<const Problem::BlockId> dt_blocks_;
  BandWeightScale weight_scale_;
};

class BandTermProvider {
 public:
  virtual ~BandTermProvider() = default;
  // After every structure change: add the terms for the current bands (the problem has just
  // been cleared and holds the blocks). May allocate (it is not the steady state).
  virtual void AddTerms(const BandGraph& graph, Problem& problem) = 0;
  // Every cycle, before optimising: update per-cycle data held by the terms (goal, obstacles,
  // measured velocity). Must not allocate.
  virtual void Update(const CycleInput& input, const BandGraph& graph) = 0;
  // Before an inner solve on an unchanged structure: whether the terms' structure should be
  // rebuilt for the current band values (e.g. a pair of bands that came close needs terms it
  // does not have). Must not allocate.
  virtual bool NeedsRebuild(const BandGraph& /*graph*/) const { return false; }
  // After optimising: whether the first `poses` robot poses are free of collisions.
  virtual bool IsFeasible(const BandSet& bands, int poses) const = 0;
};

struct CycleResult {
  CycleStatus status = CycleStatus::kSolverFailure;
  VelocityCommand command;  // zero unless IsUsable(status)
  int humans_in_band = 0;
  int num_poses = 0;
  int outer_iterations = 0;
  int lm_iterations = 0;
  int structure_rebuilds = 0;  // problem graphs rebuilt (term provider's AddTerms)
  // Of those, the ones the solver had to analyse afresh (pattern, AMD, symbolic factorisation):
  // a rebuilt graph identical to a cached structure is not (SolverOptions::structure_cache_size).
  int solver_structure_builds = 0;
  bool reinitialized = false;  // the robot band was initialised afresh this cycle
  double final_cost = 0.0;
  Duration elapsed;
};

class CyclePlanner {
 public:
  // provider and clock must outlive the planner.
  CyclePlanner(const CycleOptions& options, BandTermProvider* provider, const Clock* clock);

  CycleResult Plan(const CycleInput& input);

  const BandSet& bands() const { return bands_; }
  const Problem& problem() const { return problem_; }
  const LevenbergMarquardt& solver() const { return solver_; }

 private:
  int SelectHumans(const CycleInput& input,
                   std::array<int, CycleOptions::kMaxHumansInBand>& out) const;
  // CycleOptions::group_pass_right_m: bulges the robot band right of a head-on group whose
  // gap its path threads.
  void BulgeRightOfAGroup(const CycleInput& input, int count, std::span<const int> selected);
  void RebuildProblem();
  BandGraph Graph() const;
  VelocityCommand CommandFromBand() const;
  // Poses the robot band may be split up to (CycleOptions::reach_pose_factor).
  int ReachPoseCap() const;

  CycleOptions options_;
  BandTermProvider* provider_;
  const Clock* clock_;
  BandSet bands_;
  BandSet previous_;  // scratch copy for re-slotting humans (allocated once)
  Problem problem_;
  LevenbergMarquardt solver_;
  std::vector<int64_t> human_ids_;             // slot a-1 -> track id
  std::vector<Problem::BlockId> pose_blocks_;  // [agent][pose]
  std::vector<Problem::BlockId> dt_blocks_;
  bool have_plan_ = false;
  bool structure_dirty_ = true;
  Time last_stamp_;
  Pose2D last_goal_;
};

}  // namespace coopnav::planner
