#include "daemon/approach_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace coopnav::daemon {
namespace {

constexpr double kRobotRadius = 0.34;  // PR2 profile
constexpr double kHumanRadius = 0.3;

ApproachGuardOptions Defaults() { return ApproachGuardOptions{}; }  // 1.5 s, 0.2 m

TEST(ApproachGuard, DrivingAtAStandingPersonIsSlowedToKeepTheMargin) {
  const ApproachGuard guard(Defaults(), kRobotRadius);
  // Person 1.0 m (surface) straight ahead. At 0.7 m/s for 1.5 s the robot would cover 1.05 m
  // and touch; keeping 0.2 m allows 0.8 m, so the scale is 0.8 / 1.05 = 0.762.
  const std::vector<GuardHuman> people{{{kRobotRadius + kHumanRadius + 1.0, 0.0}, {}, kHumanRadius}};
  const auto r = guard.Guard({0.7, 0.0, 0.0}, {0, 0, 0}, people);
  EXPECT_NEAR(r.scale, 0.8 / 1.05, 1.0 / 256 + 1e-9);
  EXPECT_LE(r.scale, 0.8 / 1.05 + 1e-9);  // never more than what keeps the margin
  EXPECT_NEAR(r.command.vx, 0.7 * r.scale, 1e-12);
  // Far enough ahead (surface 2 m): untouched.
  const std::vector<GuardHuman> far{{{kRobotRadius + kHumanRadius + 2.0, 0.0}, {}, kHumanRadius}};
  EXPECT_EQ(guard.Guard({0.7, 0.0, 0.0}, {0, 0, 0}, far).scale, 1.0);
}

TEST(ApproachGuard, SomeoneWalkingTowardsTheRobotMakesItSlowDownEarlier) {
  const ApproachGuard guard(Defaults(), kRobotRadius);
  const Vec2 ahead{kRobotRadius + kHumanRadius + 2.0, 0.0};
  const std::vector<GuardHuman> standing{{ahead, {}, kHumanRadius}};
  const std::vector<GuardHuman> walking{{ahead, {-1.0, 0.0}, kHumanRadius}};
  const double s_standing = guard.Guard({0.7, 0, 0}, {0, 0, 0}, standing).scale;
  const double s_walking = guard.Guard({0.7, 0, 0}, {0, 0, 0}, walking).scale;
  EXPECT_EQ(s_standing, 1.0);
  // The person alone closes 1.5 of the 2 m within the horizon; the robot may take 0.3 m more
  // (down to 0.2 m): 0.3 / (0.7 x 1.5) = 0.286 of the command.
  EXPECT_NEAR(s_walking, 0.3 / 1.05, 1.0 / 256 + 1e-9);
  EXPECT_LE(s_walking, 0.3 / 1.05 + 1e-9);
}

TEST(ApproachGuard, PassingBesideAPersonAndMovingAwayAreNotTouched) {
  const ApproachGuard guard(Defaults(), kRobotRadius);
  // A person 0.5 m to the side (surface), walking the other way: the robot passes.
  const std::vector<GuardHuman> beside{
      {{1.5, kRobotRadius + kHumanRadius + 0.5}, {-1.0, 0.0}, kHumanRadius}};
  EXPECT_EQ(guard.Guard({0.7, 0, 0}, {0, 0, 0}, beside).scale, 1.0);
  // A person 0.1 m in front: backing away and turning away are fine, driving on is not.
  const std::vector<GuardHuman> close{{{kRobotRadius + kHumanRadius + 0.1, 0.0}, {}, kHumanRadius}};
  EXPECT_EQ(guard.Guard({-0.2, 0, 0}, {0, 0, 0}, close).scale, 1.0);
  EXPECT_EQ(guard.Guard({0.0, 0, 1.0}, {0, 0, 0}, close).scale, 1.0);
  EXPECT_EQ(guard.Guard({0.0, 0.3, 0.0}, {0, 0, 0}, close).scale, 1.0);  // omni: step aside
  EXPECT_EQ(guard.Guard({0.3, 0, 0}, {0, 0, 0}, close).scale, 0.0);
}

TEST(ApproachGuard, APersonWalkingIntoAStandingRobotDoesNotFreezeItsEscape) {
  const ApproachGuard guard(Defaults(), kRobotRadius);
  // Walking straight at the robot from 1 m: stopping would leave nothing; stepping aside (omni)
  // or backing away is better than stopping and is allowed.
  const std::vector<GuardHuman> walker{
      {{kRobotRadius + kHumanRadius + 1.0, 0.0}, {-1.0, 0.0}, kHumanRadius}};
  EXPECT_EQ(guard.Guard({-0.2, 0, 0}, {0, 0, 0}, walker).scale, 1.0);
  EXPECT_EQ(guard.Guard({0.0, -0.4, 0}, {0, 0, 0}, walker).scale, 1.0);
  EXPECT_EQ(guard.Guard({0.0, 0.0, 0.0}, {0, 0, 0}, walker).scale, 1.0);
}

TEST(ApproachGuard, TheMapPoseAndHeadingAreUsed) {
  const ApproachGuard guard(Defaults(), kRobotRadius);
  // Robot at (5, 5) facing +y; the person 1 m (surface) along +y: forward is towards them.
  const Pose2D pose{5.0, 5.0, M_PI / 2};
  const std::vector<GuardHuman> people{
      {{5.0, 5.0 + kRobotRadius + kHumanRadius + 1.0}, {}, kHumanRadius}};
  EXPECT_NEAR(guard.Guard({0.7, 0, 0}, pose, people).scale, 0.8 / 1.05, 1.0 / 256 + 1e-9);
  // Sideways in the base frame (+vy = towards -x in the map) is not towards them.
  EXPECT_EQ(guard.Guard({0.0, 0.5, 0}, pose, people).scale, 1.0);
}

TEST(ApproachGuard, DisabledOrNobodyAroundLeavesTheCommandAlone) {
  ApproachGuardOptions off = Defaults();
  off.enabled = false;
  const std::vector<GuardHuman> close{{{kRobotRadius + kHumanRadius + 0.05, 0.0}, {}, kHumanRadius}};
  EXPECT_EQ(ApproachGuard(off, kRobotRadius).Guard({0.7, 0, 0}, {0, 0, 0}, close).scale, 1.0);
  EXPECT_EQ(ApproachGuard(Defaults(), kRobotRadius).Guard({0.7, 0, 0.3}, {0, 0, 0}, {}).scale, 1.0);
}

// Property: for random scenes, the guarded command, simulated independently (finer steps),
// never takes the robot below min(margin, distance if it stopped) - a step's travel, and the
// command is the input scaled by a factor in [0, 1].
TEST(ApproachGuard, GuardedCommandsKeepTheMarginOverRandomScenes) {
  const ApproachGuardOptions o = Defaults();
  const ApproachGuard guard(o, kRobotRadius);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int scaled = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Pose2D pose{2.0 * u(rng), 2.0 * u(rng), M_PI * u(rng)};
    std::vector<GuardHuman> people;
    const int n = 1 + trial % 4;
    for (int k = 0; k < n; ++k) {
      people.push_back({{pose.x + 3.0 * u(rng), pose.y + 3.0 * u(rng)},
                        {1.2 * u(rng), 1.2 * u(rng)},
                        kHumanRadius});
    }
    const Twist2D cmd{0.45 + 0.45 * u(rng), 0.3 * u(rng), 1.0 * u(rng)};
    const auto r = guard.Guard(cmd, pose, people);
    ASSERT_GE(r.scale, 0.0);
    ASSERT_LE(r.scale, 1.0);
    EXPECT_NEAR(r.command.vx, r.scale * cmd.vx, 1e-12);
    EXPECT_NEAR(r.command.omega, r.scale * cmd.omega, 1e-12);
    if (r.scale < 1.0) ++scaled;
    // Independent check at 5 ms steps (Euler), with the slack of one guard step's travel.
    const double slack = 0.9 * o.step_s + 1e-3;
    double x = pose.x, y = pose.y, th = pose.theta;
    for (double t = 0.005; t <= o.horizon_s - o.step_s + 1e-9; t += 0.005) {
      x += (std::cos(th) * r.command.vx - std::sin(th) * r.command.vy) * 0.005;
      y += (std::sin(th) * r.command.vx + std::cos(th) * r.command.vy) * 0.005;
      th += r.command.omega * 0.005;
      for (const GuardHuman& h : people) {
        const Vec2 at{h.position_in_map.x + h.velocity_in_map.x * t,
                      h.position_in_map.y + h.velocity_in_map.y * t};
        const double moving = std::hypot(x - at.x, y - at.y) - kRobotRadius - kHumanRadius;
        const double stopped =
            std::hypot(pose.x - at.x, pose.y - at.y) - kRobotRadius - kHumanRadius;
        ASSERT_GE(moving, std::min(o.min_surface_distance_m, stopped) - slack)
            << "trial " << trial << " t " << t;
      }
    }
  }
  EXPECT_GT(scaled, 100);  // the scenes do exercise the guard
}

}  // namespace
}  // namespace coopnav::daemon
