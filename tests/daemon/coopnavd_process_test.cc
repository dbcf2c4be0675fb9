// coopnavd as a real process on real DDS: this harness plays the robot (odometry integrating the
// commands it receives, laser scans, people tracks, a map and a goal) and checks what the
// daemon commands and reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "tests/daemon/process_harness.h"

namespace coopnav {
namespace {

using process_test::Bin;
using process_test::Config;
using process_test::Daemon;
using process_test::FakeRobot;
using process_test::RunToCompletion;

TEST(Coopnavd, BadConfigExitsNonZeroNamingTheKey) {
  const std::string bad = "/tmp/coopnavd_bad_" + std::to_string(getpid()) + ".yaml";
  {
    std::ifstream in(Config());
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text.replace(text.find("rate_hz: 10.0"), 13, "rate_hz: 500");
    std::ofstream(bad) << text;
  }
  // Relative paths in the config resolve against its directory, so copy it beside the original.
  const auto [rc, err] = RunToCompletion({Bin(), "--check-config", bad});
  std::remove(bad.c_str());
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("loop.rate_hz: 500 is outside [1, 50]"), std::string::npos) << err;
}

TEST(Coopnavd, ShippedConfigIsValid) {
  const auto [rc, err] = RunToCompletion({Bin(), "--check-config", Config()});
  EXPECT_EQ(rc, 0) << err;
}

TEST(Coopnavd, DrivesToTheGoalAndReportsGoalReached) {
  FakeRobot robot;
  Daemon daemon;
  robot.Run(1.5);  // discovery, map, first odometry
  robot.SendGoal(2.0, 0.0);
  // 2 m at the PR2 profile's 0.3 m/s^2 and 0.7 m/s take about 5 s once a global path exists;
  // the first plan includes the PRM* roadmap's warm-up, slower on a loaded machine.
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 80 && !robot.SawState(NavState::kGoalReached); ++k) robot.Run(0.5);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("goal reached after %.1f s\n", took_s);
  robot.Run(0.5);  // stays stopped at the goal
  EXPECT_TRUE(robot.SawState(NavState::kNavigating));
  EXPECT_TRUE(robot.SawState(NavState::kGoalReached)) << "robot at " << robot.pose().x << ", "
                                                       << robot.pose().y;
  EXPECT_NEAR(robot.pose().x, 2.0, 0.3);
  EXPECT_NEAR(robot.pose().y, 0.0, 0.3);
  ASSERT_FALSE(robot.commands().empty());
  double max_vx = 0.0;
  for (const auto& c : robot.commands()) {
    ASSERT_TRUE(IsFinite(c.twist));
    max_vx = std::max(max_vx, c.twist.vx);
    EXPECT_LE(c.twist.vx, 0.7 + 1e-9);  // pr2 profile limit
  }
  EXPECT_GT(max_vx, 0.2);
  EXPECT_EQ(robot.commands().back().twist, Twist2D{});  // stopped once there
  EXPECT_EQ(daemon.Stop(), 0);
}

TEST(Coopnavd, StaleOdometryStopsTheRobotWithinOneCycle) {
  FakeRobot robot;
  Daemon daemon;
  robot.Run(1.5);
  robot.SendGoal(6.0, 0.0);
  // Wait until the robot is under way (the first global plan can take seconds on a loaded
  // machine), then kill odometry.
  auto moving = [&] {
    return !robot.commands().empty() && std::abs(robot.commands().back().twist.vx) > 0.05;
  };
  for (int k = 0; k < 60 && !moving(); ++k) robot.Run(0.5);
  ASSERT_TRUE(moving()) << "not moving before the fault";
  const auto fault = std::chrono::steady_clock::now();
  robot.Run(1.5, /*publish_odom=*/false);
  // Odometry timeout 0.25 s + one 0.1 s cycle + delivery: every command after 0.45 s is zero.
  for (const auto& c : robot.commands()) {
    if (c.at > fault + std::chrono::milliseconds(450)) {
      EXPECT_EQ(c.twist, Twist2D{});
    }
  }
  EXPECT_EQ(robot.commands().back().twist, Twist2D{});
}

TEST(Coopnavd, InjectedPlannerFailureKeepsTheRobotStill) {
  FakeRobot robot;
  Daemon daemon({"--inject-planner-failure"});
  robot.Run(1.5);
  robot.SendGoal(2.0, 0.0);
  robot.Run(3.0);
  ASSERT_FALSE(robot.commands().empty());
  for (const auto& c : robot.commands()) EXPECT_EQ(c.twist, Twist2D{});
  EXPECT_NEAR(robot.pose().x, 0.0, 1e-9);
}

}  // namespace
}  // namespace coopnav
