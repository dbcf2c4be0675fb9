#include <gtest/gtest.h>

#include <utility>

#include "perception_bridge/perception_bridge.h"
#include "tests/perception_bridge/scan_sim.h"

namespace coopnav::perception {
namespace {

using testing::World;

OdometryMsg Odom(Time t, Pose2D p) {
  OdometryMsg o;
  o.header.stamp = t;
  o.header.frame_id = "map";
  o.pose = p;
  return o;
}

// The robot turns in place at 1 rad/s; the scan is stamped 55 ms before the newest odometry.
// Placed with the pose at its stamp, the wall 3.5 m ahead lands where it is; with the newest
// pose it would be rotated by 0.055 rad (20 cm at 3.6 m).
TEST(PerceptionBridge, ScanIsPlacedWithThePoseAtItsStamp) {
  PerceptionBridge b(PerceptionOptions{});
  World world;
  world.segments.push_back({{4.5, -5.0}, {4.5, 5.0}});
  auto pose_at = [](double t) { return Pose2D{1.0, 0.0, NormalizeAngle(1.0 * (t - 10.0))}; };
  for (int i = 0; i <= 30; ++i) {
    const double t = 10.0 + 0.01 * i;
    ASSERT_EQ(b.OnOdometry(Odom(Time::FromSeconds(t), pose_at(t))), CycleStatus::kOk);
  }
  const double t_scan = 10.245;  // between two odometry samples
  const auto scan = testing::SimulateScan(pose_at(t_scan), world, 720, Time::FromSeconds(t_scan));
  const ScanInsertResult r = b.OnScan(scan);
  ASSERT_EQ(r.status, CycleStatus::kOk);
  size_t on_wall = 0, off_wall = 0;
  for (const Vec2& p : b.local_obstacles().points_in_map()) {
    if (std::abs(p.y) > 2.5) continue;
    (std::abs(p.x - 4.5) <= 0.05 ? on_wall : off_wall) += 1;
  }
  EXPECT_GT(on_wall, 50u);
  EXPECT_EQ(off_wall, 0u);
  // The obstacle query around the robot: the wall is 3.5 m ahead of it.
  EXPECT_NEAR(b.local_obstacles().Distance({1.0, 0.0}), 3.5, 0.05);

  LaserScanMsg old = scan;
  old.header.stamp = Time::FromSeconds(9.9);  // before the history
  EXPECT_EQ(b.OnScan(old).status, CycleStatus::kStaleInput);
  EXPECT_EQ(b.counters().scans_without_pose, 1u);
}

// The full pipeline: a 100 Hz tracker stream of a walking person, scans at 10 Hz stamped in
// between, odometry at 50 Hz. The person never enters the map; the wall does.
TEST(PerceptionBridge, WalkingPersonTrackedAt100HzLeavesNoTrail) {
  PerceptionBridge b(PerceptionOptions{});
  World wall;
  wall.segments.push_back({{6.01, -6.0}, {6.01, 6.0}});
  const Pose2D robot{0.0, 0.0, 0.0};
  auto person_at = [](double t) { return Vec2{3.0, -2.5 + 1.0 * (t - 1.0)}; };  // 1 m/s, +y
  for (int i = 0; i <= 500; ++i) {                                              // 5 s
    const double t = 1.0 + 0.01 * i;
    if (i % 2 == 0) b.OnOdometry(Odom(Time::FromSeconds(t), robot));
    TrackedHumansMsg m;
    m.header.stamp = Time::FromSeconds(t);
    HumanTrack h;
    h.id = 4;
    h.pose = {person_at(t).x, person_at(t).y, 1.57};
    h.radius_m = 0.3;
    m.humans.push_back(h);
    ASSERT_EQ(b.OnTrackedHumans(m), CycleStatus::kOk);
    if (i % 10 == 5 && i > 50) {
      const double ts = t - 0.004;
      World world = wall;
      world.circles.push_back({person_at(ts), 0.3});
      ASSERT_EQ(b.OnScan(testing::SimulateScan(robot, world, 720, Time::FromSeconds(ts))).status,
                CycleStatus::kOk);
    }
  }
  const ObstacleMap& map = b.obstacle_map();
  for (double y = -2.0; y <= 2.5; y += 0.05) {
    for (double x = 2.5; x <= 3.5; x += 0.05) {
      EXPECT_FALSE(map.IsOccupied({x + 0.01, y + 0.01})) << x << ", " << y;
    }
  }
  EXPECT_TRUE(map.IsOccupied({6.025, 3.5}));
  EXPECT_GT(b.counters().obstacle_map.beams_human, 500u);
  ASSERT_EQ(b.tracks().size(), 1u);
  EXPECT_NEAR(b.tracks()[0].velocity_mps.y, 1.0, 0.01);

  std::vector<HumanPrediction> pred;
  b.Predict(Time::FromSeconds(6.0), robot, pred);
  ASSERT_EQ(pred.size(), 1u);
  EXPECT_EQ(pred[0].used, PredictionMode::kConstantVelocity);  // no map: nothing is confined
  EXPECT_NEAR(pred[0].trajectory.points.back().pose.y, person_at(6.0).y + 5.0, 0.1);
}

// The inside-robot test uses the robot pose at the tracker's stamp (interpolated), and the
// newest pose when odometry lags behind the tracker.
TEST(PerceptionBridge, HumanInsideTheRobotIsDroppedUsingOdometry) {
  PerceptionBridge b(PerceptionOptions{});  // robot radius 0.35 m
  b.OnOdometry(Odom(Time::FromSeconds(1.0), {0.0, 0.0, 0.0}));
  b.OnOdometry(Odom(Time::FromSeconds(1.1), {1.0, 0.0, 0.0}));
  TrackedHumansMsg m;
  m.header.stamp = Time::FromSeconds(1.05);  // robot at (0.5, 0)
  HumanTrack inside, outside;
  inside.id = 1;
  inside.pose = {0.6, 0.1, 0.0};
  outside.id = 2;
  outside.pose = {0.0, 0.0, 0.0};  // where the robot was, 0.5 m away now
  m.humans = {inside, outside};
  ASSERT_EQ(b.OnTrackedHumans(m), CycleStatus::kOk);
  EXPECT_EQ(b.counters().tracks.inside_robot, 1u);
  ASSERT_EQ(b.tracks().size(), 1u);
  EXPECT_EQ(b.tracks()[0].id, 2u);
  m.header.stamp = Time::FromSeconds(2.0);  // odometry 0.9 s behind: newest pose (1, 0)
  m.humans = {outside};
  m.humans[0].pose = {1.1, 0.0, 0.0};
  m.humans[0].id = 3;
  ASSERT_EQ(b.OnTrackedHumans(m), CycleStatus::kOk);
  EXPECT_EQ(b.counters().tracks.inside_robot, 2u);
}

// A scanner sweeping its 720 beams over 0.1 s while the robot turns at 2 rad/s: each beam taken
// from its own pose. With deskew the wall 3.5 m ahead is straight; without, it is bent by the
// 0.2 rad the robot turned during the sweep.
std::pair<size_t, size_t> WallPointsOnOff(bool deskew) {
  PerceptionOptions o;
  o.obstacle_map.deskew_beams = deskew;
  PerceptionBridge b(o);
  World world;
  world.segments.push_back({{4.51, -6.0}, {4.51, 6.0}});
  auto pose_at = [](double t) { return Pose2D{1.0, 0.0, NormalizeAngle(2.0 * (t - 10.0))}; };
  for (int i = 0; i <= 40; ++i) {
    const double t = 10.0 + 0.01 * i;
    b.OnOdometry(Odom(Time::FromSeconds(t), pose_at(t)));
  }
  const double t0 = 10.2, dt = 0.1 / 719;
  LaserScanMsg scan = testing::SimulateScan(pose_at(t0), world, 720, Time::FromSeconds(t0));
  scan.time_increment_s = static_cast<float>(dt);
  for (size_t i = 0; i < 720; ++i) {  // re-shoot every beam from the pose at its own time
    const Pose2D p = pose_at(t0 + dt * static_cast<double>(i));
    const double a =
        p.theta + scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    const double r = testing::RayHit(p.Position(), {std::cos(a), std::sin(a)}, world);
    scan.ranges_m[i] = r > 20.0 ? std::numeric_limits<float>::infinity() : static_cast<float>(r);
  }
  EXPECT_EQ(b.OnScan(scan).status, CycleStatus::kOk);
  size_t off = 0, on = 0;
  for (const Vec2& p : b.local_obstacles().points_in_map()) {
    (std::abs(p.x - 4.525) <= 0.03 ? on : off) += 1;
  }
  return {on, off};
}

TEST(PerceptionBridge, BeamsAreDeskewedWithTheirOwnPose) {
  const auto [on, off] = WallPointsOnOff(true);
  EXPECT_GT(on, 100u);
  EXPECT_EQ(off, 0u);
  const auto [on_skewed, off_skewed] = WallPointsOnOff(false);
  EXPECT_GT(off_skewed, 20u);
  EXPECT_LT(on_skewed, on / 2);
}

}  // namespace
}  // namespace coopnav::perception
