#include "daemon/command_limiter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace coopnav::daemon {
namespace {

VelocityLimits DiffLimits() {
  VelocityLimits l;
  l.max_forward_mps = 0.5;
  l.max_backward_mps = 0.1;
  l.max_lateral_mps = 0.0;
  l.max_angular_radps = 1.0;
  l.max_forward_accel_mps2 = 0.5;
  l.max_lateral_accel_mps2 = 0.0;
  l.max_angular_accel_radps2 = 2.0;
  return l;
}

TEST(CommandLimiter, WithinLimitsPassesUnchanged) {
  CommandLimiter lim(DriveType::kDifferential, DiffLimits());
  const auto r = lim.Limit({0.3, 0.0, 0.2}, {0.28, 0.0, 0.2}, 0.1);
  EXPECT_EQ(r.command, (Twist2D{0.3, 0.0, 0.2}));
  EXPECT_FALSE(r.was_clamped);
}

TEST(CommandLimiter, VelocityClampKeepsCurvature) {
  CommandLimiter lim(DriveType::kDifferential, DiffLimits());
  // 1.0 m/s at 0.5 rad/s (radius 2 m) exceeds 0.5 m/s: scaled to 0.5 m/s at 0.25 rad/s.
  const auto r = lim.Limit({1.0, 0.0, 0.5}, {0.5, 0.0, 0.25}, 0.1);
  EXPECT_NEAR(r.command.vx, 0.5, 1e-12);
  EXPECT_NEAR(r.command.omega, 0.25, 1e-12);
  EXPECT_TRUE(r.was_clamped);
}

TEST(CommandLimiter, BackwardLimitIsSeparate) {
  CommandLimiter lim(DriveType::kDifferential, DiffLimits());
  const auto r = lim.Limit({-0.4, 0.0, 0.0}, {-0.1, 0.0, 0.0}, 0.1);
  EXPECT_NEAR(r.command.vx, -0.1, 1e-12);
}

TEST(CommandLimiter, AccelerationLimitsSpeedingUp) {
  CommandLimiter lim(DriveType::kDifferential, DiffLimits());
  // From standstill, 0.5 m/s^2 over 0.1 s allows 0.05 m/s.
  const auto r = lim.Limit({0.5, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.1);
  EXPECT_NEAR(r.command.vx, 0.05, 1e-12);
  EXPECT_TRUE(r.was_clamped);
}

TEST(CommandLimiter, SlowingDownIsNeverLimited) {
  CommandLimiter lim(DriveType::kDifferential, DiffLimits());
  const auto r = lim.Limit({0.0, 0.0, 0.0}, {0.5, 0.0, 0.8}, 0.1);
  EXPECT_EQ(r.command, Twist2D{});
}

TEST(CommandLimiter, DifferentialDriveNeverMovesSideways) {
  CommandLimiter lim(DriveType::kDifferential, DiffLimits());
  const auto r = lim.Limit({0.2, 0.3, 0.0}, {0.2, 0.0, 0.0}, 0.1);
  EXPECT_EQ(r.command.vy, 0.0);
}

TEST(CommandLimiter, NonFiniteBecomesZero) {
  CommandLimiter lim(DriveType::kDifferential, DiffLimits());
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    const auto r = lim.Limit({bad, 0.0, 0.1}, {0.3, 0.0, 0.0}, 0.1);
    EXPECT_EQ(r.command, Twist2D{});
    EXPECT_TRUE(r.was_non_finite);
  }
  const auto r = lim.Limit({0.2, 0.0, 0.1}, {0.3, 0.0, 0.0}, std::nan(""));
  EXPECT_EQ(r.command, Twist2D{});
}

TEST(CommandLimiter, RandomInputsAlwaysWithinLimits) {
  VelocityLimits l = DiffLimits();
  l.max_lateral_mps = 0.3;
  l.max_lateral_accel_mps2 = 0.3;
  CommandLimiter lim(DriveType::kOmnidirectional, l);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  Twist2D prev;
  for (int i = 0; i < 100000; ++i) {
    Twist2D want{u(rng), u(rng), u(rng)};
    if (i % 97 == 0) want.vx = std::nan("");
    const double dt = 0.1;
    const Twist2D cmd = lim.Limit(want, prev, dt).command;
    ASSERT_TRUE(IsFinite(cmd));
    ASSERT_LE(cmd.vx, l.max_forward_mps + 1e-12);
    ASSERT_GE(cmd.vx, -l.max_backward_mps - 1e-12);
    ASSERT_LE(std::abs(cmd.vy), l.max_lateral_mps + 1e-12);
    ASSERT_LE(std::abs(cmd.omega), l.max_angular_radps + 1e-12);
    // Speeding up (in magnitude, or through zero) respects the acceleration limit.
    if (std::abs(cmd.vx) > std::abs(prev.vx) || cmd.vx * prev.vx < 0) {
      ASSERT_LE(std::abs(cmd.vx - prev.vx), l.max_forward_accel_mps2 * dt + 1e-12);
    }
    if (std::abs(cmd.omega) > std::abs(prev.omega) || cmd.omega * prev.omega < 0) {
      ASSERT_LE(std::abs(cmd.omega - prev.omega), l.max_angular_accel_radps2 * dt + 1e-12);
    }
    prev = cmd;
  }
}

}  // namespace
}  // namespace coopnav::daemon
