// Navigator inputs that need a whole cycle to observe: external human paths reach the
// prediction (and only in a mode that uses them).
#include "daemon/navigator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "daemon/config_loader.h"
#include "global/ompl_log.h"

namespace coopnav::daemon {
namespace {

OccupancyGridMsg Room() {
  OccupancyGridMsg m;
  m.header.frame_id = "map";
  m.resolution_m = 0.1f;
  m.width = 120;
  m.height = 80;
  m.origin = {-6.0, -4.0, 0.0};
  m.data.assign(m.width * m.height, 0);
  for (uint32_t x = 0; x < m.width; ++x) m.data[x] = m.data[(m.height - 1) * m.width + x] = 100;
  return m;
}

NavigatorOptions Options() {
  global::InstallOmplLogToSpdlog();
  NavigatorOptions o =
      LoadConfig(std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml").options;
  o.global_planner.planner.planner = global::PlannerType::kRrtStar;
  o.global_planner.planner.max_evaluations = 2000;
  o.global_planner.planner.time_budget_s = 5.0;
  o.global_planner.planner.warmup_time_s = 0.0;
  o.global_planner.planner.random_seed = 3;
  return o;
}

// One cycle's inputs: the robot at the origin, person 5 standing at (3, 1) and an external path
// for person 5 (walking to (3, -3)).
void FeedInputs(Navigator& nav, Time now) {
  {
    OdometryMsg odom;
    odom.header = {now, "map"};
    nav.OnOdometry(odom, now);
    LaserScanMsg scan;
    scan.header = {now, "base_laser"};
    scan.angle_min_rad = -3.0f;
    scan.angle_increment_rad = 0.05f;
    scan.angle_max_rad = -3.0f + 0.05f * 119;
    scan.range_min_m = 0.05f;
    scan.range_max_m = 10.0f;
    scan.ranges_m.assign(120, INFINITY);
    nav.OnScan(scan, now);
    TrackedHumansMsg tracks;
    tracks.header = {now, "map"};
    HumanTrack h;
    h.id = 5;
    h.pose = {3.0, 1.0, -M_PI / 2};
    tracks.humans.push_back(h);
    nav.OnTrackedHumans(tracks, now);
    CooperativePlanMsg paths;  // person 5 will walk to (3, -3)
    paths.header = {now, "map"};
    HumanTrajectoryMsg t;
    t.human_id = 5;
    for (int i = 0; i <= 8; ++i) {
      TrajectoryPointMsg pt;
      pt.pose = {3.0, 1.0 - 0.5 * i, -M_PI / 2};
      pt.time_from_start = Duration::FromSeconds(0.5 * i);
      t.points.push_back(pt);
    }
    paths.humans.push_back(t);
    nav.OnHumanPaths(paths, now);
  }
}

// Runs `cycles` lockstep cycles of FeedInputs; returns the last predictions.
std::vector<perception::HumanPrediction> RunWithExternalPaths(perception::PredictionMode mode,
                                                              int cycles) {
  const NavigatorOptions o = Options();
  ManualClock clock(Time::FromSeconds(500.0));
  Navigator nav(o, &clock, /*worker_threaded=*/false);
  RuntimeParameters p = RuntimeParametersOf(o);
  p.prediction_mode = mode;  // run-time switchable
  nav.ApplyRuntime(p);
  nav.OnMap(Room());
  nav.OnGoal(PoseStampedMsg{{clock.Now(), "map"}, {5.0, 0.0, 0.0}});
  for (int k = 0; k < cycles; ++k) {
    clock.Advance(Duration::FromSeconds(0.1));
    FeedInputs(nav, clock.Now());
    nav.Tick(clock.Now());
  }
  return nav.predictions();
}

TEST(Navigator, ExternalHumanPathsReachThePrediction) {
  const auto predictions = RunWithExternalPaths(perception::PredictionMode::kExternal, 30);
  ASSERT_EQ(predictions.size(), 1u) << "no planning cycle predicted person 5";
  const auto& p = predictions[0];
  EXPECT_EQ(p.used, perception::PredictionMode::kExternal);
  ASSERT_FALSE(p.trajectory.points.empty());
  // A standing person predicted along the external path: moving towards (3, -3).
  EXPECT_LT(p.trajectory.points.back().pose.y, -1.0);
  EXPECT_NEAR(p.trajectory.points.back().pose.x, 3.0, 0.2);
}

TEST(Navigator, ConstantVelocityModeIgnoresExternalPaths) {
  const auto predictions = RunWithExternalPaths(perception::PredictionMode::kConstantVelocity, 30);
  ASSERT_EQ(predictions.size(), 1u);
  EXPECT_EQ(predictions[0].used, perception::PredictionMode::kConstantVelocity);
  // Standing still: the prediction stays where the person is.
  EXPECT_NEAR(predictions[0].trajectory.points.back().pose.y, 1.0, 0.2);
}

// coopnavd publishes the command between the two halves of a cycle: the command is final after
// TickCommand, and CompleteTick fills exactly the plan message Tick would have.
TEST(Navigator, TickCommandThenCompleteTickIsTick) {
  const NavigatorOptions o = Options();
  ManualClock clock(Time::FromSeconds(500.0));
  Navigator nav(o, &clock, /*worker_threaded=*/false);
  nav.OnMap(Room());
  nav.OnGoal(PoseStampedMsg{{clock.Now(), "map"}, {5.0, 0.0, 0.0}});
  int planned = 0;
  for (int k = 0; k < 30; ++k) {
    clock.Advance(Duration::FromSeconds(0.1));
    const Time now = clock.Now();
    FeedInputs(nav, now);
    if (k % 2 == 0) {
      nav.Tick(now);
      continue;
    }
    const Time previous_plan_stamp = nav.CompleteTick().local_plan.header.stamp;
    const TickOutput& out = nav.TickCommand(now);
    const Twist2D command = out.command;
    if (!out.publish_local_plan) continue;
    ++planned;
    // The plan message is still the previous cycle's until CompleteTick.
    EXPECT_EQ(out.local_plan.header.stamp, previous_plan_stamp);
    CooperativePlanMsg expected;
    nav.planner().FillPlanMessage(Header{now, "map"}, &expected);
    const TickOutput& done = nav.CompleteTick();
    EXPECT_EQ(done.local_plan, expected);
    EXPECT_EQ(done.local_plan.header.stamp, now);
    EXPECT_FALSE(done.local_plan.robot.empty());
    EXPECT_EQ(done.command.vx, command.vx);
    EXPECT_EQ(done.command.omega, command.omega);
    nav.CompleteTick();  // idempotent: nothing is owed any more
    EXPECT_EQ(nav.CompleteTick().local_plan, expected);
  }
  EXPECT_GT(planned, 0);
}

}  // namespace
}  // namespace coopnav::daemon
