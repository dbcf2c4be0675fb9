#include "global/global_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "global/ompl_log.h"
#include "global/path_utils.h"
#include "tests/global/grid_astar.h"
#include "tests/global/test_maps.h"

namespace coopnav::global {
namespace {

using testing::GridAStar;

constexpr uint64_t kEvaluations = 200000;

OmplPlannerOptions TestPlannerOptions(PlannerType type = PlannerType::kPrmStar) {
  OmplPlannerOptions o;
  o.planner = type;
  // A work budget, not a time budget, so that the seeded result does not depend on machine load;
  // the time budget is only a backstop.
  o.time_budget_s = 20.0;
  // Informed RRT* spends its evaluations on rewiring: it needs more to get through the maze.
  o.max_evaluations = type == PlannerType::kInformedRrtStar ? 20 * kEvaluations : kEvaluations;
  if (type == PlannerType::kBitStar) {
    // BIT*'s work is mostly graph bookkeeping, not evaluations: give it time instead.
    o.max_evaluations = 0;
    o.time_budget_s = 1.0;
  }
  o.simplify_time_s = 0.1;
  o.warmup_time_s = 0.0;  // tests call WarmUp themselves
  o.random_seed = 42;
  return o;
}

// Every segment of the output lies in cells the robot may occupy.
void ExpectCollisionFree(const Costmap& map, const GlobalPlanResult& r) {
  ASSERT_GE(r.waypoints.size(), 2u);
  ASSERT_GE(r.via_points.size(), 2u);
  EXPECT_TRUE(std::isfinite(PathObjective(map, r.waypoints, 0.0)));
  EXPECT_FALSE(IsPathBlocked(map, r.via_points));
}

struct Case {
  std::string name;
  OccupancyGridMsg (*map)();
  Pose2D start;
  Pose2D goal;
  friend void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }
};

OccupancyGridMsg Corridor() { return testing::CorridorWithDoors(); }
OccupancyGridMsg SmallOffice() { return testing::Office(24.0); }
OccupancyGridMsg Maze() { return testing::Maze(); }

class OracleTest : public ::testing::TestWithParam<std::tuple<Case, PlannerType, double>> {};

// The OMPL path is collision free and within 10 % of the grid A* optimum of the same objective.
TEST_P(OracleTest, WithinTenPercentOfGridAStar) {
  const auto& [c, type, weight] = GetParam();
  OmplPlannerOptions o = TestPlannerOptions(type);
  o.cost_weight = weight;
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, o);
  ASSERT_EQ(planner.SetMap(c.map()), "");
  const GlobalPlanResult r = planner.Plan(c.start, c.goal);
  ASSERT_EQ(r.status, GlobalPlanStatus::kOk) << r.message;
  ExpectCollisionFree(planner.costmap(), r);
  EXPECT_NEAR(r.waypoints.front().x, c.start.x, 1e-9);
  EXPECT_NEAR(r.waypoints.back().y, c.goal.y, 1e-9);
  EXPECT_DOUBLE_EQ(r.via_points.back().theta, c.goal.theta);

  const auto oracle = GridAStar(planner.costmap(), c.start.Position(), c.goal.Position(), weight);
  ASSERT_TRUE(oracle.found);
  const double j_astar = PathObjective(planner.costmap(), oracle.path, weight);
  const double j_ompl = PathObjective(planner.costmap(), r.waypoints, weight);
  EXPECT_NEAR(j_ompl, r.objective, 1e-9);
  EXPECT_LE(j_ompl, 1.10 * j_astar) << "A* " << j_astar << " OMPL " << j_ompl;
  if (weight == 0.0) {
    EXPECT_LE(r.length_m, 1.10 * PolylineLength(std::span<const Vec2>(oracle.path)));
  }
}

const Case kCases[] = {
    {"corridor", &Corridor, {1.0, 1.0, 0.0}, {19.0, 1.0, 0.0}},
    {"corridor_back", &Corridor, {18.5, 5.0, 0.0}, {2.0, 3.0, 1.0}},
    {"office", &SmallOffice, {5.9, 4.9, 0.0}, {18.09, 19.06, 0.0}},  // room to room
    {"office_rooms", &SmallOffice, {7.84, 8.8, 0.0}, {14.2, 4.9, 0.0}},
    {"office_corridor", &SmallOffice, {1.75, 1.75, 0.0}, {12.0, 22.25, 0.0}},
    {"maze", &Maze, {1.0, 1.0, 0.0}, {15.0, 15.0, 0.0}},
    {"maze_cross", &Maze, {15.0, 1.0, 0.0}, {1.0, 15.0, 0.0}},
};

INSTANTIATE_TEST_SUITE_P(
    Maps, OracleTest,
    ::testing::Combine(::testing::ValuesIn(kCases),
                       ::testing::Values(PlannerType::kPrmStar, PlannerType::kInformedRrtStar,
                                         PlannerType::kBitStar),
                       ::testing::Values(0.0, 1.0)),
    [](const auto& info) {
      return std::get<0>(info.param).name + "_" +
             std::string(ToString(std::get<1>(info.param))) + "_w" +
             std::to_string(static_cast<int>(std::get<2>(info.param)));
    });

class AllPlannersTest : public ::testing::TestWithParam<PlannerType> {};

TEST_P(AllPlannersTest, SolveTheCorridorWithACollisionFreePath) {
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, TestPlannerOptions(GetParam()));
  ASSERT_EQ(planner.SetMap(testing::CorridorWithDoors()), "");
  const GlobalPlanResult r = planner.Plan({1.0, 1.0, 0.0}, {19.0, 1.0, 0.0});
  ASSERT_EQ(r.status, GlobalPlanStatus::kOk) << r.message;
  ExpectCollisionFree(planner.costmap(), r);
  // Through three doors: at least the straight-line distance, and less than a detour twice that.
  EXPECT_GT(r.length_m, 18.0);
  EXPECT_LT(r.length_m, 36.0);
}

INSTANTIATE_TEST_SUITE_P(Planners, AllPlannersTest,
                         ::testing::Values(PlannerType::kRrtConnect, PlannerType::kRrtStar,
                                           PlannerType::kInformedRrtStar, PlannerType::kBitStar,
                                           PlannerType::kPrmStar),
                         [](const auto& info) { return std::string(ToString(info.param)); });

TEST(GlobalPlannerTest, UnreachableGoalReportedWithoutSampling) {
  OmplPlannerOptions o = TestPlannerOptions();
  o.time_budget_s = 5.0;
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, o);
  ASSERT_EQ(planner.SetMap(testing::SealedRoom()), "");
  const GlobalPlanResult r = planner.Plan({2.0, 4.0, 0.0}, {10.0, 4.0, 0.0});
  EXPECT_EQ(r.status, GlobalPlanStatus::kUnreachable) << r.message;
  EXPECT_TRUE(r.via_points.empty());
  EXPECT_EQ(r.solve_time_s, 0.0);  // OMPL never ran: not a timeout
  EXPECT_EQ(ToCycleStatus(r.status), CycleStatus::kNoPath);
  EXPECT_FALSE(GridAStar(planner.costmap(), {2.0, 4.0}, {10.0, 4.0}, 0.0).found);
  planner.set_planner_options(TestPlannerOptions());
  // Same room: fine.
  EXPECT_EQ(planner.Plan({2.0, 4.0, 0.0}, {6.0, 2.0, 0.0}).status, GlobalPlanStatus::kOk);
}

TEST(GlobalPlannerTest, NarrowingBelowTheRobotMakesAGoalUnreachable) {
  // A door 0.6 m wide is open on the map but closed for a robot of inscribed radius 0.34.
  testing::GridBuilder b(10.0, 4.0, 0.05);
  b.Border(0.2).VWall(0, 4, 5.0, 0.2, {{2.0, 0.6}});
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, TestPlannerOptions());
  ASSERT_EQ(planner.SetMap(b.Build()), "");
  EXPECT_EQ(planner.Plan({2.0, 2.0, 0.0}, {8.0, 2.0, 0.0}).status, GlobalPlanStatus::kUnreachable);
  CostmapOptions small;
  small.inscribed_radius_m = 0.15;
  small.inflation_radius_m = 0.5;
  GlobalPlanner small_robot(small, HumanCostOptions{}, TestPlannerOptions());
  ASSERT_EQ(small_robot.SetMap(b.Build()), "");
  EXPECT_EQ(small_robot.Plan({2.0, 2.0, 0.0}, {8.0, 2.0, 0.0}).status, GlobalPlanStatus::kOk);
}

TEST(GlobalPlannerTest, BadStartAndGoalReportedClearly) {
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, TestPlannerOptions());
  EXPECT_EQ(planner.Plan({1, 1, 0}, {2, 2, 0}).status, GlobalPlanStatus::kNoMap);
  ASSERT_EQ(planner.SetMap(testing::CorridorWithDoors()), "");
  const Pose2D ok{1.0, 1.0, 0.0};
  EXPECT_EQ(planner.Plan({-1.0, 1.0, 0.0}, ok).status, GlobalPlanStatus::kStartOffMap);
  EXPECT_EQ(planner.Plan(ok, {1.0, 60.0, 0.0}).status, GlobalPlanStatus::kGoalOffMap);
  const GlobalPlanResult in_wall = planner.Plan({5.0, 2.0, 0.0}, ok);  // inside the first wall
  EXPECT_EQ(in_wall.status, GlobalPlanStatus::kStartInCollision);
  EXPECT_NE(in_wall.message.find("in collision"), std::string::npos);
  // 0.2 m from the wall's face: inside the inscribed radius.
  EXPECT_EQ(planner.Plan(ok, {4.7, 2.0, 0.0}).status, GlobalPlanStatus::kGoalInCollision);
  EXPECT_EQ(planner.Plan({std::nan(""), 1.0, 0.0}, ok).status, GlobalPlanStatus::kInvalidInput);
  EXPECT_EQ(ToCycleStatus(GlobalPlanStatus::kStartInCollision), CycleStatus::kInfeasible);
  OccupancyGridMsg bad = testing::CorridorWithDoors();
  bad.data.resize(10);
  EXPECT_NE(planner.SetMap(bad), "");
}

TEST(GlobalPlannerTest, StopAtFirstSolutionDoesNotUseTheWholeBudget) {
  OmplPlannerOptions o = TestPlannerOptions(PlannerType::kRrtStar);
  o.time_budget_s = 10.0;
  o.max_evaluations = 0;
  o.stop_at_first_solution = true;
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, o);
  ASSERT_EQ(planner.SetMap(testing::CorridorWithDoors()), "");
  const GlobalPlanResult r = planner.Plan({1.0, 1.0, 0.0}, {19.0, 1.0, 0.0});
  ASSERT_EQ(r.status, GlobalPlanStatus::kOk) << r.message;
  EXPECT_LT(r.solve_time_s, 2.0);  // a 10 s budget would otherwise be used in full
}

TEST(GlobalPlannerTest, PrmRoadmapKeptOnUnchangedMapAndDroppedWhenHumansChange) {
  OmplPlannerOptions o = TestPlannerOptions(PlannerType::kPrmStar);
  o.roadmap_max_vertices = 1000000;
  o.roadmap_vertices_per_m2 = 0.0;  // no area cap either
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, o);
  ASSERT_EQ(planner.SetMap(testing::Hallway(4.0)), "");
  ASSERT_TRUE(planner.Plan({1.0, 2.2, 0.0}, {15.0, 2.2, 0.0}).ok());
  const size_t first = planner.roadmap_vertices();
  EXPECT_GT(first, 0u);
  ASSERT_TRUE(planner.Plan({15.0, 1.0, 0.0}, {1.0, 3.0, 0.0}).ok());
  const size_t grown = planner.roadmap_vertices();
  EXPECT_GT(grown, first + first / 2);  // grown, not rebuilt
  // A person in the way: the old roadmap's edges through them would be stale.
  PlanningHuman person;
  person.track.pose = {8.0, 2.2, 0.0};
  const std::vector<PlanningHuman> humans{person};
  planner.SetHumans(humans);
  const GlobalPlanResult r = planner.Plan({1.0, 2.2, 0.0}, {15.0, 2.2, 0.0});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_GT(DistanceToPath({8.0, 2.2}, r.via_points), 0.64);
  EXPECT_LT(planner.roadmap_vertices(), grown);  // rebuilt from scratch
  // A full roadmap stops growing: queries take the first solution.
  o.roadmap_max_vertices = 1;
  planner.set_planner_options(o);
  ASSERT_TRUE(planner.Plan({1.0, 2.2, 0.0}, {15.0, 2.2, 0.0}).ok());
  // A growing query added (grown - first) vertices; against a full roadmap a query only adds
  // what its first solution needs. PRM*'s sampling thread makes the exact count vary: it grows
  // the roadmap until the querying thread sees the solution, and under load (ctest -j2 beside
  // a build) one query took 1236 vertices against a growing query's 2802, another (session 11,
  // a fresh CI clone) 2071 of 2802. One that does not stop adds as many as a growing query
  // every time, so the fewest of three queries is what is compared: a loaded scheduler has to
  // delay all three to fail it.
  size_t fewest = static_cast<size_t>(-1);
  for (int k = 0; k < 3; ++k) {
    const size_t before = planner.roadmap_vertices();
    const GlobalPlanResult again = planner.Plan({1.0, 1.0, 0.0}, {15.0, 3.0, 0.0});
    ASSERT_TRUE(again.ok()) << again.message;
    fewest = std::min(fewest, planner.roadmap_vertices() - before);
  }
  EXPECT_LT(fewest, (grown - first) / 2);
}

// The daemon hands its people over every 0.2 s. Moving people and an unchanged set of standing
// people paint nothing new: the costmap keeps its version and the roadmap is kept.
TEST(GlobalPlannerTest, HandOversThatPaintNothingNewKeepTheRoadmap) {
  OmplPlannerOptions o = TestPlannerOptions(PlannerType::kPrmStar);
  o.roadmap_max_vertices = 1000000;
  o.roadmap_vertices_per_m2 = 0.0;  // no area cap either
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, o);
  ASSERT_EQ(planner.SetMap(testing::Hallway(4.0)), "");
  ASSERT_TRUE(planner.Plan({1.0, 2.2, 0.0}, {15.0, 2.2, 0.0}).ok());
  const size_t first = planner.roadmap_vertices();
  const uint64_t version = planner.costmap().version();
  PlanningHuman walker;
  walker.is_static = false;
  PlanningHuman stander;
  stander.track.pose = {12.0, 3.5, 0.0};
  for (int k = 0; k < 5; ++k) {
    walker.track.pose = {3.0 + k, 2.0, 0.0};  // moving: left to the local planner
    walker.track.id = static_cast<uint64_t>(k);
    const std::vector<PlanningHuman> only_walker{walker};
    planner.SetHumans(only_walker);
  }
  EXPECT_EQ(planner.costmap().version(), version);
  ASSERT_TRUE(planner.Plan({15.0, 1.0, 0.0}, {1.0, 3.0, 0.0}).ok());
  const size_t grown = planner.roadmap_vertices();
  EXPECT_GT(grown, first + first / 2);  // grown, not rebuilt
  // A standing person is painted once; the same person handed over again paints nothing.
  const std::vector<PlanningHuman> both{walker, stander};
  planner.SetHumans(both);
  const uint64_t painted = planner.costmap().version();
  EXPECT_GT(painted, version);
  EXPECT_GE(planner.costmap().CostAt({12.0, 3.5}), kInscribedCost);
  walker.track.pose = {9.0, 1.0, 0.0};
  const std::vector<PlanningHuman> both_later{stander, walker};
  planner.SetHumans(both_later);
  EXPECT_EQ(planner.costmap().version(), painted);
  // The standing person moved 10 cm: repainted.
  stander.track.pose.x += 0.1;
  const std::vector<PlanningHuman> moved{stander};
  planner.SetHumans(moved);
  EXPECT_GT(planner.costmap().version(), painted);
  // Nobody standing any more: the overlay is cleared.
  planner.SetHumans({});
  EXPECT_LT(planner.costmap().CostAt({12.0, 3.5}), kInscribedCost);
}

// Queries on a full roadmap still add vertices; BoundRoadmap keeps what stays in memory
// between plans at <= 1.25 x the cap, however many queries a robot makes.
TEST(GlobalPlannerTest, BoundRoadmapKeepsAFullRoadmapNearItsCap) {
  OmplPlannerOptions o = TestPlannerOptions(PlannerType::kPrmStar);
  o.roadmap_max_vertices = 200;
  o.warmup_time_s = 5.0;  // regrows to the cap (the vertex count ends the warm-up)
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, o);
  ASSERT_EQ(planner.SetMap(testing::Hallway(4.0)), "");
  planner.WarmUp(o.warmup_time_s);
  EXPECT_EQ(planner.roadmap_vertices(), 200u);
  int rebuilds = 0;
  size_t most = 0;
  for (int k = 0; k < 40; ++k) {
    const double y = 1.0 + 0.05 * (k % 20);
    const GlobalPlanResult r =
        k % 2 == 0 ? planner.Plan({1.0, y, 0.0}, {15.0, 4.0 - y, 0.0})
                   : planner.Plan({15.0, y, 0.0}, {1.0, 4.0 - y, 0.0});
    ASSERT_TRUE(r.ok()) << k << ": " << r.message;
    EXPECT_LT(r.length_m, 1.2 * 14.0 + 1.0) << k;  // a straight hallway: no detour
    most = std::max(most, planner.roadmap_vertices());
    if (planner.BoundRoadmap()) {
      ++rebuilds;
      EXPECT_EQ(planner.roadmap_vertices(), 200u);
    }
    EXPECT_LE(planner.roadmap_vertices(), 250u) << k;
  }
  EXPECT_GT(most, 250u);  // without the bound the roadmap would have kept growing
  EXPECT_GE(rebuilds, 1);
  // No warm-up time: the roadmap is only dropped, the next query starts cold.
  o.warmup_time_s = 0.0;
  planner.set_planner_options(o);
  ASSERT_TRUE(planner.Plan({1.0, 2.0, 0.0}, {15.0, 2.0, 0.0}).ok());
  if (planner.roadmap_vertices() > 250u) {
    EXPECT_TRUE(planner.BoundRoadmap());
    EXPECT_EQ(planner.roadmap_vertices(), 0u);
  }
}

// The cap follows the traversable area: the same density on a small map is a small roadmap,
// and the query on it is still close to grid-optimal.
TEST(GlobalPlannerTest, RoadmapCapScalesWithTheTraversableArea) {
  OmplPlannerOptions o = TestPlannerOptions(PlannerType::kPrmStar);
  o.roadmap_max_vertices = 10000;
  o.roadmap_vertices_per_m2 = 20.0;
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, o);
  ASSERT_EQ(planner.SetMap(testing::Hallway(4.0)), "");
  // 16 x 4.4 m with 0.2 m walls; the inscribed radius (0.34 m) keeps the centre ~0.54 m from
  // each: about 14.9 x 3.3 m = 50 m² traversable, so ~1000 vertices.
  EXPECT_NEAR(static_cast<double>(planner.roadmap_cap()), 1000.0, 60.0);
  planner.WarmUp(5.0);
  EXPECT_EQ(planner.roadmap_vertices(), planner.roadmap_cap());
  const GlobalPlanResult r = planner.Plan({1.0, 1.0, 0.0}, {15.0, 3.0, 0.0});
  ASSERT_TRUE(r.ok()) << r.message;
  const auto oracle = GridAStar(planner.costmap(), {1.0, 1.0}, {15.0, 3.0}, o.cost_weight);
  ASSERT_TRUE(oracle.found);
  EXPECT_LE(r.objective, 1.10 * PathObjective(planner.costmap(), oracle.path, o.cost_weight));
  // The absolute cap still applies, and a tiny area keeps at least 200 vertices.
  o.roadmap_max_vertices = 500;
  planner.set_planner_options(o);
  EXPECT_EQ(planner.roadmap_cap(), 500u);
  o.roadmap_vertices_per_m2 = 0.01;
  planner.set_planner_options(o);
  EXPECT_EQ(planner.roadmap_cap(), 200u);
  o.roadmap_vertices_per_m2 = 0.0;  // off: roadmap_max_vertices alone
  planner.set_planner_options(o);
  EXPECT_EQ(planner.roadmap_cap(), 500u);
}

TEST(GlobalPlannerTest, WarmUpGrowsTheRoadmapUsedByTheFirstQuery) {
  OmplPlannerOptions o = TestPlannerOptions(PlannerType::kPrmStar);
  o.stop_at_first_solution = true;  // the query itself adds (almost) nothing
  o.roadmap_vertices_per_m2 = 0.0;  // the warm-up's time, not the area cap, ends it
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, o);
  ASSERT_EQ(planner.SetMap(testing::CorridorWithDoors()), "");
  planner.WarmUp(0.3);
  const size_t warm = planner.roadmap_vertices();
  EXPECT_GT(warm, 300u);
  const GlobalPlanResult r = planner.Plan({1.0, 1.0, 0.0}, {19.0, 1.0, 0.0});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_GE(planner.roadmap_vertices(), warm);
  EXPECT_LT(planner.roadmap_vertices(), warm + warm / 2);
  const auto oracle = GridAStar(planner.costmap(), {1.0, 1.0}, {19.0, 1.0}, o.cost_weight);
  ASSERT_TRUE(oracle.found);
  EXPECT_LE(r.objective, 1.10 * PathObjective(planner.costmap(), oracle.path, o.cost_weight));
  // Not PRM*: nothing to warm up.
  GlobalPlanner tree(CostmapOptions{}, HumanCostOptions{}, TestPlannerOptions(PlannerType::kRrtStar));
  ASSERT_EQ(tree.SetMap(testing::CorridorWithDoors()), "");
  tree.WarmUp(0.1);
  EXPECT_EQ(tree.roadmap_vertices(), 0u);
}

TEST(GlobalPlannerTest, ViaPointsAtFixedSpacing) {
  OmplPlannerOptions o = TestPlannerOptions();
  o.via_point_spacing_m = 0.4;
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, o);
  ASSERT_EQ(planner.SetMap(testing::CorridorWithDoors()), "");
  const GlobalPlanResult r = planner.Plan({1.0, 1.0, 0.0}, {19.0, 1.0, 0.5});
  ASSERT_TRUE(r.ok()) << r.message;
  size_t regular = 0;
  for (size_t i = 1; i < r.via_points.size(); ++i) {
    const double d = (r.via_points[i].Position() - r.via_points[i - 1].Position()).Norm();
    EXPECT_LE(d, 0.4 + 1e-9);
    if (d > 0.3) ++regular;  // chords of 0.4 m arcs; shorter only where a corner was kept
  }
  EXPECT_GE(regular, 0.8 * (r.via_points.size() - 1));
  EXPECT_NEAR(PolylineLength(std::span<const Pose2D>(r.via_points)), r.length_m, 0.05 * r.length_m);
}

// OMPL's seed generator is process-wide: a seeded planner must plan the same path whatever
// planners ran in the process before it (a `coopnav eval` batch runs many in one process).
TEST(GlobalPlannerTest, SeededPlanDoesNotDependOnEarlierPlannersInTheProcess) {
  auto plan = [] {
    GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{},
                          TestPlannerOptions(PlannerType::kRrtStar));
    EXPECT_EQ(planner.SetMap(testing::CorridorWithDoors()), "");
    return planner.Plan({1.0, 1.0, 0.0}, {19.0, 1.0, 0.0});
  };
  const GlobalPlanResult first = plan();
  ASSERT_TRUE(first.ok()) << first.message;
  {
    // Someone else draws from OMPL in between (another planner, another seed).
    OmplPlannerOptions other = TestPlannerOptions(PlannerType::kRrtStar);
    other.random_seed = 7;
    GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, other);
    ASSERT_EQ(planner.SetMap(testing::CorridorWithDoors()), "");
    ASSERT_TRUE(planner.Plan({1.0, 1.0, 0.0}, {19.0, 1.0, 0.0}).ok());
  }
  const GlobalPlanResult again = plan();
  ASSERT_TRUE(again.ok()) << again.message;
  ASSERT_EQ(again.waypoints.size(), first.waypoints.size());
  for (size_t i = 0; i < first.waypoints.size(); ++i) {
    EXPECT_EQ(again.waypoints[i].x, first.waypoints[i].x) << i;
    EXPECT_EQ(again.waypoints[i].y, first.waypoints[i].y) << i;
  }
}

TEST(GlobalPlannerTest, OmplLogIsRoutedToOurCallback) {
  std::vector<std::string> messages;
  InstallOmplLogCallback(
      [&](OmplLogLevel level, std::string_view text) {
        if (level >= OmplLogLevel::kInfo) messages.emplace_back(text);
      },
      OmplLogLevel::kInfo);
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, TestPlannerOptions());
  ASSERT_EQ(planner.SetMap(testing::CorridorWithDoors()), "");
  ASSERT_TRUE(planner.Plan({1.0, 1.0, 0.0}, {19.0, 1.0, 0.0}).ok());
  InstallOmplLogCallback(nullptr, OmplLogLevel::kError);
  ASSERT_FALSE(messages.empty());
  const bool mentions_planner = std::any_of(messages.begin(), messages.end(), [](const auto& m) {
    return m.find("PRMstar") != std::string::npos;
  });
  EXPECT_TRUE(mentions_planner) << messages.front();
}

// --- Humans known at planning time -----------------------------------------------------------

// Hallway 4 m wide (free y in [0.2, 4.2]), 16 m long; a person stands in the middle.
struct HallwayPass {
  double min_distance_m;
  double y_at_person_m;  // the path's y where it passes the person's x
};

HallwayPass PassPerson(double facing, bool human_costs, double hallway_width = 4.0,
                       double person_y_offset = 0.0) {
  HumanCostOptions h;
  h.enabled = human_costs;
  GlobalPlanner planner(CostmapOptions{}, h, TestPlannerOptions());
  EXPECT_EQ(planner.SetMap(testing::Hallway(hallway_width)), "");
  const double mid_y = 0.2 + hallway_width / 2;
  PlanningHuman person;
  person.track.pose = {8.0, mid_y + person_y_offset, facing};
  person.track.radius_m = 0.3;
  const std::vector<PlanningHuman> humans{person};
  planner.SetHumans(humans);
  const GlobalPlanResult r = planner.Plan({1.0, mid_y, 0.0}, {15.0, mid_y, 0.0});
  EXPECT_EQ(r.status, GlobalPlanStatus::kOk) << r.message;
  HallwayPass pass{std::numeric_limits<double>::infinity(), 0.0};
  for (const Pose2D& p : r.via_points) {
    pass.min_distance_m = std::min(pass.min_distance_m, (p.Position() - person.track.pose.Position()).Norm());
  }
  for (size_t i = 1; i < r.via_points.size(); ++i) {
    const Pose2D& a = r.via_points[i - 1];
    const Pose2D& b = r.via_points[i];
    if ((a.x - 8.0) * (b.x - 8.0) <= 0.0 && a.x != b.x) {
      pass.y_at_person_m = a.y + (8.0 - a.x) / (b.x - a.x) * (b.y - a.y);
    }
  }
  return pass;
}

TEST(HumanAwareTest, PassesInFrontAtSocialDistance) {
  const double mid_y = 2.2;
  // Facing +y: in front is the +y half of the hallway.
  const HallwayPass up = PassPerson(std::numbers::pi / 2, true);
  EXPECT_GT(up.y_at_person_m, mid_y + 0.9);
  EXPECT_GT(up.min_distance_m, 1.0);
  // Facing -y: the path switches sides.
  const HallwayPass down = PassPerson(-std::numbers::pi / 2, true);
  EXPECT_LT(down.y_at_person_m, mid_y - 0.9);
  EXPECT_GT(down.min_distance_m, 1.0);
  // Without the social costs only the body is avoided: the path passes much closer.
  const HallwayPass plain = PassPerson(std::numbers::pi / 2, false);
  EXPECT_LT(plain.min_distance_m, 0.9);
  EXPECT_GT(plain.min_distance_m, 0.64 - 0.05);  // body radius + inscribed radius
}

TEST(HumanAwareTest, PassesBehindWhenTheHallwayLeavesNoOtherWay) {
  // 3 m hallway, the person stands 0.5 m from the lower wall facing it: the only gap is behind.
  const HallwayPass pass = PassPerson(-std::numbers::pi / 2, true, 3.0, -0.95);
  EXPECT_GT(pass.y_at_person_m, 1.7 - 0.95 + 0.64);  // above the person
  EXPECT_GT(pass.min_distance_m, 0.64 - 0.05);
}

TEST(HumanAwareTest, MovingHumansAreLeftToTheLocalPlanner) {
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, TestPlannerOptions());
  ASSERT_EQ(planner.SetMap(testing::Hallway(4.0)), "");
  PlanningHuman walker;
  walker.track.pose = {8.0, 2.2, 0.0};
  walker.is_static = false;
  const std::vector<PlanningHuman> humans{walker};
  planner.SetHumans(humans);
  EXPECT_EQ(planner.costmap().CostAt({8.0, 2.2}), kFreeCost);
  const GlobalPlanResult r = planner.Plan({1.0, 2.2, 0.0}, {15.0, 2.2, 0.0});
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r.length_m, 14.0 * 1.01);  // straight through
}

TEST(HumanAwareTest, GoalInsideAPersonIsInCollision) {
  GlobalPlanner planner(CostmapOptions{}, HumanCostOptions{}, TestPlannerOptions());
  ASSERT_EQ(planner.SetMap(testing::Hallway(4.0)), "");
  PlanningHuman person;
  person.track.pose = {8.0, 2.2, 0.0};
  const std::vector<PlanningHuman> humans{person};
  planner.SetHumans(humans);
  EXPECT_EQ(planner.Plan({1.0, 2.2, 0.0}, {8.1, 2.2, 0.0}).status,
            GlobalPlanStatus::kGoalInCollision);
}

}  // namespace
}  // namespace coopnav::global
