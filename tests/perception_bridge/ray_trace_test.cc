#include "perception_bridge/ray_trace.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <random>
#include <vector>

namespace coopnav::perception {
namespace {

struct Cell {
  int64_t x, y;
  friend bool operator==(const Cell&, const Cell&) = default;
};

std::vector<Cell> Trace(double x0, double y0, double x1, double y1) {
  std::vector<Cell> cells;
  TraceRayCells(x0, y0, x1, y1, [&](int64_t x, int64_t y) { cells.push_back({x, y}); });
  return cells;
}

TEST(TraceRayCells, AxisAlignedAndDiagonalByHand) {
  EXPECT_EQ(Trace(0.5, 0.5, 3.5, 0.5), (std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_EQ(Trace(0.5, 0.5, 0.5, -1.5), (std::vector<Cell>{{0, 0}, {0, -1}}));
  EXPECT_EQ(Trace(0.2, 0.5, 2.2, 1.5), (std::vector<Cell>{{0, 0}, {1, 0}, {1, 1}}));
  EXPECT_TRUE(Trace(0.2, 0.3, 0.8, 0.9).empty());  // same cell: nothing before the end cell
}

// Against OctoMap's own 3-D ray casting on the same plane: identical cells for generic rays,
// and always a 4-connected walk of |di| + |dj| cells ending next to the end cell.
TEST(TraceRayCells, MatchesOctomapComputeRayKeys) {
  octomap::OcTree tree(0.05);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  int identical = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double x0 = u(rng), y0 = u(rng);
    const double x1 = x0 + u(rng), y1 = y0 + u(rng);
    const std::vector<Cell> ours = Trace(x0 / 0.05, y0 / 0.05, x1 / 0.05, y1 / 0.05);
    const int64_t ex = static_cast<int64_t>(std::floor(x1 / 0.05));
    const int64_t ey = static_cast<int64_t>(std::floor(y1 / 0.05));
    ASSERT_EQ(static_cast<int64_t>(ours.size()),
              std::abs(ex - static_cast<int64_t>(std::floor(x0 / 0.05))) +
                  std::abs(ey - static_cast<int64_t>(std::floor(y0 / 0.05))));
    for (size_t k = 1; k < ours.size(); ++k) {
      ASSERT_EQ(std::abs(ours[k].x - ours[k - 1].x) + std::abs(ours[k].y - ours[k - 1].y), 1);
    }
    if (!ours.empty()) {
      ASSERT_EQ(std::abs(ours.back().x - ex) + std::abs(ours.back().y - ey), 1);
    }
    octomap::KeyRay ray;
    ASSERT_TRUE(tree.computeRayKeys(
        octomap::point3d(static_cast<float>(x0), static_cast<float>(y0), 0.025f),
        octomap::point3d(static_cast<float>(x1), static_cast<float>(y1), 0.025f), ray));
    std::vector<Cell> theirs;
    for (const auto& k : ray) theirs.push_back({k[0] - 32768, k[1] - 32768});
    identical += ours == theirs ? 1 : 0;
  }
  // Differences only where float (OctoMap) and double (ours) round a crossing differently.
  EXPECT_GE(identical, n * 98 / 100);
}

}  // namespace
}  // namespace coopnav::perception
