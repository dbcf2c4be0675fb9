#include "planner/robot_command.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/planner_scenarios.h"

namespace coopnav::planner {
namespace {

// A robot band of 11 poses 0.2 s apart from the origin, heading +x, whose pose i is at
// x_of(i) (y = 0, heading 0).
template <typename F>
BandSet StraightBand(F x_of) {
  BandSet bands(1, 20);
  bands.InitializeRobot({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 0.5, 0.2, 11);
  EXPECT_EQ(bands.num_poses(), 11);
  for (int i = 0; i < bands.num_poses(); ++i) {
    bands.SetPose(0, i, {x_of(i), 0.0, 0.0});
    if (i + 1 < bands.num_poses()) *bands.dt(i) = 0.2;
  }
  return bands;
}

// 0.7 m/s forward, 0.2 m/s backward, 0.4 m/s lateral, 1.2 rad/s.
VelocityLimits Pr2Limits() { return scenarios::OmniRobot().limits; }

TEST(RobotCommand, FirstIntervalInPoseZerosFrameClippedToTheLimits) {
  BandSet bands(1, 20);
  bands.InitializeRobot({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 0.5, 0.2, 3);
  // Heading pi/2; 0.1 m along y (forward) and 0.05 m along -x (its right) in 0.5 s, turning
  // 0.2 rad.
  bands.SetPose(0, 0, {1.0, 2.0, M_PI / 2});
  bands.SetPose(0, 1, {0.95, 2.1, M_PI / 2 + 0.2});
  *bands.dt(0) = 0.5;
  const Twist2D omni = RobotCommandFromBand(bands, true, Pr2Limits(), 0.08);
  EXPECT_NEAR(omni.vx, 0.2, 1e-12);
  EXPECT_NEAR(omni.vy, 0.1, 1e-12);  // left of the heading is -x
  EXPECT_NEAR(omni.omega, 0.4, 1e-12);
  // A differential drive moves along its heading: the signed length of the step.
  const Twist2D diff = RobotCommandFromBand(bands, false, Pr2Limits(), 0.08);
  EXPECT_NEAR(diff.vx, std::hypot(0.1, 0.05) / 0.5, 1e-12);
  EXPECT_EQ(diff.vy, 0.0);
  // 1 m in 0.5 s: clipped to 0.7 forward.
  bands.SetPose(0, 1, {1.0, 3.0, M_PI / 2});
  EXPECT_NEAR(RobotCommandFromBand(bands, true, Pr2Limits(), 0.0).vx, 0.7, 1e-12);
}

TEST(RobotCommand, DisplacementWithinTheHorizonInterpolatesBetweenPoses) {
  // 0.05 m per 0.2 s interval: 0.25 m/s; at 1.1 s half-way between poses 5 and 6.
  const BandSet bands = StraightBand([](int i) { return 0.05 * i; });
  EXPECT_NEAR(ForwardDisplacementWithin(bands, 1.0), 0.25, 1e-12);
  EXPECT_NEAR(ForwardDisplacementWithin(bands, 1.1), 0.275, 1e-12);
  EXPECT_NEAR(ForwardDisplacementWithin(bands, 10.0), 0.5, 1e-12);  // the whole 2 s band
}

TEST(RobotCommand, ASlowBackwardDriftIsNotCommandedARealMoveBackIs) {
  // Drifting back 0.01 m per 0.2 s (0.05 m/s): below the 0.08 m/s creep speed, vx = 0.
  const BandSet drift = StraightBand([](int i) { return -0.01 * i; });
  EXPECT_EQ(RobotCommandFromBand(drift, true, Pr2Limits(), 0.08).vx, 0.0);
  // With the option off it is commanded.
  EXPECT_NEAR(RobotCommandFromBand(drift, true, Pr2Limits(), 0.0).vx, -0.05, 1e-12);
  // Backing away at 0.15 m/s: commanded.
  const BandSet back = StraightBand([](int i) { return -0.03 * i; });
  EXPECT_NEAR(RobotCommandFromBand(back, true, Pr2Limits(), 0.08).vx, -0.15, 1e-12);
  // A backward first step of a band that then drives on (net forward within 1 s): commanded.
  const BandSet turn = StraightBand([](int i) {
    return i == 0 ? 0.0 : i == 1 ? -0.01 : 0.05 * (i - 1);
  });
  EXPECT_NEAR(RobotCommandFromBand(turn, true, Pr2Limits(), 0.08).vx, -0.05, 1e-12);
  // The drift rule holds for a differential drive too.
  EXPECT_EQ(RobotCommandFromBand(drift, false, Pr2Limits(), 0.08).vx, 0.0);
}

}  // namespace
}  // namespace coopnav::planner
