#include "global/global_planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <utility>

#include "global/path_utils.h"

namespace coopnav::global {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::string_view ToString(PlannerType type) {
  switch (type) {
    case PlannerType::kRrtConnect: return "rrt_connect";
    case PlannerType::kRrtStar: return "rrt_star";
    case PlannerType::kInformedRrtStar: return "informed_rrt_star";
    case PlannerType::kBitStar: return "bit_star";
    case PlannerType::kPrmStar: return "prm_star";
  }
  return "unknown";
}

std::string_view ToString(GlobalPlanStatus status) {
  switch (status) {
    case GlobalPlanStatus::kOk: return "ok";
    case GlobalPlanStatus::kNoMap: return "no_map";
    case GlobalPlanStatus::kInvalidInput: return "invalid_input";
    case GlobalPlanStatus::kStartOffMap: return "start_off_map";
    case GlobalPlanStatus::kGoalOffMap: return "goal_off_map";
    case GlobalPlanStatus::kStartInCollision: return "start_in_collision";
    case GlobalPlanStatus::kGoalInCollision: return "goal_in_collision";
    case GlobalPlanStatus::kUnreachable: return "unreachable";
    case GlobalPlanStatus::kNoSolutionInTime: return "no_solution_in_time";
    case GlobalPlanStatus::kPlannerError: return "planner_error";
  }
  return "unknown";
}

CycleStatus ToCycleStatus(GlobalPlanStatus status) {
  switch (status) {
    case GlobalPlanStatus::kOk: return CycleStatus::kOk;
    case GlobalPlanStatus::kNoMap:
    case GlobalPlanStatus::kInvalidInput:
    case GlobalPlanStatus::kStartOffMap:
    case GlobalPlanStatus::kGoalOffMap: return CycleStatus::kInvalidInput;
    case GlobalPlanStatus::kStartInCollision:
    case GlobalPlanStatus::kGoalInCollision: return CycleStatus::kInfeasible;
    case GlobalPlanStatus::kUnreachable:
    case GlobalPlanStatus::kNoSolutionInTime: return CycleStatus::kNoPath;
    case GlobalPlanStatus::kPlannerError: return CycleStatus::kSolverFailure;
  }
  return CycleStatus::kSolverFailure;
}

namespace {

Vec2 ToVec2(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1]};
}

// Work done (collision checks of states and motions, edge-cost evaluations), for the work budget. Atomic: PRM* calls OMPL from
// a helper thread too.
using CheckCounter = std::atomic<uint64_t>;

class CostmapValidityChecker final : public ob::StateValidityChecker {
 public:
  CostmapValidityChecker(const ob::SpaceInformationPtr& si, const Costmap* costmap,
                         CheckCounter* checks)
      : ob::StateValidityChecker(si), costmap_(costmap), checks_(checks) {}
  bool isValid(const ob::State* state) const override {
    checks_->fetch_add(1, std::memory_order_relaxed);
    return costmap_->IsTraversable(ToVec2(state));
  }

 private:
  const Costmap* costmap_;
  CheckCounter* checks_;
};

// Exact per-cell segment check instead of OMPL's sampled DiscreteMotionValidator: no thin wall is
// ever jumped, and no resolution fraction to tune per map size.
class CostmapMotionValidator final : public ob::MotionValidator {
 public:
  CostmapMotionValidator(const ob::SpaceInformationPtr& si, const Costmap* costmap,
                         CheckCounter* checks)
      : ob::MotionValidator(si), costmap_(costmap), checks_(checks) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    checks_->fetch_add(1, std::memory_order_relaxed);
    const bool ok = costmap_->SegmentTraversable(ToVec2(s1), ToVec2(s2));
    if (ok) {
      ++valid_;
    } else {
      ++invalid_;
    }
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    checks_->fetch_add(1, std::memory_order_relaxed);
    double fraction = 1.0;
    const bool ok = costmap_->SegmentTraversable(ToVec2(s1), ToVec2(s2), &fraction);
    if (!ok) {
      if (last_valid.first != nullptr) {
        si_->getStateSpace()->interpolate(s1, s2, fraction, last_valid.first);
      }
      last_valid.second = fraction;
      ++invalid_;
    } else {
      ++valid_;
    }
    return ok;
  }

 private:
  const Costmap* costmap_;
  CheckCounter* checks_;
};

class CostmapObjective final : public ob::OptimizationObjective {
 public:
  CostmapObjective(const ob::SpaceInformationPtr& si, const Costmap* costmap, double cost_weight,
                   CheckCounter* evaluations)
      : ob::OptimizationObjective(si),
        costmap_(costmap),
        cost_weight_(cost_weight),
        evaluations_(evaluations) {
    description_ = "length + weighted costmap integral";
    setCostToGoHeuristic(&ob::goalRegionCostToGo);
  }
  // Costs live on motions only (a state has no length).
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    evaluations_->fetch_add(1, std::memory_order_relaxed);
    const Vec2 a = ToVec2(s1);
    const Vec2 b = ToVec2(s2);
    double cost = (b - a).Norm();
    if (cost_weight_ > 0.0) cost += cost_weight_ * costmap_->SegmentCostIntegral(a, b);
    return ob::Cost(cost);
  }
  // Admissible: cost >= length.
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost((ToVec2(s2) - ToVec2(s1)).Norm());
  }
  // Any path of cost <= c has length <= c, so the path-length informed set contains all better
  // paths: sampling it is correct for this objective too.
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& problem,
                                                   unsigned int max_calls) const override {
    return std::make_shared<ob::PathLengthDirectInfSampler>(problem, max_calls);
  }

 private:
  const Costmap* costmap_;
  double cost_weight_;
  CheckCounter* evaluations_;
};

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

struct GlobalPlanner::Ompl {
  std::shared_ptr<ob::RealVectorStateSpace> space;
  ob::SpaceInformationPtr si;
  CheckCounter checks{0};
  // The PRM* planner and objective kept between plans (reuse_roadmap), and the costmap version
  // their roadmap was built on.
  ob::PlannerPtr kept_planner;
  std::shared_ptr<ob::OptimizationObjective> kept_objective;
  uint64_t kept_version = 0;
};

size_t GlobalPlanner::roadmap_vertices() const {
  if (!ompl_ || !ompl_->kept_planner) return 0;
  return ompl_->kept_planner->as<og::PRM>()->milestoneCount();
}

size_t GlobalPlanner::roadmap_cap() const {
  const OmplPlannerOptions& o = planner_options_;
  size_t cap = o.roadmap_max_vertices;
  if (o.roadmap_vertices_per_m2 > 0.0) {
    constexpr size_t kMinVertices = 200;  // below that even an empty room's roadmap is sparse
    const auto by_area = static_cast<size_t>(std::ceil(o.roadmap_vertices_per_m2 * traversable_area_m2_));
    cap = std::min(cap, std::max(kMinVertices, by_area));
  }
  return cap;
}

bool GlobalPlanner::BoundRoadmap() {
  const size_t cap = roadmap_cap();
  if (roadmap_vertices() <= cap + cap / 4) return false;
  ompl_->kept_planner.reset();
  ompl_->kept_objective.reset();
  WarmUp(planner_options_.warmup_time_s);
  return true;
}

void GlobalPlanner::set_planner_options(const OmplPlannerOptions& options) {
  planner_options_ = options;
  if (ompl_) {
    ompl_->kept_planner.reset();
    ompl_->kept_objective.reset();
  }
}

GlobalPlanner::GlobalPlanner(const CostmapOptions& costmap_options,
                             const HumanCostOptions& human_options,
                             const OmplPlannerOptions& planner_options)
    : costmap_options_(costmap_options),
      human_options_(human_options),
      planner_options_(planner_options) {
  // OMPL seeds every random number generator it creates from one process-wide seed generator.
  // Reseeding it here makes the generators this planner creates from now on (its planners', its
  // samplers') follow from the seed alone, so a second planner in the same process (the next run
  // of a `coopnav eval` batch) plans as it would in a process of its own: with the seed set once
  // per process, a batch's runs depended on the runs before them. OMPL reports an error when it
  // is reseeded after drawing numbers (generators created earlier keep their sequence); ours are
  // all created after this, so the message is not shown.
  if (planner_options.random_seed != 0) {
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(planner_options.random_seed);
    ompl::msg::setLogLevel(level);
  }
}

GlobalPlanner::~GlobalPlanner() = default;

std::string GlobalPlanner::SetMap(const OccupancyGridMsg& map) {
  const std::string error = ValidateGrid(map);
  if (!error.empty()) return error;
  costmap_ = Costmap(map, costmap_options_);
  has_map_ = true;
  size_t traversable = 0;
  for (int y = 0; y < costmap_.height(); ++y) {
    for (int x = 0; x < costmap_.width(); ++x) traversable += costmap_.static_cost(x, y) < kInscribedCost;
  }
  traversable_area_m2_ =
      static_cast<double>(traversable) * costmap_.resolution_m() * costmap_.resolution_m();
  PaintStaticHumans(humans_, human_options_, costmap_);

  ompl_ = std::make_unique<Ompl>();
  ompl_->space = std::make_shared<ob::RealVectorStateSpace>(2);
  Vec2 lo;
  Vec2 hi;
  costmap_.Bounds(lo, hi);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, lo.x);
  bounds.setLow(1, lo.y);
  bounds.setHigh(0, hi.x);
  bounds.setHigh(1, hi.y);
  ompl_->space->setBounds(bounds);
  ompl_->si = std::make_shared<ob::SpaceInformation>(ompl_->space);
  ompl_->si->setStateValidityChecker(
      std::make_shared<CostmapValidityChecker>(ompl_->si, &costmap_, &ompl_->checks));
  ompl_->si->setMotionValidator(
      std::make_shared<CostmapMotionValidator>(ompl_->si, &costmap_, &ompl_->checks));
  ompl_->si->setup();
  WarmUp(planner_options_.warmup_time_s);
  return {};
}

namespace {

// What PaintStaticHumans paints: the static people with a finite pose, by pose and radius.
bool SamePaintedHumans(std::span<const PlanningHuman> a, std::span<const PlanningHuman> b) {
  auto painted = [](const PlanningHuman& h) { return h.is_static && IsFinite(h.track.pose); };
  auto ia = a.begin();
  auto ib = b.begin();
  while (true) {
    while (ia != a.end() && !painted(*ia)) ++ia;
    while (ib != b.end() && !painted(*ib)) ++ib;
    if (ia == a.end() || ib == b.end()) return ia == a.end() && ib == b.end();
    if (!(ia->track.pose == ib->track.pose) || ia->track.radius_m != ib->track.radius_m) {
      return false;
    }
    ++ia;
    ++ib;
  }
}

}  // namespace

void GlobalPlanner::SetHumans(std::span<const PlanningHuman> humans) {
  // Repainting bumps the costmap version, which discards the kept PRM* roadmap. The daemon
  // hands its people over every 0.2 s; moving people paint nothing, so without this check every
  // hand-over threw the roadmap away and the next plan rebuilt it from scratch (tens of MB of
  // graph allocated and freed every plan, and no roadmap reuse at all).
  const bool repaint = !SamePaintedHumans(humans_, humans);
  humans_.assign(humans.begin(), humans.end());
  if (has_map_ && repaint) PaintStaticHumans(humans_, human_options_, costmap_);
}

void GlobalPlanner::UpdateComponents() {
  if (component_version_ == costmap_.version() && !component_.empty()) return;
  const int w = costmap_.width();
  const int h = costmap_.height();
  component_.assign(static_cast<size_t>(w) * h, -1);
  const std::vector<uint8_t>& cost = costmap_.combined();
  std::vector<int32_t> stack;
  int32_t label = 0;
  for (size_t seed = 0; seed < component_.size(); ++seed) {
    if (component_[seed] >= 0 || cost[seed] >= kInscribedCost) continue;
    component_[seed] = label;
    stack.push_back(static_cast<int32_t>(seed));
    while (!stack.empty()) {
      const int32_t i = stack.back();
      stack.pop_back();
      const int x = i % w;
      const int y = i / w;
      const int32_t neighbours[4] = {x > 0 ? i - 1 : -1, x + 1 < w ? i + 1 : -1,
                                     y > 0 ? i - w : -1, y + 1 < h ? i + w : -1};
      for (int32_t n : neighbours) {
        if (n < 0 || component_[n] >= 0 || cost[n] >= kInscribedCost) continue;
        component_[n] = label;
        stack.push_back(n);
      }
    }
    ++label;
  }
  component_version_ = costmap_.version();
}

void GlobalPlanner::WarmUp(double seconds) {
  const OmplPlannerOptions& o = planner_options_;
  if (!has_map_ || o.planner != PlannerType::kPrmStar || !o.reuse_roadmap || seconds <= 0.0) return;
  if (!(ompl_->kept_planner && ompl_->kept_version == costmap_.version())) {
    auto objective =
        std::make_shared<CostmapObjective>(ompl_->si, &costmap_, o.cost_weight, &ompl_->checks);
    // PRM takes its objective from the problem at setup(); a problem without start and goal is
    // enough for that, the query comes with Plan().
    auto problem = std::make_shared<ob::ProblemDefinition>(ompl_->si);
    problem->setOptimizationObjective(objective);
    auto planner = std::make_shared<og::PRMstar>(ompl_->si);
    planner->setProblemDefinition(problem);
    planner->setup();
    ompl_->kept_planner = planner;
    ompl_->kept_objective = objective;
    ompl_->kept_version = costmap_.version();
  }
  // Up to the vertex cap: a full roadmap stops growing (see roadmap_max_vertices).
  const og::PRM* prm = ompl_->kept_planner->as<og::PRM>();
  const unsigned long cap = roadmap_cap();
  ompl_->kept_planner->as<og::PRM>()->growRoadmap(ob::plannerOrTerminationCondition(
      ob::timedPlannerTerminationCondition(seconds),
      ob::PlannerTerminationCondition([prm, cap] { return prm->milestoneCount() >= cap; })));
}

GlobalPlanResult GlobalPlanner::Plan(const Pose2D& start, const Pose2D& goal) {
  const auto t0 = std::chrono::steady_clock::now();
  GlobalPlanResult result;
  auto fail = [&](GlobalPlanStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.total_time_s = SecondsSince(t0);
    return result;
  };
  auto where = [](const Pose2D& p) {
    return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
  };
  if (!has_map_) return fail(GlobalPlanStatus::kNoMap, "no map set");
  if (!IsFinite(start)) return fail(GlobalPlanStatus::kInvalidInput, "start is not finite");
  if (!IsFinite(goal)) return fail(GlobalPlanStatus::kInvalidInput, "goal is not finite");
  int sx = 0, sy = 0, gx = 0, gy = 0;
  if (!costmap_.WorldToCell(start.Position(), sx, sy)) {
    return fail(GlobalPlanStatus::kStartOffMap, "start " + where(start) + " is off the map");
  }
  if (!costmap_.WorldToCell(goal.Position(), gx, gy)) {
    return fail(GlobalPlanStatus::kGoalOffMap, "goal " + where(goal) + " is off the map");
  }
  if (costmap_.cost(sx, sy) >= kInscribedCost) {
    return fail(GlobalPlanStatus::kStartInCollision,
                "start " + where(start) + " is in collision (cost " +
                    std::to_string(costmap_.cost(sx, sy)) + ")");
  }
  if (costmap_.cost(gx, gy) >= kInscribedCost) {
    return fail(GlobalPlanStatus::kGoalInCollision,
                "goal " + where(goal) + " is in collision (cost " +
                    std::to_string(costmap_.cost(gx, gy)) + ")");
  }
  UpdateComponents();
  if (component_[costmap_.Index(sx, sy)] != component_[costmap_.Index(gx, gy)]) {
    return fail(GlobalPlanStatus::kUnreachable,
                "goal " + where(goal) + " is not connected to start " + where(start) +
                    " through free space");
  }

  const OmplPlannerOptions& o = planner_options_;
  const ob::SpaceInformationPtr& si = ompl_->si;
  const bool reuse = o.planner == PlannerType::kPrmStar && o.reuse_roadmap;
  const bool have_kept = reuse && ompl_->kept_planner && ompl_->kept_version == costmap_.version();
  std::shared_ptr<ob::OptimizationObjective> objective =
      have_kept ? ompl_->kept_objective
                : std::make_shared<CostmapObjective>(si, &costmap_, o.cost_weight, &ompl_->checks);
  // Optimising planners ignore an exact-solution termination condition: an infinite cost
  // threshold makes the first solution "good enough". (0, the default, is never reached.)
  const bool roadmap_full =
      have_kept && ompl_->kept_planner->as<og::PRM>()->milestoneCount() >= roadmap_cap();
  objective->setCostThreshold(ob::Cost(o.stop_at_first_solution || roadmap_full
                                           ? std::numeric_limits<double>::infinity()
                                           : 0.0));
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start_state(ompl_->space);
  ob::ScopedState<ob::RealVectorStateSpace> goal_state(ompl_->space);
  start_state[0] = start.x;
  start_state[1] = start.y;
  goal_state[0] = goal.x;
  goal_state[1] = goal.y;
  problem->setStartAndGoalStates(start_state, goal_state);
  problem->setOptimizationObjective(objective);

  ob::PlannerPtr planner;
  if (have_kept) {
    planner = ompl_->kept_planner;  // setProblemDefinition clears only PRM's query, not its roadmap
  } else {
    switch (o.planner) {
      case PlannerType::kRrtConnect: {
        auto p = std::make_shared<og::RRTConnect>(si);
        if (o.range_m > 0.0) p->setRange(o.range_m);
        planner = p;
        break;
      }
      case PlannerType::kRrtStar: {
        auto p = std::make_shared<og::RRTstar>(si);
        if (o.range_m > 0.0) p->setRange(o.range_m);
        planner = p;
        break;
      }
      case PlannerType::kInformedRrtStar: {
        auto p = std::make_shared<og::InformedRRTstar>(si);
        if (o.range_m > 0.0) p->setRange(o.range_m);
        planner = p;
        break;
      }
      case PlannerType::kBitStar:
        planner = std::make_shared<og::BITstar>(si, "BITstar");
        break;
      case PlannerType::kPrmStar:
        planner = std::make_shared<og::PRMstar>(si);
        break;
    }
  }
  planner->setProblemDefinition(problem);
  if (!have_kept) planner->setup();
  if (reuse && !have_kept) {
    ompl_->kept_planner = planner;
    ompl_->kept_objective = objective;
    ompl_->kept_version = costmap_.version();
  } else if (!reuse) {
    ompl_->kept_planner.reset();
    ompl_->kept_objective.reset();
  }

  const auto t_solve = std::chrono::steady_clock::now();
  const uint64_t checks_before = ompl_->checks.load();
  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(o.time_budget_s);
  if (o.max_evaluations > 0) {
    const CheckCounter* checks = &ompl_->checks;
    const uint64_t limit = checks->load() + o.max_evaluations;
    ptc = ob::plannerOrTerminationCondition(
        ptc, ob::PlannerTerminationCondition([checks, limit] { return checks->load() >= limit; }));
  }
  const ob::PlannerStatus status = planner->solve(ptc);
  result.solve_time_s = SecondsSince(t_solve);
  result.evaluations = ompl_->checks.load() - checks_before;
  if (status == ob::PlannerStatus::INVALID_START || status == ob::PlannerStatus::INVALID_GOAL ||
      status == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE || status == ob::PlannerStatus::CRASH ||
      status == ob::PlannerStatus::ABORT) {
    return fail(GlobalPlanStatus::kPlannerError,
                std::string("OMPL ") + std::string(ToString(o.planner)) + ": " + status.asString());
  }
  if (!problem->hasExactSolution()) {
    return fail(GlobalPlanStatus::kNoSolutionInTime,
                std::string(ToString(o.planner)) + " found no exact solution within its budget (" +
                    std::to_string(result.solve_time_s) + " s, " +
                    std::to_string(result.evaluations) + " evaluations); the goal is reachable");
  }
  auto* solution = problem->getSolutionPath()->as<og::PathGeometric>();
  og::PathGeometric path(*solution);
  auto to_points = [](const og::PathGeometric& p) {
    std::vector<Vec2> pts;
    pts.reserve(p.getStateCount());
    for (size_t i = 0; i < p.getStateCount(); ++i) pts.push_back(ToVec2(p.getState(i)));
    return pts;
  };
  const std::vector<Vec2> raw = to_points(path);
  if (o.simplify || o.smooth) {
    og::PathSimplifier simplifier(si, problem->getGoal(), objective);
    if (o.simplify) simplifier.simplify(path, o.simplify_time_s);
    if (o.smooth) simplifier.smoothBSpline(path, 3);
  }
  std::vector<Vec2> points = to_points(path);
  // Whatever post-processing did, the published path is checked against the costmap here; the
  // raw (validated) OMPL solution is the fallback.
  const double j = PathObjective(costmap_, points, o.cost_weight);
  const double j_raw = PathObjective(costmap_, raw, o.cost_weight);
  if (!std::isfinite(j) || j > j_raw) {
    points = raw;
  }
  if (!std::isfinite(PathObjective(costmap_, points, o.cost_weight))) {
    return fail(GlobalPlanStatus::kPlannerError, "OMPL returned a path through an obstacle");
  }
  // An exact solution starts and ends at this query's start and goal; anything else (e.g. a
  // kept roadmap answering an old query) is a bug, reported rather than published.
  if (points.size() < 2 || (points.front() - start.Position()).Norm() > 1e-6 ||
      (points.back() - goal.Position()).Norm() > 1e-6) {
    return fail(GlobalPlanStatus::kPlannerError, "OMPL's path does not join start and goal");
  }
  result.waypoints = std::move(points);
  result.length_m = PolylineLength(std::span<const Vec2>(result.waypoints));
  result.objective = PathObjective(costmap_, result.waypoints, o.cost_weight);
  result.via_points =
      ResamplePath(result.waypoints, o.via_point_spacing_m, goal.theta, &costmap_);
  result.status = GlobalPlanStatus::kOk;
  result.total_time_s = SecondsSince(t0);
  return result;
}

}  // namespace coopnav::global
