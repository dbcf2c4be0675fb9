#include "perception_bridge/grid_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/perception_bridge/map_fixtures.h"

namespace coopnav::perception {
namespace {

double Length(const std::vector<Vec2>& p) {
  double l = 0;
  for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).Norm();
  return l;
}

// Every point along the path keeps `clearance` from walls (sampled every 2 cm).
bool KeepsClearance(const GridSearch& g, const std::vector<Vec2>& p, double clearance) {
  for (size_t i = 1; i < p.size(); ++i) {
    const Vec2 d = p[i] - p[i - 1];
    const int n = static_cast<int>(d.Norm() / 0.02) + 1;
    for (int k = 0; k <= n; ++k) {
      const Vec2 q = p[i - 1] + (static_cast<double>(k) / n) * d;
      for (double a = 0; a < 6.28; a += 0.3) {
        if (g.IsWall(q + clearance * Vec2{std::cos(a), std::sin(a)})) return false;
      }
    }
  }
  return true;
}

TEST(GridSearch, StraightCorridorGivesTheStraightLine) {
  GridSearch g(GridSearchOptions{});
  ASSERT_EQ(g.SetMap(testing::StraightCorridor()), CycleStatus::kOk);
  std::vector<Vec2> path;
  ASSERT_TRUE(g.FindPath({2.0, 5.0}, {15.0, 5.0}, path));
  EXPECT_NEAR(Length(path), 13.0, 0.05);
  EXPECT_EQ(path.front(), (Vec2{2.0, 5.0}));
  EXPECT_EQ(path.back(), (Vec2{15.0, 5.0}));
}

TEST(GridSearch, LCorridorPathGoesRoundTheCornerWithClearance) {
  GridSearch g(GridSearchOptions{});  // inflation 0.3 m
  ASSERT_EQ(g.SetMap(testing::LCorridor()), CycleStatus::kOk);
  std::vector<Vec2> path;
  ASSERT_TRUE(g.FindPath({2.0, 5.0}, {11.0, 9.0}, path));
  EXPECT_TRUE(KeepsClearance(g, path, 0.25));
  // The straight line (9.85 m) cuts through the wall; round the inner corner (10, 6) with
  // 0.3 m clearance: about |(2,5)-(10.2,5.8)| + |(10.2,5.8)-(11,9)| = 8.24 + 3.30 = 11.54 m.
  EXPECT_GT(Length(path), 11.3);
  EXPECT_LT(Length(path), 11.9);
  EXPECT_LE(path.size(), 5u);  // shortcut, not a staircase
}

TEST(GridSearch, StartNextToWallIsAllowedBlockedGoalMovesUnreachableFails) {
  GridSearch g(GridSearchOptions{});
  ASSERT_EQ(g.SetMap(testing::StraightCorridor()), CycleStatus::kOk);
  std::vector<Vec2> path;
  ASSERT_TRUE(g.FindPath({3.0, 4.1}, {10.0, 5.0}, path));  // start 0.1 m from the wall
  // A goal inside the wall (0.5 m off the corridor) moves to the nearest free cell: y = 4.3 (0.3 m
  // inflation).
  ASSERT_TRUE(g.FindPath({3.0, 5.0}, {10.0, 3.5}, path));
  EXPECT_NEAR(path.back().y, 4.3, 0.03);
  EXPECT_FALSE(g.FindPath({3.0, 5.0}, {10.0, 1.0}, path));  // 3 m into the wall
  EXPECT_FALSE(g.FindPath({3.0, 5.0}, {30.0, 5.0}, path));  // off the map
  OccupancyGridMsg bad = testing::StraightCorridor();
  bad.width += 1;
  EXPECT_EQ(g.SetMap(bad), CycleStatus::kInvalidInput);
  EXPECT_TRUE(g.FindPath({2.0, 5.0}, {15.0, 5.0}, path));  // old map kept
}

// A disc kept out of the search (a body not on the map, the robot): the route passes beside
// it, every point at least its radius from its centre, on the side with room; a disc that
// closes the corridor leaves no route; without the disc the search is as before.
TEST(GridSearch, KeepOutDiscIsPassedBesideOrBlocksTheCorridor) {
  GridSearch g(GridSearchOptions{});  // corridor y in [4, 6], inflation 0.3: free y [4.3, 5.7]
  ASSERT_EQ(g.SetMap(testing::StraightCorridor()), CycleStatus::kOk);
  std::vector<Vec2> path;
  const Vec2 body{8.0, 4.6};
  ASSERT_TRUE(g.FindPath({2.0, 5.0}, {15.0, 5.0}, body, 0.6, path));
  double closest = 1e9;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vec2 d = path[i] - path[i - 1];
    const int n = static_cast<int>(d.Norm() / 0.01) + 1;
    for (int k = 0; k <= n; ++k) {
      const Vec2 q = path[i - 1] + (static_cast<double>(k) / n) * d;
      closest = std::min(closest, (q - body).Norm());
      if (std::abs(q.x - body.x) < 0.01) {
        EXPECT_GT(q.y, 5.1) << "passes left of it";
      }
    }
  }
  EXPECT_GE(closest, 0.6 - 0.05);  // the grid's cell size
  EXPECT_TRUE(KeepsClearance(g, path, 0.25));

  EXPECT_FALSE(g.FindPath({2.0, 5.0}, {15.0, 5.0}, {8.0, 5.0}, 0.8, path));
  ASSERT_TRUE(g.FindPath({2.0, 5.0}, {15.0, 5.0}, path));
  EXPECT_NEAR(Length(path), 13.0, 0.05);
}

TEST(GridSearch, FreeDistanceMeasuresCorridorWidth) {
  GridSearch g(GridSearchOptions{});
  ASSERT_EQ(g.SetMap(testing::StraightCorridor()), CycleStatus::kOk);
  const double up = g.FreeDistance({5.0, 5.0}, {0.0, 1.0}, 5.0);
  const double down = g.FreeDistance({5.0, 5.0}, {0.0, -1.0}, 5.0);
  EXPECT_NEAR(up + down, 2.0, 0.06);
  EXPECT_NEAR(g.FreeDistance({5.0, 5.0}, {1.0, 0.0}, 5.0), 5.0, 1e-9);
}

}  // namespace
}  // namespace coopnav::perception
