#include "global/path_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace coopnav::global {
namespace {

TEST(ResamplePathTest, FixedSpacingAlongAPolylineWithHeadings) {
  const std::vector<Vec2> pts{{0, 0}, {1.0, 0}, {1.0, 0.6}};
  const std::vector<Pose2D> out = ResamplePath(pts, 0.25, 1.0);
  // 1.6 m of arc: samples at 0, .25, ..., 1.5 and the end point.
  ASSERT_EQ(out.size(), 8u);
  for (size_t i = 1; i + 1 < out.size(); ++i) {
    // Arc length between consecutive samples is 0.25 (the corner sample straddles the bend).
    const double arc = (out[i].x + out[i].y) - (out[i - 1].x + out[i - 1].y);
    EXPECT_NEAR(arc, 0.25, 1e-9) << i;
  }
  EXPECT_NEAR(out[4].x, 1.0, 1e-9);
  EXPECT_NEAR(out[4].y, 0.0, 1e-9);
  EXPECT_NEAR(out[5].y, 0.25, 1e-9);
  EXPECT_NEAR(out.back().x, 1.0, 1e-12);
  EXPECT_NEAR(out.back().y, 0.6, 1e-12);
  EXPECT_NEAR(out[0].theta, 0.0, 1e-12);
  EXPECT_NEAR(out[5].theta, std::numbers::pi / 2, 1e-9);
  EXPECT_DOUBLE_EQ(out.back().theta, 1.0);  // the goal's heading
}

TEST(ResamplePathTest, SinglePointAndDuplicates) {
  EXPECT_EQ(ResamplePath(std::vector<Vec2>{{1, 2}}, 0.5, 0.3).size(), 1u);
  const auto out = ResamplePath(std::vector<Vec2>{{0, 0}, {0, 0}, {1, 0}}, 0.5, 0.0);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NEAR(out[1].x, 0.5, 1e-12);
}

TEST(DistanceToPathTest, PerpendicularAndEndpoints) {
  const std::vector<Pose2D> path{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}};
  EXPECT_NEAR(DistanceToPath({1, 0.5}, path), 0.5, 1e-12);
  EXPECT_NEAR(DistanceToPath({-1, 0}, path), 1.0, 1e-12);
  EXPECT_NEAR(DistanceToPath({3, 1}, path), 1.0, 1e-12);
  EXPECT_EQ(ClosestSegment({2.5, 1.5}, path), 1u);
  EXPECT_TRUE(std::isinf(DistanceToPath({0, 0}, std::vector<Pose2D>{})));
}

TEST(IsPathBlockedTest, DetectsAnObstacleAheadOnly) {
  OccupancyGridMsg g;
  g.resolution_m = 0.1f;
  g.width = 50;
  g.height = 10;
  g.data.assign(500, 0);
  CostmapOptions o;
  o.inscribed_radius_m = 0.1;
  o.inflation_radius_m = 0.1;
  Costmap map(g, o);
  const std::vector<Pose2D> path{{0.5, 0.5, 0}, {2.5, 0.5, 0}, {4.5, 0.5, 0}};
  EXPECT_FALSE(IsPathBlocked(map, path));
  g.data[5 * 50 + 10] = 100;  // at (1.05, 0.55): on the first segment
  map = Costmap(g, o);
  EXPECT_TRUE(IsPathBlocked(map, path));
  EXPECT_FALSE(IsPathBlocked(map, path, 1));  // already passed
  const std::vector<Vec2> pts{{0.5, 0.5}, {2.5, 0.5}};
  EXPECT_TRUE(std::isinf(PathObjective(map, pts, 1.0)));
}

TEST(PathObjectiveTest, LengthPlusWeightedCost) {
  OccupancyGridMsg g;
  g.resolution_m = 0.1f;
  g.width = 30;
  g.height = 3;
  g.data.assign(90, 0);
  Costmap map(g, CostmapOptions{});
  for (int x = 0; x < 30; ++x) map.RaiseCost(x, 1, 63);  // cost 0.25 along the middle row
  map.CommitOverlays();
  const std::vector<Vec2> pts{{0.05, 0.15}, {2.05, 0.15}, {2.95, 0.15}};
  EXPECT_NEAR(PathObjective(map, pts, 0.0), 2.9, 1e-9);
  EXPECT_NEAR(PathObjective(map, pts, 2.0), 2.9 * (1.0 + 2.0 * 0.25), 1e-9);
  EXPECT_NEAR(PolylineLength(std::span<const Vec2>(pts)), 2.9, 1e-12);
}

TEST(ToPathMsgTest, CopiesPosesAndHeader) {
  Header header{Time::FromSeconds(3.0), "map"};
  const std::vector<Pose2D> path{{1, 2, 0.5}, {3, 4, 0.0}};
  const PathMsg msg = ToPathMsg(path, header);
  ASSERT_EQ(msg.poses.size(), 2u);
  EXPECT_EQ(msg.header, header);
  EXPECT_EQ(msg.poses[1].pose, path[1]);
  EXPECT_EQ(msg.poses[1].header.frame_id, "map");
}

}  // namespace
}  // namespace coopnav::global
