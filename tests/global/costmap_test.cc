#include "global/costmap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/global/test_maps.h"

namespace coopnav::global {
namespace {

OccupancyGridMsg EmptyGrid(uint32_t w, uint32_t h, double res = 0.05) {
  OccupancyGridMsg g;
  g.width = w;
  g.height = h;
  g.resolution_m = static_cast<float>(res);
  g.data.assign(static_cast<size_t>(w) * h, 0);
  return g;
}

TEST(InflationCostTest, MatchesNav2Formula) {
  CostmapOptions o;  // inscribed 0.34, inflation 1.0, k = 3
  EXPECT_EQ(InflationCost(0.0, o), kLethalCost);
  EXPECT_EQ(InflationCost(0.2, o), kInscribedCost);
  EXPECT_EQ(InflationCost(0.34, o), kInscribedCost);
  // 252 * exp(-3 * (0.5 - 0.34)) = 155.9
  EXPECT_EQ(InflationCost(0.5, o), 155);
  // 252 * exp(-3 * 0.66) = 34.8
  EXPECT_EQ(InflationCost(1.0, o), 34);
  EXPECT_EQ(InflationCost(1.01, o), kFreeCost);
}

TEST(DistanceTransformTest, MatchesBruteForceOnRandomGrid) {
  std::mt19937 rng(3);
  const int w = 37, h = 23;
  std::vector<uint8_t> seed(w * h, 0);
  for (auto& s : seed) s = (rng() % 40) == 0;
  const std::vector<double> d2 = SquaredDistanceTransform(seed, w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double best = 1e20;
      for (int v = 0; v < h; ++v) {
        for (int u = 0; u < w; ++u) {
          if (seed[v * w + u]) best = std::min(best, double((u - x) * (u - x) + (v - y) * (v - y)));
        }
      }
      ASSERT_DOUBLE_EQ(d2[y * w + x], best) << x << "," << y;
    }
  }
}

TEST(CostmapTest, InflatesAroundAnObstacleCell) {
  OccupancyGridMsg g = EmptyGrid(41, 41);
  g.data[20 * 41 + 20] = 100;
  const Costmap map(g, CostmapOptions{});
  EXPECT_EQ(map.cost(20, 20), kLethalCost);
  EXPECT_EQ(map.cost(25, 20), kInscribedCost);      // 0.25 m
  EXPECT_EQ(map.cost(30, 20), 155);                  // 0.50 m
  EXPECT_EQ(map.cost(26, 28), InflationCost(0.5, CostmapOptions{}));  // 6-8-10 triangle
  EXPECT_EQ(map.cost(20, 40), 34);                   // exactly 1.0 m: last inflated ring
  EXPECT_EQ(map.cost(21, 40), kFreeCost);            // 1.0012 m
  EXPECT_EQ(map.cost(0, 0), kFreeCost);
  EXPECT_FALSE(map.IsTraversable(map.CellCenter(25, 20)));
  EXPECT_TRUE(map.IsTraversable(map.CellCenter(30, 20)));
}

TEST(CostmapTest, UnknownCellsLethalOrFreeAsConfigured) {
  OccupancyGridMsg g = EmptyGrid(21, 21);
  g.data[10 * 21 + 10] = -1;
  CostmapOptions lethal;
  CostmapOptions free;
  free.unknown_is_lethal = false;
  const Costmap a(g, lethal);
  const Costmap b(g, free);
  EXPECT_EQ(a.cost(10, 10), kLethalCost);
  EXPECT_EQ(a.cost(12, 10), kInscribedCost);
  EXPECT_EQ(b.cost(10, 10), kFreeCost);
  EXPECT_EQ(b.cost(12, 10), kFreeCost);
}

TEST(CostmapTest, LethalThresholdDecidesWhatIsAWall) {
  OccupancyGridMsg g = EmptyGrid(21, 1);
  g.data[5] = 70;
  g.data[15] = 50;
  CostmapOptions o;
  o.inscribed_radius_m = 0.0;
  o.inflation_radius_m = 0.0;
  const Costmap map(g, o);
  EXPECT_EQ(map.cost(5, 0), kLethalCost);
  EXPECT_EQ(map.cost(15, 0), kFreeCost);
}

TEST(CostmapTest, OffMapIsLethal) {
  const Costmap map(EmptyGrid(10, 10), CostmapOptions{});
  EXPECT_EQ(map.CostAt({-0.01, 0.2}), kLethalCost);
  EXPECT_EQ(map.CostAt({0.2, 0.5001}), kLethalCost);
  EXPECT_EQ(map.CostAt({0.2, 0.2}), kFreeCost);
  EXPECT_FALSE(map.SegmentTraversable({0.2, 0.2}, {0.2, 0.7}));
}

TEST(CostmapTest, SegmentCheckNeverJumpsAThinDiagonalWall) {
  // A one-cell-thick diagonal wall with no inflation: sampled checks at half a cell can slip
  // between its cells; the exact traversal must not.
  OccupancyGridMsg g = EmptyGrid(40, 40);
  for (int i = 0; i < 40; ++i) g.data[i * 40 + (39 - i)] = 100;
  CostmapOptions o;
  o.inscribed_radius_m = 0.0;
  o.inflation_radius_m = 0.0;
  const Costmap map(g, o);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 2.0);
  int crossings = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 a{u(rng), u(rng)};
    const Vec2 b{u(rng), u(rng)};
    if (!map.IsTraversable(a) || !map.IsTraversable(b)) continue;
    // Sides of the wall x + y = 2 (in metres, cell centres on it).
    const bool a_below = a.x + a.y < 2.0, b_below = b.x + b.y < 2.0;
    if (a_below != b_below) {
      ++crossings;
      EXPECT_FALSE(map.SegmentTraversable(a, b)) << a.x << "," << a.y << " " << b.x << "," << b.y;
    }
  }
  EXPECT_GT(crossings, 200);
}

TEST(CostmapTest, SegmentCostIntegralIsExactPerCell) {
  // Left half cost 0, right half inflated by an obstacle column far right: use overlays instead
  // to set a known constant cost.
  Costmap map(EmptyGrid(20, 4, 0.1), CostmapOptions{});
  for (int y = 0; y < 4; ++y) {
    for (int x = 10; x < 20; ++x) map.RaiseCost(x, y, 126);  // cost 0.5
  }
  map.CommitOverlays();
  // From x = 0.5 to x = 1.5 at y = 0.2: 0.5 m at cost 0, 0.5 m at cost 0.5.
  EXPECT_NEAR(map.SegmentCostIntegral({0.5, 0.2}, {1.5, 0.2}), 0.25, 1e-9);
  EXPECT_NEAR(map.SegmentCostIntegral({1.5, 0.2}, {0.5, 0.2}), 0.25, 1e-9);
  // Diagonal from (0.5, 0.05) to (1.5, 0.35): length sqrt(1 + 0.09), half in the costly part.
  EXPECT_NEAR(map.SegmentCostIntegral({0.5, 0.05}, {1.5, 0.35}), 0.25 * std::sqrt(1.09), 1e-9);
  map.ResetOverlays();
  EXPECT_NEAR(map.SegmentCostIntegral({0.5, 0.2}, {1.5, 0.2}), 0.0, 1e-12);
}

TEST(CostmapTest, RotatedOriginTransformsBothWays) {
  OccupancyGridMsg g = EmptyGrid(20, 10, 0.1);
  g.origin = {1.0, 2.0, std::numbers::pi / 2};
  const Costmap map(g, CostmapOptions{});
  // Cell (0, 0)'s centre: 0.05 along the map's x (which points along world +y) and 0.05 along
  // its y (world -x).
  const Vec2 c = map.CellCenter(0, 0);
  EXPECT_NEAR(c.x, 0.95, 1e-12);
  EXPECT_NEAR(c.y, 2.05, 1e-12);
  int cx = -1, cy = -1;
  ASSERT_TRUE(map.WorldToCell(map.CellCenter(13, 7), cx, cy));
  EXPECT_EQ(cx, 13);
  EXPECT_EQ(cy, 7);
  Vec2 lo, hi;
  map.Bounds(lo, hi);
  EXPECT_NEAR(lo.x, 0.0, 1e-12);
  EXPECT_NEAR(hi.x, 1.0, 1e-12);
  EXPECT_NEAR(lo.y, 2.0, 1e-12);
  EXPECT_NEAR(hi.y, 4.0, 1e-12);
}

TEST(CostmapTest, ValidateGridRejectsBadGrids) {
  OccupancyGridMsg g = EmptyGrid(4, 4);
  EXPECT_EQ(ValidateGrid(g), "");
  g.data.pop_back();
  EXPECT_NE(ValidateGrid(g).find("expected width*height"), std::string::npos);
  g = EmptyGrid(4, 4);
  g.resolution_m = 0.0f;
  EXPECT_NE(ValidateGrid(g).find("resolution"), std::string::npos);
  g = EmptyGrid(0, 4);
  EXPECT_NE(ValidateGrid(g).find("empty"), std::string::npos);
}

}  // namespace
}  // namespace coopnav::global
