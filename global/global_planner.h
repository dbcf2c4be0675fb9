// The global planner: OMPL on the costmap (static map + inflation + static humans).
//
// Why R² and not SE2: the robot is treated as a disc (its inscribed radius is the costmap's
// collision test), so validity depends on position only; heading and kinematics are the local
// planner's job (the cooperative band optimiser deforms this path). Planning in SE2 would add a
// dimension the collision test ignores, slow every sampling planner down and, with an SE2 metric,
// make "path length" mix metres and radians. Headings are assigned afterwards along the path
// tangent, the goal's own heading on the last via-point.
//
// Objective: J = integral over the path of (1 + cost_weight * c(s)) ds, c = costmap cost / 252 in
// [0, 1]: path length plus the integrated inflation and human cost. Every motion's cost is computed
// exactly per grid cell; the Euclidean length is the (admissible) heuristic, so Informed RRT*
// and BIT* sample from the path-length informed set, which contains every better path.
//
// Unreachable goals: before sampling, start and goal cells are checked for 4-connectivity over
// traversable cells (an exact statement for our collision test: a segment is valid iff all cells
// it crosses are, and consecutive crossed cells share an edge). Disconnected -> kUnreachable,
// immediately, never a timeout dressed as a path. A connected goal OMPL fails to reach in its
// budget is kNoSolutionInTime and carries no path.
//
// Not real-time code: it allocates per plan (the daemon runs it in a worker thread). It spawns no
// threads itself, except that OMPL's PRM* runs a solution-checking helper thread inside solve().
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/geometry.h"
#include "common/messages.h"
#include "common/status.h"
#include "global/costmap.h"
#include "global/human_costs.h"

namespace coopnav::global {

enum class PlannerType : uint8_t {
  kRrtConnect,       // first solution only, not optimising; fastest
  kRrtStar,
  kInformedRrtStar,
  kBitStar,
  kPrmStar,
};

std::string_view ToString(PlannerType type);

struct OmplPlannerOptions {
  // PRM* by default: on office-like maps it is the only one of these that reliably finds the
  // right door within ~60 ms (bench_global), and it reuses its roadmap between queries.
  PlannerType planner = PlannerType::kPrmStar;
  // Wall-clock budget for OMPL's solve() (simplification has its own below).
  double time_budget_s = 0.06;
  // Also stop solve() after this many evaluations: state and motion collision
  // checks plus edge-cost evaluations (0 = no limit). A budget in work
  // rather than time: with a fixed random_seed the result no longer depends on machine load
  // (tests, replays). The time budget still applies.
  uint64_t max_evaluations = 0;
  // Stop optimising planners at their first solution (the cost-threshold trick).
  bool stop_at_first_solution = false;
  // Maximum edge length of tree planners, m; 0 = OMPL's default (20 % of the map's extent).
  double range_m = 0.0;
  // Objective J = integral (1 + cost_weight * cost/252) ds; 0 plans for length only.
  double cost_weight = 1.0;
  // PRM* only: keep the roadmap between plans while the costmap (map, humans) and these options
  // are unchanged, so later queries on the same static map start from a grown roadmap (PRM is a
  // multi-query planner). Any costmap change discards it (edge validity and costs would be stale).
  bool reuse_roadmap = true;
  // Once a kept roadmap has this many vertices it stops growing: queries then stop at the first
  // (shortest-in-roadmap) solution, which bounds query time; BoundRoadmap() rebuilds a roadmap
  // that queries grew past 1.25 x this, which bounds memory (about 3-4 kB per vertex: PRM*
  // connects each to ~4 ln(n) neighbours) on a long-running robot.
  uint32_t roadmap_max_vertices = 10000;
  // A roadmap's quality depends on its density, its memory on its size: with a non-zero value the
  // cap is also at most this many vertices per m² of the map's traversable area (at least 200),
  // so a small map keeps a small roadmap of the same density. 0 = roadmap_max_vertices only.
  double roadmap_vertices_per_m2 = 2.0;
  // SetMap() grows a kept PRM* roadmap for this long (WarmUp), s; 0 = the first query is cold.
  double warmup_time_s = 1.0;
  // Shortcut / reduce vertices (OMPL PathSimplifier, objective-aware) for up to simplify_time_s.
  bool simplify = true;
  double simplify_time_s = 0.02;
  // B-spline smoothing of the simplified path (validity-checked by OMPL).
  bool smooth = true;
  // Spacing of the output via-points along the path, m.
  double via_point_spacing_m = 0.25;
  // OMPL's process-wide RNG seed, applied once before the first plan; 0 = OMPL's random seed.
  uint32_t random_seed = 0;
};

enum class GlobalPlanStatus : uint8_t {
  kOk,
  kNoMap,             // SetMap was never called
  kInvalidInput,      // NaN / inf in start or goal
  kStartOffMap,
  kGoalOffMap,
  kStartInCollision,  // in an obstacle, its inflation's inscribed zone or a person's body zone
  kGoalInCollision,
  kUnreachable,       // proved: start and goal are in different free-space components
  kNoSolutionInTime,  // reachable, but OMPL found no exact solution within the budget
  kPlannerError,      // OMPL reported a setup error or an invalid result
};

std::string_view ToString(GlobalPlanStatus status);
// How the daemon's cycle reports a plan outcome.
CycleStatus ToCycleStatus(GlobalPlanStatus status);

struct GlobalPlanResult {
  GlobalPlanStatus status = GlobalPlanStatus::kNoMap;
  std::string message;              // human-readable detail (which cell, which budget)
  std::vector<Pose2D> via_points;   // resampled path with headings, empty unless kOk
  std::vector<Vec2> waypoints;      // the simplified/smoothed polyline (before resampling)
  double length_m = 0.0;
  double objective = 0.0;           // J of `waypoints`
  double solve_time_s = 0.0;        // OMPL solve()
  uint64_t evaluations = 0;    // collision checks + edge costs in solve()
  double total_time_s = 0.0;        // everything in Plan()
  bool ok() const { return status == GlobalPlanStatus::kOk; }
};

class GlobalPlanner {
 public:
  GlobalPlanner(const CostmapOptions& costmap_options, const HumanCostOptions& human_options,
                const OmplPlannerOptions& planner_options);
  ~GlobalPlanner();
  GlobalPlanner(const GlobalPlanner&) = delete;
  GlobalPlanner& operator=(const GlobalPlanner&) = delete;

  // Start-up or map change: rebuilds the static costmap layer, then WarmUp(warmup_time_s).
  // Returns an error message (empty on success) for an unusable grid. Humans set before are
  // painted again.
  std::string SetMap(const OccupancyGridMsg& map);
  // The humans known at planning time; only those flagged static add costs.
  void SetHumans(std::span<const PlanningHuman> humans);

  GlobalPlanResult Plan(const Pose2D& start_in_map, const Pose2D& goal_in_map);

  // PRM* with reuse_roadmap only (otherwise a no-op): grows the roadmap for `seconds` so that the
  // first query after start-up or a map change is not a cold one. Start-up code.
  void WarmUp(double seconds);

  bool has_map() const { return has_map_; }
  const Costmap& costmap() const { return costmap_; }
  const OmplPlannerOptions& options() const { return planner_options_; }
  // Vertices of the kept PRM* roadmap (0 when none is kept).
  size_t roadmap_vertices() const;
  // The vertex cap in force for this map: roadmap_max_vertices, lowered by
  // roadmap_vertices_per_m2 times the traversable area.
  size_t roadmap_cap() const;
  // Keeps the roadmap's memory bounded on a long-running robot: queries on a full roadmap still
  // add their start, goal and the samples up to their first solution, so a kept roadmap past
  // 1.25 x roadmap_cap() is dropped and regrown to the cap (WarmUp(warmup_time_s); cold
  // when that is 0). Returns whether it rebuilt. Not cheap (up to warmup_time_s): call it after
  // a plan's result is out (GlobalPlanWorker does).
  bool BoundRoadmap();
  void set_planner_options(const OmplPlannerOptions& options);

 private:
  struct Ompl;  // OMPL objects, kept out of this header
  // Labels 4-connected traversable cells (recomputed when the costmap changes).
  void UpdateComponents();

  CostmapOptions costmap_options_;
  HumanCostOptions human_options_;
  OmplPlannerOptions planner_options_;
  Costmap costmap_;
  bool has_map_ = false;
  double traversable_area_m2_ = 0.0;  // static layer, at SetMap
  std::vector<PlanningHuman> humans_;
  std::vector<int32_t> component_;
  uint64_t component_version_ = ~0ull;
  std::unique_ptr<Ompl> ompl_;
};

}  // namespace coopnav::global
