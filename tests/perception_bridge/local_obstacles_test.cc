#include "perception_bridge/local_obstacles.h"

#include <gtest/gtest.h>

#include <random>

namespace coopnav::perception {
namespace {

TEST(LocalObstacles, EmptyWindowHasNoObstacle) {
  LocalObstacles l;
  l.BuildFromGrid(std::vector<uint8_t>(100, 0), 10, 10, 0.1, {0, 0}, Time{});
  EXPECT_FALSE(l.Nearest({0.5, 0.5}).found);
  EXPECT_TRUE(l.points_in_map().empty());
}

TEST(LocalObstacles, SingleObstacleDistanceAndDirection) {
  std::vector<uint8_t> g(20 * 10, 0);
  g[3 * 20 + 15] = 1;  // cell (15, 3): centre (1.55, 0.35) with origin (0, 0), 0.1 m
  LocalObstacles l;
  l.BuildFromGrid(g, 20, 10, 0.1, {0.0, 0.0}, Time{});
  ASSERT_EQ(l.points_in_map().size(), 1u);
  const NearestObstacle n = l.Nearest({0.35, 0.35});
  ASSERT_TRUE(n.found);
  EXPECT_NEAR(n.distance_m, 1.2, 1e-9);
  EXPECT_NEAR(n.direction.x, 1.0, 1e-9);
  EXPECT_NEAR(n.direction.y, 0.0, 1e-9);
  const NearestObstacle diag = l.Nearest({1.25, 0.75});  // dx = 0.3, dy = -0.4
  EXPECT_NEAR(diag.distance_m, 0.5, 1e-9);
  EXPECT_NEAR(diag.direction.x, 0.6, 1e-9);
  EXPECT_NEAR(diag.direction.y, -0.8, 1e-9);
  EXPECT_FALSE(l.Nearest({-1.0, 0.35}).inside_window);
  EXPECT_NEAR(l.Nearest({-1.0, 0.35}).distance_m, 2.55, 1e-9);  // via the border cell
}

TEST(LocalObstacles, FeatureTransformMatchesBruteForceOnRandomGrids) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const int nx = 5 + trial * 3 % 37, ny = 4 + trial * 7 % 41;
    std::bernoulli_distribution occ(trial % 3 == 0 ? 0.01 : 0.1);
    std::vector<uint8_t> g(static_cast<size_t>(nx) * ny);
    for (auto& c : g) c = occ(rng) ? 1 : 0;
    LocalObstacles l;
    l.BuildFromGrid(g, nx, ny, 0.05, {-1.0, 2.0}, Time{});
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        const Vec2 p{-1.0 + (ix + 0.5) * 0.05, 2.0 + (iy + 0.5) * 0.05};
        double best = std::numeric_limits<double>::infinity();
        for (const Vec2& o : l.points_in_map()) best = std::min(best, (o - p).Norm());
        const NearestObstacle n = l.Nearest(p);
        if (l.points_in_map().empty()) {
          ASSERT_FALSE(n.found);
        } else {
          ASSERT_TRUE(n.found);
          ASSERT_NEAR(n.distance_m, best, 1e-9) << "trial " << trial << " cell " << ix << "," << iy;
        }
      }
    }
  }
}

}  // namespace
}  // namespace coopnav::perception
