#include "perception_bridge/obstacle_map.h"

#include <gtest/gtest.h>

#include <numbers>

#include "perception_bridge/local_obstacles.h"
#include "tests/perception_bridge/scan_sim.h"

namespace coopnav::perception {
namespace {

using testing::World;

FilteredTrack StandingHuman(Vec2 p, Time stamp, double radius = 0.3) {
  FilteredTrack t;
  t.id = 1;
  t.uid = 1;
  t.state = TrackState::kUpdated;
  t.stamp = stamp;
  t.pose = {p.x, p.y, 0.0};
  t.radius_m = radius;
  return t;
}

// Occupied octree cells whose centres lie within `r` of `c`.
int OccupiedNear(const ObstacleMap& m, Vec2 c, double r) {
  int n = 0;
  const double res = m.resolution_m();
  for (double x = c.x - r; x <= c.x + r; x += res) {
    for (double y = c.y - r; y <= c.y + r; y += res) {
      const Vec2 p{std::floor(x / res) * res + 0.5 * res, std::floor(y / res) * res + 0.5 * res};
      if ((p - c).Norm() <= r && m.IsOccupiedInOctree(p)) ++n;
    }
  }
  return n;
}

// Robot at the origin facing +x, a wall at x = 5.01 (walls are put off cell boundaries so the
// cell they fall in is unambiguous), a person at (2.5, 0), a box beside them.
struct Scene {
  World world;
  Vec2 human{2.5, 0.0};
  Scene() {
    world.segments.push_back({{5.01, -5.0}, {5.01, 5.0}});
    world.AddBox(2.3, 0.6, 2.7, 1.0);  // 0.6 m from the person's centre: outside 0.3 + 0.2
    world.circles.push_back({human, 0.3});
  }
};

TEST(ObstacleMap, StandingHumanIsNotInTheMapButWallAndBoxAre) {
  Scene s;
  ObstacleMapOptions o;  // 0.05 m, margin 0.2 m
  ObstacleMap map(o);
  const Pose2D robot{0.0, 0.0, 0.0};
  const FilteredTrack h = StandingHuman(s.human, Time::FromSeconds(1.0));
  ScanInsertResult r;
  for (int i = 0; i < 5; ++i) {
    const Time t = Time::FromSeconds(1.0 + 0.1 * i);
    r = map.InsertScan(testing::SimulateScan(robot, s.world, 720, t), robot, {&h, 1});
    ASSERT_EQ(r.status, CycleStatus::kOk);
  }
  // About 720 * (2 * asin(0.3 / 2.5)) / (1.5 pi) = 37 beams hit the person.
  EXPECT_GE(r.beams_human, 30u);
  EXPECT_LE(r.beams_human, 45u);
  EXPECT_EQ(OccupiedNear(map, s.human, 0.4), 0);
  // The wall behind them (outside their shadow) and the box next to them are obstacles.
  for (double y = -3.0; y <= 3.0; y += 0.25) {
    if (std::abs(y) < 0.6) continue;   // the person's shadow on the wall
    if (y > 1.0 && y < 2.3) continue;  // the box's shadow
    EXPECT_TRUE(map.IsOccupied({5.025, y + 0.01})) << "wall at y = " << y;
  }
  // Faces on cell boundaries land on either side of them: look within one cell.
  EXPECT_GT(OccupiedNear(map, {2.3, 0.8}, 0.06), 0);  // box front face
  EXPECT_GT(OccupiedNear(map, {2.5, 0.6}, 0.06), 0);  // box bottom face
  EXPECT_FALSE(map.IsOccupied({1.5, 0.0}));           // free in front of the person

  LocalObstacles local;
  local.Build(map, robot.Position(), 4.0, Time::FromSeconds(1.4));
  // The nearest obstacle to the person is the box's bottom face, 0.6 m away (± half a cell),
  // straight up: the person is not an obstacle to themselves.
  const NearestObstacle n = local.Nearest(s.human);
  ASSERT_TRUE(n.found);
  EXPECT_NEAR(n.distance_m, 0.6, 0.04);
  EXPECT_NEAR(n.direction.y, 1.0, 0.01);
}

TEST(ObstacleMap, WithoutTracksThePersonWouldBeAnObstacle) {
  Scene s;
  ObstacleMap map(ObstacleMapOptions{});
  const Pose2D robot{0.0, 0.0, 0.0};
  const auto r =
      map.InsertScan(testing::SimulateScan(robot, s.world, 720, Time::FromSeconds(1)), robot, {});
  EXPECT_EQ(r.beams_human, 0u);
  EXPECT_GT(OccupiedNear(map, s.human, 0.4), 5);
}

TEST(ObstacleMap, WalkingHumanLeavesNoTrail) {
  World world;
  world.segments.push_back({{5.01, -5.0}, {5.01, 5.0}});
  ObstacleMap map(ObstacleMapOptions{});
  const Pose2D robot{0.0, 0.0, 0.0};
  // 1 m/s from (2.5, -2) to (2.5, 2); scans at 10 Hz; the track is 30 ms older than each scan
  // (the bridge predicts the person to the scan's stamp with their velocity).
  for (int i = 0; i <= 40; ++i) {
    const double t = 1.0 + 0.1 * i;
    const Vec2 p{2.5, -2.0 + 0.1 * i};
    world.circles = {{p, 0.3}};
    FilteredTrack h = StandingHuman(p - Vec2{0.0, 0.03}, Time::FromSeconds(t - 0.03));
    h.velocity_mps = {0.0, 1.0};
    map.InsertScan(testing::SimulateScan(robot, world, 720, Time::FromSeconds(t)), robot, {&h, 1});
  }
  for (double y = -2.0; y <= 2.0; y += 0.1) {
    EXPECT_EQ(OccupiedNear(map, {2.5, y}, 0.45), 0) << "trail at y = " << y;
  }
  EXPECT_TRUE(map.IsOccupied({5.025, 3.01}));
}

TEST(ObstacleMap, UntrackedObstacleThatMovesAwayIsClearedByClamping) {
  World world;
  world.segments.push_back({{5.01, -5.0}, {5.01, 5.0}});
  world.AddBox(2.0, -0.2, 2.4, 0.2);
  ObstacleMap map(ObstacleMapOptions{});  // hit 0.7, miss 0.4, clamp 0.97
  const Pose2D robot{0.0, 0.0, 0.0};
  int k = 0;
  auto scan = [&] {
    map.InsertScan(testing::SimulateScan(robot, world, 720, Time::FromSeconds(1 + 0.1 * k++)),
                   robot, {});
  };
  for (int i = 0; i < 30; ++i) scan();
  ASSERT_TRUE(map.IsOccupied({2.025, 0.01}));
  world.segments.resize(1);  // the box is taken away
  // logodds(0.97) = 3.48 and logodds(0.4) = -0.405: 9 misses bring it below 0.5.
  for (int i = 0; i < 8; ++i) scan();
  EXPECT_TRUE(map.IsOccupied({2.025, 0.01}));
  scan();
  EXPECT_FALSE(map.IsOccupied({2.025, 0.01}));
}

TEST(ObstacleMap, LaserMountPoseIsApplied) {
  World world;
  world.segments.push_back({{-5.0, 3.01}, {5.0, 3.01}});  // a wall at y = 3.01 only
  ObstacleMapOptions o;
  o.laser_mount_in_base = {0.5, 0.0, std::numbers::pi / 2};  // looking left, 0.5 m ahead
  ObstacleMap map(o);
  const Pose2D robot{1.0, 0.0, 0.0};
  const Pose2D laser = Compose(robot, o.laser_mount_in_base);
  // 90 degree field of view: only the wall is seen, straight ahead of the laser.
  map.InsertScan(
      testing::SimulateScan(laser, world, 181, Time::FromSeconds(1), std::numbers::pi / 2), robot,
      {});
  EXPECT_TRUE(map.IsOccupied({1.525, 3.025}));
  EXPECT_TRUE(map.IsOccupied({0.525, 3.025}));
  EXPECT_FALSE(map.IsOccupied({1.525, 1.5}));
}

TEST(ObstacleMap, StaticMapIsMergedAndNotErasedByScans) {
  OccupancyGridMsg g;
  g.resolution_m = 0.1f;
  g.width = 100;
  g.height = 100;
  g.origin = {-5.0, -5.0, 0.0};
  g.data.assign(100 * 100, 0);
  auto set = [&](double x, double y, int8_t v) {
    g.data[static_cast<size_t>((y + 5.0) / 0.1) * 100 + static_cast<size_t>((x + 5.0) / 0.1)] = v;
  };
  set(1.05, 0.05, 100);   // in front of the laser, but the laser sees nothing there
  set(-3.05, 0.05, 100);  // behind the robot
  set(0.05, 2.05, -1);    // unknown
  ObstacleMap map(ObstacleMapOptions{});
  ASSERT_EQ(map.SetStaticMap(g), CycleStatus::kOk);
  World empty;
  const Pose2D robot{0.0, 0.0, 0.0};
  for (int i = 0; i < 20; ++i) {
    map.InsertScan(testing::SimulateScan(robot, empty, 720, Time::FromSeconds(1 + 0.1 * i)), robot,
                   {});
  }
  EXPECT_TRUE(map.IsOccupied({1.02, 0.02}));
  EXPECT_TRUE(map.IsOccupied({-3.02, 0.02}));
  EXPECT_FALSE(map.IsOccupied({0.5, 0.02}));
  EXPECT_FALSE(map.IsOccupied({0.02, 2.02}));  // unknown is free by default

  OccupancyGridMsg bad = g;
  bad.data.pop_back();
  EXPECT_EQ(map.SetStaticMap(bad), CycleStatus::kInvalidInput);
  EXPECT_EQ(map.counters().static_maps_rejected, 1u);
  EXPECT_TRUE(map.IsOccupied({1.02, 0.02}));  // old map kept
}

// The fast path (a 2-D mirror skipping no-op updates) must give exactly the octree plain
// OctoMap insertion gives: compare a map whose mirror covers everything with one whose mirror
// covers only 1 x 1 m, cell by cell, on a scene with moving people and boxes.
TEST(ObstacleMap, FastPathEqualsPlainOctoMapInsertion) {
  ObstacleMapOptions fast_o, plain_o;
  plain_o.shadow_size_m = 1.0;
  ObstacleMap fast(fast_o), plain(plain_o);
  World world;
  world.segments.push_back({{6.0, -6.0}, {6.0, 6.0}});
  world.segments.push_back({{-6.0, 4.0}, {6.0, 4.0}});
  world.AddBox(2.0, -1.0, 2.5, -0.5);
  for (int i = 0; i < 40; ++i) {
    const Pose2D robot{0.05 * i, 0.02 * i, 0.03 * i};
    world.circles = {{{3.0, -3.0 + 0.15 * i}, 0.3}, {{-2.0, 1.0 + 0.05 * i}, 0.3}};
    if (i == 20) world.segments.resize(2);  // the box is taken away
    FilteredTrack h = StandingHuman({3.0, -3.0 + 0.15 * i}, Time::FromSeconds(1 + 0.1 * i));
    const auto scan = testing::SimulateScan(robot, world, 720, Time::FromSeconds(1 + 0.1 * i));
    const auto rf = fast.InsertScan(scan, robot, {&h, 1});
    const auto rp = plain.InsertScan(scan, robot, {&h, 1});
    ASSERT_EQ(rf.beams_hit, rp.beams_hit);
  }
  ASSERT_GT(fast.shadow_cells(), 100000u);
  ASSERT_LT(plain.shadow_cells(), 1000u);
  size_t occupied = 0;
  for (double x = -8.0; x < 8.0; x += 0.05) {
    for (double y = -8.0; y < 8.0; y += 0.05) {
      const Vec2 p{x + 0.01, y + 0.01};
      const octomap::OcTreeNode* a = fast.octree().search(p.x, p.y, fast.plane_z_m());
      const octomap::OcTreeNode* b = plain.octree().search(p.x, p.y, plain.plane_z_m());
      ASSERT_EQ(a == nullptr, b == nullptr) << p.x << ", " << p.y;
      if (a != nullptr) {
        ASSERT_EQ(a->getLogOdds(), b->getLogOdds()) << p.x << ", " << p.y;
      }
      occupied += fast.IsOccupiedInOctree(p) ? 1 : 0;
    }
  }
  EXPECT_GT(occupied, 300u);
  // The window read from the mirror equals the one read from the octree's leaves.
  std::vector<uint8_t> wf, wp;
  fast.RasterizeWindow({-4.0, -4.0}, 160, 160, wf);
  plain.RasterizeWindow({-4.0, -4.0}, 160, 160, wp);
  EXPECT_EQ(wf, wp);
}

TEST(ObstacleMap, BadScansAreRejectedOrBeamsSkipped) {
  ObstacleMap map(ObstacleMapOptions{});
  const Pose2D robot{0.0, 0.0, 0.0};
  LaserScanMsg s;
  EXPECT_EQ(map.InsertScan(s, robot, {}).status, CycleStatus::kInvalidInput);  // no beams
  s.ranges_m = {1.0f, std::nanf(""), -1.0f, 0.01f, 2.0f};
  s.angle_min_rad = -0.1f;
  s.angle_increment_rad = 0.05f;
  s.range_min_m = 0.05f;
  s.range_max_m = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(map.InsertScan(s, robot, {}).status, CycleStatus::kInvalidInput);
  s.range_max_m = 20.0f;
  EXPECT_EQ(map.InsertScan(s, Pose2D{std::nan(""), 0.0, 0.0}, {}).status,
            CycleStatus::kInvalidInput);
  EXPECT_EQ(map.InsertScan(s, Pose2D{1e12, 0.0, 0.0}, {}).status, CycleStatus::kInvalidInput);
  const auto r = map.InsertScan(s, robot, {});
  EXPECT_EQ(r.status, CycleStatus::kOk);
  EXPECT_EQ(r.beams_hit, 2u);
  EXPECT_EQ(r.beams_invalid, 3u);
  EXPECT_EQ(map.counters().scans_rejected, 4u);
}

}  // namespace
}  // namespace coopnav::perception
