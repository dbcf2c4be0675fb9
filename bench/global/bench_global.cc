// Global planner benchmark. BM_PlanOffice plans on a 50 x 50 m office (0.05 m cells, 1000 x 1000)
// between 20 fixed start/goal pairs (room to room, seeded), cycling through them; counters:
//   median_ms / p90_ms / max_ms  plan time (everything in GlobalPlanner::Plan)
//   median_solve_ms              of which OMPL's solve()
//   within_10pct                 fraction of plans whose objective is <= 1.10 x grid A*'s
//   worst_ratio / median_ratio   objective / A* objective
//   failures                     plans that did not return a path
//   roadmap_vertices             PRM* roadmap kept at the end (reuse only)
// Target (issue 5): median <= 100 ms to a path within 10 % of grid-optimal.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "global/global_planner.h"
#include "global/ompl_log.h"
#include "global/path_utils.h"
#include "tests/global/grid_astar.h"
#include "tests/global/test_maps.h"

namespace coopnav::global {
namespace {

struct Pair {
  Pose2D start;
  Pose2D goal;
  double astar_objective = 0.0;
};

struct Office {
  OccupancyGridMsg map;
  std::vector<Pair> pairs;
  double cost_weight = -1.0;
};

// The office and its pairs, with A* costs for the given weight (computed once per weight).
const Office& GetOffice(double cost_weight) {
  static Office office;
  if (office.map.data.empty()) office.map = testing::Office(50.0, 0.05);
  if (office.cost_weight == cost_weight) return office;
  office.cost_weight = cost_weight;
  office.pairs.clear();
  const Costmap costmap(office.map, CostmapOptions{});
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(1.0, 49.0);
  auto sample = [&] {
    while (true) {
      const Vec2 p{u(rng), u(rng)};
      // Inside a room or corridor, not hugging a wall.
      if (costmap.CostAt(p) < 20) return p;
    }
  };
  while (office.pairs.size() < 20) {
    const Vec2 s = sample();
    const Vec2 g = sample();
    if ((g - s).Norm() < 15.0) continue;  // across the building
    const auto astar = testing::GridAStar(costmap, s, g, cost_weight);
    if (!astar.found) continue;
    office.pairs.push_back({{s.x, s.y, 0.0}, {g.x, g.y, 0.0},
                            PathObjective(costmap, astar.path, cost_weight)});
  }
  return office;
}

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

// Arg 0: planner type; arg 1: time budget in ms; arg 2: cost weight x 10; arg 3: PRM* roadmap
// handling (see below).
void BM_PlanOffice(benchmark::State& state) {
  InstallOmplLogCallback(nullptr, OmplLogLevel::kError);
  OmplPlannerOptions o;  // the shipped defaults, except what the arguments say
  o.planner = static_cast<PlannerType>(state.range(0));
  o.time_budget_s = state.range(1) * 1e-3;
  o.cost_weight = state.range(2) * 0.1;
  o.random_seed = 1;
  o.reuse_roadmap = state.range(3) != 0;
  // reuse 2: the shipped warm-up when the map is set (not timed); 1: no warm-up, the roadmap only
  // grows with the queries; 0: every query cold.
  o.warmup_time_s = state.range(3) == 2 ? o.warmup_time_s : 0.0;
  const Office& office = GetOffice(o.cost_weight);
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, o);
  if (!planner.SetMap(office.map).empty()) {
    state.SkipWithError("bad map");
    return;
  }
  std::vector<double> times_ms, solve_ms, ratios;
  int failures = 0;
  size_t i = 0;
  for (auto _ : state) {
    const Pair& p = office.pairs[i++ % office.pairs.size()];
    const GlobalPlanResult r = planner.Plan(p.start, p.goal);
    benchmark::DoNotOptimize(r.via_points.data());
    times_ms.push_back(r.total_time_s * 1e3);
    solve_ms.push_back(r.solve_time_s * 1e3);
    if (!r.ok()) {
      ++failures;
      ratios.push_back(1e9);
      continue;
    }
    ratios.push_back(r.objective / p.astar_objective);
  }
  size_t within = 0;
  for (double r : ratios) within += r <= 1.10;
  state.counters["median_ms"] = Percentile(times_ms, 0.5);
  state.counters["p90_ms"] = Percentile(times_ms, 0.9);
  state.counters["median_solve_ms"] = Percentile(solve_ms, 0.5);
  state.counters["max_ms"] = Percentile(times_ms, 1.0);
  state.counters["within_10pct"] = static_cast<double>(within) / ratios.size();
  state.counters["median_ratio"] = Percentile(ratios, 0.5);
  state.counters["worst_ratio"] = Percentile(ratios, 1.0);
  state.counters["failures"] = failures;
  state.counters["roadmap_vertices"] = static_cast<double>(planner.roadmap_vertices());
  state.SetLabel(std::string(ToString(o.planner)));
}

constexpr int kInformed = static_cast<int>(PlannerType::kInformedRrtStar);
constexpr int kBit = static_cast<int>(PlannerType::kBitStar);
constexpr int kRrtStar = static_cast<int>(PlannerType::kRrtStar);
constexpr int kPrm = static_cast<int>(PlannerType::kPrmStar);
constexpr int kConnect = static_cast<int>(PlannerType::kRrtConnect);

// 40 plans = every pair twice. Default configuration first.
BENCHMARK(BM_PlanOffice)
    ->ArgNames({"planner", "budget_ms", "weight_x10", "reuse"})
    ->Args({kPrm, 60, 10, 2})  // the shipped defaults
    ->Args({kPrm, 60, 10, 1})
    ->Args({kPrm, 60, 0, 2})
    ->Args({kPrm, 60, 10, 0})
    ->Args({kPrm, 80, 10, 0})
    ->Args({kInformed, 60, 10, 0})
    ->Args({kBit, 60, 10, 0})
    ->Args({kRrtStar, 60, 10, 0})
    ->Args({kConnect, 60, 10, 0})
    ->Iterations(40)
    ->Unit(benchmark::kMillisecond);

void BM_BuildCostmap(benchmark::State& state) {
  const OccupancyGridMsg map = testing::Office(50.0, 0.05);
  for (auto _ : state) {
    Costmap costmap(map, CostmapOptions{});
    benchmark::DoNotOptimize(costmap.combined().data());
  }
}
BENCHMARK(BM_BuildCostmap)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace coopnav::global

BENCHMARK_MAIN();
