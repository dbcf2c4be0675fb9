#include "planner/terms/kinematics_term.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

TEST(KinematicsTerm, HandComputedValues) {
  const KinematicsTerm t;
  // Sideways 1 m with heading 0: (1 + 1) * 1 - 0 = 2.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 1, 0}}), 2.0, 1e-12);
  // Heading 90 degrees, moving +x (sideways): (0 + 0) * 0 - (1 + 1) * 1 = -2 (cost 4 either way).
  EXPECT_NEAR(Residual(t, {{0, 0, M_PI / 2}, {1, 0, M_PI / 2}}), -2.0, 1e-12);
}

TEST(KinematicsTerm, ZeroOnStraightLinesAndCircularArcs) {
  const KinematicsTerm t;
  EXPECT_NEAR(Residual(t, {{0, 0, 0.7}, {std::cos(0.7), std::sin(0.7), 0.7}}), 0.0, 1e-12);
  // Backwards along the heading is kinematically fine too (forward-drive handles preference).
  EXPECT_NEAR(Residual(t, {{0, 0, 0.7}, {-std::cos(0.7), -std::sin(0.7), 0.7}}), 0.0, 1e-12);
  for (double phi : {0.2, 0.6, 1.5}) {
    EXPECT_NEAR(Residual(t, {{0, 0, 0}, {std::sin(phi), 1 - std::cos(phi), phi}}), 0.0, 1e-12);
  }
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}});
}

TEST(KinematicsTerm, JacobianMatchesCentralDifferences) {
  const KinematicsTerm t;
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p = testing::RandomPose(rng);
    return Blocks{p, testing::NextPose(rng, p)};
  });
  EXPECT_EQ(s.active, 1000);
}

}  // namespace
}  // namespace coopnav::planner
