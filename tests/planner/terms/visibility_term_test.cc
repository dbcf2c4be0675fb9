#include "planner/terms/visibility_term.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

constexpr double kPi = std::numbers::pi;

TEST(VisibilityTerm, CostsBehindAndCloseOnly) {
  // Field of view 120 degrees, range 3 m, eps 0.05. Human at the origin facing +x.
  const VisibilityTerm t(2.0 * kPi / 3.0, 3.0, 0.05);
  const double half = kPi / 3.0 - 0.05;
  EXPECT_NEAR(Residual(t, {{-1, 0, 0}, {0, 0, 0}}), (kPi - half) * (2.0 / 3.0), 1e-12);
  EXPECT_NEAR(Residual(t, {{0, 1, 0}, {0, 0, 0}}), (kPi / 2 - half) * (2.0 / 3.0), 1e-12);
  EXPECT_EQ(Residual(t, {{1, 0, 0}, {0, 0, 0}}), 0.0);     // in front
  EXPECT_EQ(Residual(t, {{-4, 0, 0}, {0, 0, 0}}), 0.0);    // behind but beyond range
  EXPECT_EQ(Residual(t, {{-1, 0, 0}, {0, 0, kPi}}), 0.0);  // the human faces the robot
  EXPECT_GT(Residual(t, {{-0.5, 0, 0}, {0, 0, 0}}), Residual(t, {{-1, 0, 0}, {0, 0, 0}}));
  EXPECT_EQ(Residual(t, {{0, 0, 0}, {0, 0, 0}}), 0.0);  // coincident: finite
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}});
}

TEST(VisibilityTerm, JacobianMatchesCentralDifferences) {
  const VisibilityTerm t(2.0 * kPi / 3.0, 3.0, 0.05);
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    return Blocks{testing::RandomPose(rng, 1.5), testing::RandomPose(rng, 1.5)};
  });
  EXPECT_GT(s.active, 200);
}

}  // namespace
}  // namespace coopnav::planner
