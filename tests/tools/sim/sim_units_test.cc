// The simulator's pieces with hand-computed values: robot base kinematics, laser ray casting,
// the social force model, replay interpolation, paths, people models and the scenario loader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include "tools/sim/humans.h"
#include "tools/sim/replay.h"
#include "tools/sim/robot_model.h"
#include "tools/sim/scenario.h"
#include "tools/sim/sensors.h"
#include "tools/sim/social_force.h"
#include "tools/sim/world.h"

namespace coopnav::sim {
namespace {

RobotProfile DiffDrive() {
  RobotProfile p;
  p.name = "diff";
  p.drive = DriveType::kDifferential;
  p.footprint.radius_m = 0.25;
  p.limits = {0.5, 0.1, 0.0, 1.0, 0.5, 0.0, 1.0};
  return p;
}

RobotProfile Omni() {
  RobotProfile p;
  p.name = "omni";
  p.drive = DriveType::kOmnidirectional;
  p.footprint.radius_m = 0.34;
  p.limits = {0.7, 0.2, 0.4, 1.2, 0.3, 0.3, 0.4};
  return p;
}

TEST(RobotModel, DifferentialAcceleratesAtTheProfileLimit) {
  RobotModel m(DiffDrive(), 2.0, {});
  for (int i = 0; i < 200; ++i) m.Step({0.5, 0.3, 0.0}, 0.005);  // 1 s
  // 0.5 m/s^2 for 1 s: 0.5 m/s, 0.25 m; vy is not a differential drive's.
  EXPECT_NEAR(m.velocity_in_base().vx, 0.5, 1e-9);
  EXPECT_NEAR(m.pose().x, 0.25, 2e-3);
  EXPECT_DOUBLE_EQ(m.pose().y, 0.0);
  EXPECT_DOUBLE_EQ(m.velocity_in_base().vy, 0.0);
  // Braking at 2 x 0.5 m/s^2: stopped after 0.5 s, 0.125 m further.
  for (int i = 0; i < 100; ++i) m.Step({0.0, 0.0, 0.0}, 0.005);
  EXPECT_NEAR(m.velocity_in_base().vx, 0.0, 1e-9);
  EXPECT_NEAR(m.pose().x, 0.375, 2e-3);
}

TEST(RobotModel, VelocityLimitsClampTheCommand) {
  RobotModel m(DiffDrive(), 2.0, {});
  const Twist2D c = m.ClampToLimits({2.0, 1.0, -5.0});
  EXPECT_DOUBLE_EQ(c.vx, 0.5);
  EXPECT_DOUBLE_EQ(c.vy, 0.0);
  EXPECT_DOUBLE_EQ(c.omega, -1.0);
  EXPECT_DOUBLE_EQ(m.ClampToLimits({-1.0, 0.0, 0.0}).vx, -0.1);  // max backward
  EXPECT_EQ(m.ClampToLimits({NAN, 0.0, 0.0}), Twist2D{});
}

TEST(RobotModel, OmnidirectionalMovesSidewaysAndTurnsOnAnArc) {
  RobotModel m(Omni(), 2.0, {1.0, 2.0, std::numbers::pi / 2});
  for (int i = 0; i < 400; ++i) m.Step({0.0, 1.0, 0.0}, 0.005);  // 2 s, lateral limit 0.4
  EXPECT_NEAR(m.velocity_in_base().vy, 0.4, 1e-9);
  // Facing +y, "left" is -x: 0.3 m/s^2 up to 0.4 m/s (1.333 s, 0.2667 m), then 0.667 s at 0.4.
  EXPECT_NEAR(m.pose().x, 1.0 - (0.26667 + 0.26667), 3e-3);
  EXPECT_NEAR(m.pose().y, 2.0, 1e-9);
  // A differential drive at 0.5 m/s and 0.5 rad/s drives a circle of radius 1 m.
  RobotModel d(DiffDrive(), 2.0, {});
  d.Apply({0.0, 0.0, 0.0}, {0.5, 0.0, 0.5});
  for (int i = 0; i < 1257; ++i) d.Step({0.5, 0.0, 0.5}, 0.005);  // pi s: half a circle
  EXPECT_NEAR(d.pose().x, 0.0, 5e-3);
  EXPECT_NEAR(d.pose().y, 2.0, 5e-3);
}

World BoxWorld() {
  WorldSpec spec;
  spec.min_corner_in_map = {-5, -5};
  spec.max_corner_in_map = {5, 5};
  spec.rectangles.push_back({{2.0, -5.0}, {3.0, 5.0}});  // a wall whose face is x = 2
  World w;
  std::string error;
  EXPECT_TRUE(w.Build(spec, &error)) << error;
  return w;
}

TEST(Laser, RangesAgainstAWallAndAPersonAreTheHandComputedOnes) {
  const World w = BoxWorld();
  LaserSpec spec;
  spec.beams = 720;
  spec.noise_m = 0.0;
  spec.range_max_m = 20.0;
  std::mt19937_64 rng(1);
  LaserScanMsg scan;
  const Disc person{{1.0, 0.0}, 0.3};
  SimulateScan(w, {&person, 1}, {0.0, 0.0, 0.0}, spec, Time::FromSeconds(1.0), &rng, &scan);
  ASSERT_EQ(scan.ranges_m.size(), 720u);
  EXPECT_NEAR(scan.angle_min_rad, -std::numbers::pi, 1e-6);
  EXPECT_NEAR(scan.angle_increment_rad, 2 * std::numbers::pi / 720, 1e-7);
  // Beam 360 points along +x: the person's disc at 1 - 0.3 = 0.7 m.
  EXPECT_NEAR(scan.ranges_m[360], 0.7, 1e-5);
  // Beam 450 (+45 deg) misses the person and meets the wall at 2 / cos 45 = 2.8284 m.
  EXPECT_NEAR(scan.ranges_m[450], 2.0 * std::sqrt(2.0), 1e-5);
  // Beam 380 (+10 deg): the ray passes the disc at 1 * sin 10 = 0.174 m < 0.3 m: it hits the
  // disc at cos10 - sqrt(0.09 - sin^2 10) = 0.7412 m.
  const double a = 10.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(scan.ranges_m[380], std::cos(a) - std::sqrt(0.09 - std::pow(std::sin(a), 2)), 1e-5);
  // Beam 0 (-180 deg): the bounds are not walls (only the rectangle is): no return.
  EXPECT_TRUE(std::isinf(scan.ranges_m[0]));
  // Rotating the laser by +90 deg moves the wall to beam 180 (-90 deg in the laser frame).
  SimulateScan(w, {}, {0.0, 0.0, std::numbers::pi / 2}, spec, Time::FromSeconds(1.0), &rng, &scan);
  EXPECT_NEAR(scan.ranges_m[180], 2.0, 1e-5);
}

TEST(Laser, NoiseHasTheConfiguredSpread) {
  const World w = BoxWorld();
  LaserSpec spec;
  spec.noise_m = 0.05;
  std::mt19937_64 rng(7);
  LaserScanMsg scan;
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int k = 0; k < 50; ++k) {
    SimulateScan(w, {}, {0.0, 0.0, 0.0}, spec, Time::FromSeconds(1.0), &rng, &scan);
    const double e = scan.ranges_m[360] - 2.0;
    sum += e;
    sum2 += e * e;
    ++n;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.025);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.05, 0.015);
}

TEST(World, DistanceGridAndRayHelpers) {
  const World w = BoxWorld();
  Vec2 closest;
  EXPECT_NEAR(w.Distance({0.5, 1.0}, 10.0, &closest), 1.5, 1e-12);
  EXPECT_NEAR(closest.x, 2.0, 1e-12);
  EXPECT_NEAR(w.Distance({2.5, 0.0}, 10.0), -0.5, 1e-12);  // inside the wall
  EXPECT_TRUE(w.Blocked({2.5, 0.0}));
  EXPECT_TRUE(w.Blocked({6.0, 0.0}));  // outside the bounds
  EXPECT_FALSE(w.Blocked({0.0, 0.0}));
  // The grid: 200 x 200 cells of 5 cm; the cell whose centre is at x = 2.025 is a wall, the one
  // at 1.925 is free.
  const OccupancyGridMsg& g = w.grid();
  ASSERT_EQ(g.width, 200u);
  ASSERT_EQ(g.height, 200u);
  const auto cell = [&](double x, double y) {
    const auto ix = static_cast<uint32_t>((x - g.origin.x) / g.resolution_m);
    const auto iy = static_cast<uint32_t>((y - g.origin.y) / g.resolution_m);
    return g.data[iy * g.width + ix];
  };
  EXPECT_EQ(cell(2.03, 0.0), 100);
  EXPECT_EQ(cell(1.92, 0.0), 0);
  EXPECT_EQ(cell(0.0, 0.0), 0);
  EXPECT_NEAR(RaySegment({0, 0}, {0, 1}, {-1, 3}, {1, 3}), 3.0, 1e-12);
  EXPECT_TRUE(std::isinf(RaySegment({0, 0}, {0, -1}, {-1, 3}, {1, 3})));
  EXPECT_NEAR(RayCircle({0, 0}, {1, 0}, {5, 0}, 1.0), 4.0, 1e-12);
  EXPECT_TRUE(std::isinf(RayCircle({0, 0}, {1, 0}, {5, 2}, 1.0)));
}

TEST(World, MapServerFileCellsAreWallsForRaysAndDistances) {
  // A 40 x 20 map at 0.1 m with origin (-1, -1): one occupied column at image x = 30, i.e. the
  // cells [2.0, 2.1) in x, the whole height.
  const std::string base = "/tmp/coopnav_sim_map_" + std::to_string(getpid());
  {
    std::ofstream pgm(base + ".pgm");
    pgm << "P2\n40 20\n255\n";
    for (int row = 0; row < 20; ++row) {
      for (int col = 0; col < 40; ++col) pgm << (col == 30 ? 0 : 254) << " ";
      pgm << "\n";
    }
    std::ofstream yaml(base + ".yaml");
    yaml << "image: " << base << ".pgm\nresolution: 0.1\norigin: [-1.0, -1.0, 0.0]\n"
         << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  }
  WorldSpec spec;
  spec.min_corner_in_map = {-1, -1};
  spec.max_corner_in_map = {3, 1};
  spec.map_file = base + ".yaml";
  World w;
  std::string error;
  ASSERT_TRUE(w.Build(spec, &error)) << error;
  std::remove((base + ".pgm").c_str());
  std::remove((base + ".yaml").c_str());
  EXPECT_NEAR(w.CastRay({0.0, 0.0}, {1.0, 0.0}, 10.0), 2.0, 0.03);  // quarter-cell marching
  EXPECT_NEAR(w.Distance({0.5, 0.3}, 10.0), 1.5, 1e-6);  // the map stores its resolution as float
  EXPECT_TRUE(w.Blocked({2.05, 0.0}));
  EXPECT_FALSE(w.Blocked({1.9, 0.0}));
  // ... and in the daemon's grid (0.05 m cells of the scenario).
  const OccupancyGridMsg& g = w.grid();
  const auto ix = static_cast<uint32_t>((2.05 - g.origin.x) / g.resolution_m);
  const auto iy = static_cast<uint32_t>((0.0 - g.origin.y) / g.resolution_m);
  EXPECT_EQ(g.data[iy * g.width + ix], 100);
}

TEST(SocialForce, HeadOnRepulsionAndGoalForceAreTheFormulas) {
  const SocialForceParams p;
  // Head-on at 2 m, 1 m/s each: e = (1, 0), I = 2 (2, 0) + e = (5, 0), t = e, theta = 0,
  // B = 0.35 * 5 = 1.75, f_v = -exp(-2 / 1.75), f_theta = 0: F = 2.1 f_v t.
  const Vec2 f = SocialForce({{0, 0}, {1, 0}}, {{2, 0}, {-1, 0}}, p);
  EXPECT_NEAR(f.x, -2.1 * std::exp(-2.0 / 1.75), 1e-12);
  EXPECT_NEAR(f.y, 0.0, 1e-12);
  // The other slightly to the left: pushed to the right (and back).
  const Vec2 g = SocialForce({{0, 0}, {1, 0}}, {{2, 0.3}, {-1, 0}}, p);
  EXPECT_LT(g.y, 0.0);
  EXPECT_LT(g.x, 0.0);
  // Far away it vanishes.
  EXPECT_LT(SocialForce({{0, 0}, {1, 0}}, {{30, 0}, {-1, 0}}, p).Norm(), 1e-6);
  // Goal force from rest towards +x at 1 m/s: 2.0 (1 - 0) / 0.5 = 4.
  const Vec2 goal = GoalForce({{0, 0}, {0, 0}}, {1, 0}, 1.0, p);
  EXPECT_NEAR(goal.x, 4.0, 1e-12);
  // Obstacle 0.2 m away: 10 exp(-1).
  EXPECT_NEAR(ObstacleForce(0.2, {0, 1}, p).y, 10.0 * std::exp(-1.0), 1e-12);
  // Integration clamps to the desired speed.
  SfmAgent a{{0, 0}, {0.9, 0}};
  IntegrateSfm({100, 0}, 1.0, 0.1, &a);
  EXPECT_NEAR(a.velocity.x, 1.0, 1e-12);
  EXPECT_NEAR(a.position.x, 0.1, 1e-12);
}

TEST(Replay, InterpolatesSmoothlyInTheWindowRotatedAndOffset) {
  const std::string file = "/tmp/coopnav_sim_replay_" + std::to_string(getpid()) + ".txt";
  {
    std::ofstream out(file);
    // Pedestrian 3 walks +x at 1 m/s (0.4 m per 10 frames) from frame 0 to 400 (16 s);
    // pedestrian 4 only exists before the window.
    for (int f = 0; f <= 400; f += 10) out << f << "\t3\t" << 0.04 * f << "\t0.5\n";
    for (int f = 0; f <= 50; f += 10) out << f << "\t4\t0\t0\n";
  }
  ReplaySpec spec;
  spec.enabled = true;
  spec.file = file;
  spec.window_length_s = 8.0;
  spec.rotate_rad = std::numbers::pi / 2;
  spec.offset_in_map = {1.0, 2.0};
  ReplayCrowd crowd;
  std::string error;
  ASSERT_TRUE(crowd.Load(spec, 4.0, &error)) << error;
  std::remove(file.c_str());
  ASSERT_EQ(crowd.size(), 1u);
  EXPECT_EQ(crowd.track_id(0), 1003u);
  // Simulation t = 1.13 s is file time 5.13 s: x = 5.13, y = 0.5; rotated by 90 deg
  // (x, y) -> (-y, x), then offset: (1 - 0.5, 2 + 5.13).
  const auto s = crowd.At(0, 1.13);
  ASSERT_TRUE(s.active);
  EXPECT_NEAR(s.pose_in_map.x, 0.5, 1e-6);
  EXPECT_NEAR(s.pose_in_map.y, 7.13, 1e-6);
  EXPECT_NEAR(s.velocity_in_map.x, 0.0, 1e-6);
  EXPECT_NEAR(s.velocity_in_map.y, 1.0, 1e-6);
  EXPECT_NEAR(s.pose_in_map.theta, std::numbers::pi / 2, 1e-6);
  EXPECT_FALSE(crowd.At(0, 9.0).active);  // after the window
}

TEST(Path, ArcLengthProjectionAndLateralOffset) {
  const Polyline p({{0, 0}, {4, 0}, {4, 3}});
  EXPECT_DOUBLE_EQ(p.length(), 7.0);
  EXPECT_NEAR(p.At(5.0).x, 4.0, 1e-12);
  EXPECT_NEAR(p.At(5.0).y, 1.0, 1e-12);
  EXPECT_NEAR(p.Project({2.0, 0.5}), 2.0, 1e-12);
  EXPECT_NEAR(p.Lateral({2.0, 0.5}, 2.0), 0.5, 1e-12);   // left of travel
  EXPECT_NEAR(p.Lateral({4.5, 2.0}, 6.0), -0.5, 1e-12);  // right of the second leg
}

HumanSpec Walker(HumanModel model) {
  HumanSpec h;
  h.id = 1;
  h.model = model;
  h.speed_mps = 1.0;
  h.start_in_map = {0.0, 0.0};
  h.goal_in_map = {6.0, 0.0};
  h.start_delay_s = 1.0;
  return h;
}

World OpenWorld() {
  WorldSpec spec;
  spec.min_corner_in_map = {-10, -10};
  spec.max_corner_in_map = {10, 10};
  World w;
  std::string error;
  EXPECT_TRUE(w.Build(spec, &error)) << error;
  return w;
}

TEST(Humans, PathFollowerWalksAtConstantSpeedAfterItsDelay) {
  const World w = OpenWorld();
  SimHuman h(Walker(HumanModel::kPathFollower), Polyline({{0, 0}, {6, 0}}));
  const Neighbour robot{true, {3.0, 0.0}, {}, 0.3};  // blind to it
  double t = 0.0;
  for (; t < 4.0 - 1e-9; t += 0.005) h.Step(t, 0.005, w, {}, robot);
  EXPECT_NEAR(h.position().x, 3.0, 1e-6);  // 3 s of walking
  EXPECT_NEAR(h.velocity().x, 1.0, 1e-6);
  for (; t < 8.0; t += 0.005) h.Step(t, 0.005, w, {}, robot);
  EXPECT_TRUE(h.done());
  EXPECT_NEAR(h.goal_time_s(), 7.0, 0.006);
  EXPECT_NEAR(h.path_length_m(), 6.0, 1e-6);
}

TEST(Humans, CooperativeAdoptsAReasonableProposalAndRefusingTakesTheOtherSide) {
  const World w = OpenWorld();
  const Neighbour robot{true, {4.0, 0.0}, {-0.5, 0.0}, 0.34};
  // A proposal to pass on the left (+y) of the robot.
  std::vector<Vec2> band;
  std::vector<double> times;  // 1 m/s along x from t = 2 s
  for (int i = 0; i <= 10; ++i) {
    band.push_back({1.0 + 0.3 * i, 0.06 * i});
    times.push_back(2.0 + 0.3 * i);
  }
  SimHuman coop(Walker(HumanModel::kCooperative), Polyline({{0, 0}, {6, 0}}));
  SimHuman refusing(Walker(HumanModel::kRefusing), Polyline({{0, 0}, {6, 0}}));
  double t = 0.0;
  for (; t < 2.0 - 1e-9; t += 0.005) {
    coop.Step(t, 0.005, w, {}, robot);
    refusing.Step(t, 0.005, w, {}, robot);
  }
  ASSERT_NEAR(coop.position().x, 1.0, 1e-6);
  coop.OnProposal(t, band, times, robot, w);
  refusing.OnProposal(t, band, times, robot, w);
  EXPECT_EQ(coop.proposals_adopted(), 1);
  for (; t < 4.0 - 1e-9; t += 0.005) {
    coop.Step(t, 0.005, w, {}, robot);
    refusing.Step(t, 0.005, w, {}, robot);
  }
  EXPECT_GT(coop.position().y, 0.3);       // on the proposed side
  EXPECT_LT(refusing.position().y, -0.5);  // the other one
  // A proposal that starts elsewhere (2 m away) is not reasonable.
  SimHuman other(Walker(HumanModel::kCooperative), Polyline({{0, 0}, {6, 0}}));
  for (double u = 0.0; u < 2.0 - 1e-9; u += 0.005) other.Step(u, 0.005, w, {}, robot);
  std::vector<Vec2> far = band;
  for (Vec2& p : far) p.y += 2.0;
  other.OnProposal(2.0, far, times, robot, w);
  EXPECT_EQ(other.proposals_adopted(), 0);
}

// The proposal is a trajectory: a cooperative person asked to wait 1 s and then walk at half
// its speed does so, and once the proposal's time is over walks on at its own speed.
TEST(Humans, CooperativeFollowsTheProposalsTiming) {
  const World w = OpenWorld();
  const Neighbour robot{true, {4.0, 1.0}, {}, 0.34};
  SimHuman coop(Walker(HumanModel::kCooperative), Polyline({{0, 0}, {8, 0}}));
  double t = 0.0;
  for (; t < 2.0 - 1e-9; t += 0.005) coop.Step(t, 0.005, w, {}, robot);
  ASSERT_NEAR(coop.position().x, 1.0, 1e-6);
  std::vector<Vec2> band{{1.0, 0.0}, {1.0, 0.0}};
  std::vector<double> times{2.0, 3.0};
  for (int i = 1; i <= 10; ++i) {
    band.push_back({1.0 + 0.1 * i, 0.0});  // 0.5 m/s
    times.push_back(3.0 + 0.2 * i);
  }
  coop.OnProposal(t, band, times, robot, w);
  ASSERT_EQ(coop.proposals_adopted(), 1);
  for (; t < 3.0 - 1e-9; t += 0.005) coop.Step(t, 0.005, w, {}, robot);
  EXPECT_NEAR(coop.position().x, 1.0, 0.02);  // waited
  for (; t < 4.0 - 1e-9; t += 0.005) coop.Step(t, 0.005, w, {}, robot);
  EXPECT_NEAR(coop.position().x, 1.5, 0.02);  // half speed
  EXPECT_NEAR(coop.velocity().x, 0.5, 0.02);
  for (; t < 6.0 - 1e-9; t += 0.005) coop.Step(t, 0.005, w, {}, robot);
  EXPECT_NEAR(coop.velocity().x, 1.0, 1e-6);  // its own pace after the proposal
  EXPECT_NEAR(coop.position().x, 3.0, 0.05);
}

// The planner predicts a person at constant velocity, beyond a goal it does not know: a
// cooperative person follows such a proposal to their goal and stops there, instead of walking
// on to the band's end and back (which counted 2-7 m of "detour" against the robot at the door).
// A proposal through the map's edge is not reasonable at all.
TEST(Humans, CooperativeFollowsAProposalToItsGoalNotPastIt) {
  const World w = OpenWorld();  // bounds +-10 m
  const Neighbour robot{true, {-5.0, 5.0}, {}, 0.34};
  HumanSpec spec = Walker(HumanModel::kCooperative);
  spec.start_delay_s = 0.0;
  SimHuman coop(spec, Polyline({{0, 0}, {6, 0}}));
  double t = 0.0;
  for (; t < 2.0 - 1e-9; t += 0.005) coop.Step(t, 0.005, w, {}, robot);
  ASSERT_NEAR(coop.position().x, 2.0, 1e-6);
  // 1 m/s along the path, 0.2 m to its left, for 7 s: 3 m beyond the goal.
  std::vector<Vec2> band;
  std::vector<double> times;
  for (int i = 0; i <= 10; ++i) {
    band.push_back({2.0 + 0.7 * i, i == 0 ? 0.0 : 0.2});
    times.push_back(t + 0.7 * i);
  }
  coop.OnProposal(t, band, times, robot, w);
  ASSERT_EQ(coop.proposals_adopted(), 1);
  for (; t < 14.0; t += 0.005) coop.Step(t, 0.005, w, {}, robot);
  EXPECT_TRUE(coop.done());
  EXPECT_NEAR(coop.position().x, 6.0, 0.05);
  EXPECT_NEAR(coop.position().y, 0.0, 0.05);
  EXPECT_LT(coop.path_length_m(), 6.0 + 0.1);  // the 0.2 m step aside and back, no more
  EXPECT_LT(coop.goal_time_s(), 6.2);

  // The same proposal 6 m further on, through the map's edge at x = 10: not adopted.
  SimHuman other(spec, Polyline({{0, 0}, {12, 0}}));
  for (double u = 0.0; u < 8.0 - 1e-9; u += 0.005) other.Step(u, 0.005, w, {}, robot);
  ASSERT_NEAR(other.position().x, 8.0, 1e-6);
  std::vector<Vec2> edge = band;
  for (Vec2& p : edge) p.x += 6.0;
  other.OnProposal(8.0, edge, times, robot, w);
  EXPECT_EQ(other.proposals_adopted(), 0);
}

// A cooperative person sees the robot: walking its path into a standing robot it stops 5 cm
// short and goes on once the robot has moved; a path follower (the paper's teleport
// controller) stays blind and walks through.
TEST(Humans, CooperativeStopsShortOfTheRobotAPathFollowerDoesNot) {
  const World w = OpenWorld();
  SimHuman coop(Walker(HumanModel::kCooperative), Polyline({{0, 0}, {8, 0}}));
  SimHuman blind(Walker(HumanModel::kPathFollower), Polyline({{0, 0}, {8, 0}}));
  Neighbour robot{true, {4.0, 0.0}, {}, 0.34};
  double t = 0.0;
  // Reaches the robot at t = 1 + (4 - 0.69) = 4.31 s; waits there less than the detour delay.
  for (; t < 5.0 - 1e-9; t += 0.005) {
    coop.Step(t, 0.005, w, {}, robot);
    blind.Step(t, 0.005, w, {}, robot);
  }
  const double surface = (coop.position() - robot.position).Norm() - 0.34 - 0.3;
  EXPECT_GE(surface, 0.05 - 1e-9);
  EXPECT_LT(surface, 0.06);
  EXPECT_EQ(coop.detours(), 0);
  robot.position = {4.0, 2.0};  // out of the way
  for (; t < 7.0 - 1e-9; t += 0.005) {
    coop.Step(t, 0.005, w, {}, robot);
    blind.Step(t, 0.005, w, {}, {true, {4.0, 0.0}, {}, 0.34});
  }
  EXPECT_GT(blind.position().x, 5.0);  // walked through the robot
  EXPECT_GT(coop.position().x, 4.5);
  EXPECT_EQ(coop.detours(), 0);  // walked on along its own path
}

// Surface distance from a person to the robot (radii 0.3 and 0.34).
double Surface(const SimHuman& h, const Neighbour& robot) {
  return (h.position() - robot.position).Norm() - 0.34 - 0.3;
}

// A robot that keeps standing in a cooperative person's way: after 1 s of waiting 5 cm short
// the person walks round it to their goal, never closer than the 5 cm they stopped at.
TEST(Humans, CooperativeWalksAroundARobotThatKeepsStandingInTheWay) {
  const World w = OpenWorld();
  SimHuman coop(Walker(HumanModel::kCooperative), Polyline({{0, 0}, {8, 0}}));
  const Neighbour robot{true, {4.0, 0.0}, {}, 0.34};
  double t = 0.0;
  double closest = 1e9;
  double waited_s = 0.0;
  for (; t < 15.0 && !coop.done(); t += 0.005) {
    coop.Step(t, 0.005, w, {}, robot);
    closest = std::min(closest, Surface(coop, robot));
    if (t > 1.0 && coop.velocity().Norm() < 1e-9) waited_s += 0.005;
  }
  EXPECT_TRUE(coop.done());
  EXPECT_EQ(coop.detours(), 1);
  EXPECT_GE(closest, 0.05 - 1e-9);
  EXPECT_NEAR(waited_s, 1.0, 0.02);
  EXPECT_NEAR(coop.position().x, 6.0, 1e-6);  // its goal
  // Round the robot costs little more than the 6 m of the straight walk.
  EXPECT_GT(coop.path_length_m(), 6.0);
  EXPECT_LT(coop.path_length_m(), 7.0);
}

// The confined corridor's squeeze (1.7 m wide, the robot 0.27 m off the centre towards one
// wall): the person passes on the other side with centimetres to spare, as a person squeezes
// past; where the robot stands in the middle of a 1.2 m corridor there is no way round and the
// person keeps waiting 5 cm short.
TEST(Humans, CooperativeSqueezesPastWhereThereIsRoomAndWaitsWhereThereIsNone) {
  auto corridor = [](double half_width_m) {
    WorldSpec spec;
    spec.min_corner_in_map = {-1, -2};
    spec.max_corner_in_map = {9, 2};
    spec.rectangles = {{{-1, -2}, {9, -half_width_m}}, {{-1, half_width_m}, {9, 2}}};
    World w;
    std::string error;
    EXPECT_TRUE(w.Build(spec, &error)) << error;
    return w;
  };
  {
    const World w = corridor(0.85);
    HumanSpec spec = Walker(HumanModel::kCooperative);
    spec.start_in_map = {0.0, 0.1};
    spec.goal_in_map = {8.0, 0.1};
    SimHuman coop(spec, Polyline({spec.start_in_map, spec.goal_in_map}));
    const Neighbour robot{true, {4.0, -0.27}, {}, 0.34};
    double closest = 1e9;
    for (double t = 0.0; t < 20.0 && !coop.done(); t += 0.005) {
      coop.Step(t, 0.005, w, {}, robot);
      closest = std::min(closest, Surface(coop, robot));
    }
    EXPECT_TRUE(coop.done());
    EXPECT_EQ(coop.detours(), 1);
    EXPECT_GE(closest, 0.05 - 1e-9);
  }
  {
    const World w = corridor(0.6);
    SimHuman coop(Walker(HumanModel::kCooperative), Polyline({{0, 0}, {8, 0}}));
    const Neighbour robot{true, {4.0, 0.0}, {}, 0.34};
    for (double t = 0.0; t < 10.0; t += 0.005) coop.Step(t, 0.005, w, {}, robot);
    EXPECT_FALSE(coop.done());
    EXPECT_EQ(coop.detours(), 0);
    EXPECT_NEAR(Surface(coop, robot), 0.05, 0.01);
  }
}

TEST(Humans, SocialForcePersonAvoidsAStandingRobot) {
  const World w = OpenWorld();
  HumanSpec spec = Walker(HumanModel::kSocialForce);
  spec.start_delay_s = 0.0;
  spec.start_in_map = {0.0, 0.05};
  spec.goal_in_map = {6.0, 0.05};
  SimHuman h(spec, Polyline({spec.start_in_map, spec.goal_in_map}));
  const Neighbour robot{true, {3.0, 0.0}, {}, 0.34};
  double closest = 1e9;
  for (double t = 0.0; t < 12.0 && !h.done(); t += 0.005) {
    h.Step(t, 0.005, w, {}, robot);
    closest = std::min(closest, (h.position() - robot.position).Norm());
  }
  EXPECT_TRUE(h.done());
  EXPECT_GT(closest, 0.64);  // never overlaps the robot (radii 0.3 + 0.34)
}

std::string LoadError(const std::string& text) {
  Scenario s;
  std::string error;
  EXPECT_FALSE(ParseScenario(text, "t", "/tmp", &s, &error));
  return error;
}

constexpr const char* kMinimal = R"(
time_limit_s: 10
world:
  bounds_m: [-1, -1, 5, 1]
robot:
  start_pose: [0, 0, 0]
  goal_pose: [4, 0, 0]
)";

TEST(ScenarioLoader, ReadsAMinimalFileAndDefaults) {
  Scenario s;
  std::string error;
  ASSERT_TRUE(ParseScenario(kMinimal, "mini", "/tmp", &s, &error)) << error;
  EXPECT_EQ(s.name, "mini");
  EXPECT_DOUBLE_EQ(s.time_limit_s, 10.0);
  EXPECT_EQ(s.sensors.laser.beams, 720);
  EXPECT_DOUBLE_EQ(s.sensors.laser.rate_hz, 40.0);
  EXPECT_DOUBLE_EQ(s.sensors.odom_rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(s.sensors.tracks_rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(s.robot.goal_in_map.x, 4.0);
}

TEST(ScenarioLoader, ErrorsNameTheKey) {
  const std::string base(kMinimal);
  EXPECT_NE(LoadError(base + "colour: red\n").find("colour"), std::string::npos);
  std::string e = LoadError(std::string(kMinimal).replace(base.find("10"), 2, "0"));
  EXPECT_NE(e.find("time_limit_s"), std::string::npos) << e;
  e = LoadError(
      base +
      "humans:\n  - {id: 1, model: flying, speed_mps: 1, start_xy_m: [0, 0], goal_xy_m: [1, 0]}\n");
  EXPECT_NE(e.find("model"), std::string::npos) << e;
  EXPECT_NE(e.find("flying"), std::string::npos) << e;
  e = LoadError(base +
                "humans:\n  - {id: 1, model: cooperative, speed_mps: 9, start_xy_m: [0, 0], "
                "goal_xy_m: [1, 0]}\n");
  EXPECT_NE(e.find("speed_mps"), std::string::npos) << e;
  e = LoadError(base +
                "humans:\n  - {id: 1, model: cooperative, speed_mps: 1, start_xy_m: [0, 0], "
                "goal_xy_m: [1, 0], wings: 2}\n");
  EXPECT_NE(e.find("wings"), std::string::npos) << e;
  e = LoadError(std::string(kMinimal).replace(base.find("[-1, -1, 5, 1]"), 14, "[5, -1, -1, 1]"));
  EXPECT_NE(e.find("bounds_m"), std::string::npos) << e;
  e = LoadError(base + "sensors:\n  laser: {beams: 1}\n");
  EXPECT_NE(e.find("sensors.laser.beams"), std::string::npos) << e;
}

TEST(ScenarioLoader, FilesUnderTheSharedMaterialsDoNotDependOnWhereTheCheckoutIs) {
  const std::string replay =
      "replay:\n  file: ${COOPNAV_SHARED_DIR}/data/pedestrians/biwi_hotel.txt\n"
      "  window_start_s: 390\n  window_length_s: 30\n";
  // Without the environment variable: the build's shared directory.
  ASSERT_EQ(unsetenv("COOPNAV_SHARED_DIR"), 0);
  Scenario s;
  std::string error;
  ASSERT_TRUE(ParseScenario(std::string(kMinimal) + replay, "t", "/nowhere", &s, &error)) << error;
  EXPECT_EQ(s.replay.file, std::string(COOPNAV_SHARED_DIR) + "/data/pedestrians/biwi_hotel.txt");

  // The environment's directory wins over the build's, so an installed tool can be pointed at
  // the materials; a missing file is reported under its key.
  ASSERT_EQ(setenv("COOPNAV_SHARED_DIR", "/nowhere/shared", 1), 0);
  std::string e = LoadError(std::string(kMinimal) + replay);
  ASSERT_EQ(unsetenv("COOPNAV_SHARED_DIR"), 0);
  EXPECT_NE(e.find("replay.file"), std::string::npos) << e;
  EXPECT_NE(e.find("/nowhere/shared/data/pedestrians/biwi_hotel.txt"), std::string::npos) << e;

  // No other variable is expanded.
  e = LoadError(std::string(kMinimal) +
                "replay:\n  file: ${HOME}/hotel.txt\n  window_start_s: 0\n"
                "  window_length_s: 30\n");
  EXPECT_NE(e.find("replay.file"), std::string::npos) << e;
  EXPECT_NE(e.find("only ${COOPNAV_SHARED_DIR}"), std::string::npos) << e;
}

TEST(ScenarioLoader, ShippedScenariosLoad) {
  for (const char* name : {"corridor", "confined_corridor", "door", "open_area_two_humans",
                           "circle_crossing", "crowd_hotel"}) {
    Scenario s;
    std::string error;
    EXPECT_TRUE(LoadScenario(
        std::string(COOPNAV_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml", &s, &error))
        << name << ": " << error;
    EXPECT_EQ(s.name, name);
  }
}

}  // namespace
}  // namespace coopnav::sim
