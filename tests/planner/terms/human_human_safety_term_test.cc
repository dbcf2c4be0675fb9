#include "planner/terms/human_human_safety_term.h"

#include <gtest/gtest.h>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

TEST(HumanHumanSafetyTerm, HandComputedValues) {
  // Radii 0.3 and 0.3, d_hh = 0.2, eps 0.05.
  HumanHumanSafetyTerm t(0.3, 0.3, 0.2, 0.05);
  EXPECT_EQ(Residual(t, {{0, 0, 0}, {1.0, 0, 0}}), 0.0);                // d = 0.4
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.6, 0, 0}}), 0.25, 1e-12);      // touching
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.48, 0.64, 0}}), 0.05, 1e-12);  // |C| = 0.8, d = 0.2
  EXPECT_NEAR(Residual(t, {{2, 2, 0}, {2, 2, 0}}), 0.85, 1e-12);        // coincident: finite
  t.set_radii(0.2, 0.25);
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0.6, 0, 0}}), 0.1, 1e-12);  // d = 0.15
  testing::ExpectJacobianFullyWritten(t, {{2, 2, 0}, {2, 2, 0}});
}

TEST(HumanHumanSafetyTerm, JacobianMatchesCentralDifferences) {
  const HumanHumanSafetyTerm t(0.3, 0.25, 0.3, 0.05);
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    return Blocks{testing::RandomPose(rng, 0.8), testing::RandomPose(rng, 0.8)};
  });
  EXPECT_GT(s.active, 300);
}

}  // namespace
}  // namespace coopnav::planner
