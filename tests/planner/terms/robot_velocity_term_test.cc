#include "planner/terms/robot_velocity_term.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Eval;
using testing::Residual;

// max forward 0.7, backward 0.4, angular 1.2, eps 0.05.
RobotVelocityTerm MakeTerm() { return RobotVelocityTerm(0.7, 0.4, 1.2, 0.05); }

TEST(RobotVelocityTerm, HandComputedValues) {
  const RobotVelocityTerm t = MakeTerm();
  // 0.5 m forward in 0.5 s: v = 1.0 > 0.65 -> 0.35.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.5, 0, 0}, {0.5}}, 0), 0.35, 1e-12);
  EXPECT_EQ(Residual(t, {{0, 0, 0}, {0.5, 0, 0}, {0.5}}, 1), 0.0);
  // 0.5 m backwards in 1 s: v = -0.5 < -0.35 -> 0.15.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {-0.5, 0, 0}, {1.0}}, 0), 0.15, 1e-12);
  // 1 rad in 0.5 s: omega = 2 > 1.15 -> 0.85.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0, 1.0}, {0.5}}, 1), 0.85, 1e-12);
  // Turning across +-pi goes the short way: 3.0 -> -3.0 is +0.2832 rad, not -6 rad.
  EXPECT_EQ(Residual(t, {{0, 0, 3.0}, {0, 0, -3.0}, {1.0}}, 1), 0.0);
  // A heading of 90 degrees: the projected speed follows the heading.
  EXPECT_NEAR(Residual(t, {{1, 1, M_PI / 2}, {1, 2, M_PI / 2}, {1.0}}, 0), 0.35, 1e-12);
}

TEST(RobotVelocityTerm, ZeroWhenWithinLimits) {
  const RobotVelocityTerm t = MakeTerm();
  const auto e = Eval(t, {{0, 0, 0}, {0.3, 0, 0.2}, {1.0}});
  EXPECT_TRUE(e.ok);
  EXPECT_EQ(e.residuals[0], 0.0);
  EXPECT_EQ(e.residuals[1], 0.0);
}

TEST(RobotVelocityTerm, SpeedOnACircularArcIsChordOverDt) {
  // Radius 1 m, turning 0.6 rad: the chord is 2 sin(0.3); with dt = 0.5 s the signed speed is
  // 4 sin(0.3) = 1.18208 -> residual 1.18208 - 0.65.
  const RobotVelocityTerm t = MakeTerm();
  const double phi = 0.6;
  const double v = 2.0 * std::sin(phi / 2) / 0.5;
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {std::sin(phi), 1 - std::cos(phi), phi}, {0.5}}, 0), v - 0.65,
              1e-12);
}

TEST(RobotVelocityTerm, RejectsNonPositiveDtWithFiniteResiduals) {
  const RobotVelocityTerm t = MakeTerm();
  for (double dt : {0.0, -0.1}) {
    const auto e = Eval(t, {{0, 0, 0}, {0.5, 0, 0}, {dt}});
    EXPECT_FALSE(e.ok);
    EXPECT_TRUE(testing::AllFinite(e.residuals));
  }
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}, {0.3}});
}

TEST(RobotVelocityTerm, JacobianMatchesCentralDifferences) {
  const RobotVelocityTerm t = MakeTerm();
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p = testing::RandomPose(rng);
    return Blocks{p, testing::NextPose(rng, p), testing::RandomDt(rng)};
  });
  EXPECT_EQ(s.states, 1000);
  EXPECT_GT(s.active, 200);
}

}  // namespace
}  // namespace coopnav::planner
