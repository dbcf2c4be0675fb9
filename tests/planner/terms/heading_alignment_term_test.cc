#include "planner/terms/heading_alignment_term.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

TEST(HeadingAlignmentTerm, HandComputedValues) {
  const HeadingAlignmentTerm t;
  // Sideways (left) 1 m with heading 0: lateral displacement 1.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 1, 0}}), 1.0, 1e-12);
  // Heading 90 degrees, moving +x: 1 m to the right.
  EXPECT_NEAR(Residual(t, {{0, 0, M_PI / 2}, {1, 0, M_PI / 2}}), -1.0, 1e-12);
  // Crabwise at 1 rad off the motion (the PR2 in the corridor): sin(1) per metre.
  EXPECT_NEAR(Residual(t, {{0, 0, 1.0}, {1, 0, 1.0}}), -std::sin(1.0), 1e-12);
  // The mean heading counts: 0 -> 0.4 rad while moving along 0.2 rad.
  EXPECT_NEAR(Residual(t, {{0, 0, 0.0}, {std::cos(0.2), std::sin(0.2), 0.4}}), 0.0, 1e-12);
}

TEST(HeadingAlignmentTerm, ZeroAlongTheHeadingEitherWay) {
  const HeadingAlignmentTerm t;
  EXPECT_NEAR(Residual(t, {{0, 0, 0.7}, {std::cos(0.7), std::sin(0.7), 0.7}}), 0.0, 1e-12);
  EXPECT_NEAR(Residual(t, {{0, 0, 0.7}, {-std::cos(0.7), -std::sin(0.7), 0.7}}), 0.0, 1e-12);
  EXPECT_NEAR(Residual(t, {{1, 2, 0.3}, {1, 2, 1.3}}), 0.0, 1e-12);  // turning on the spot
  testing::ExpectJacobianFullyWritten(t, {{0, 0, 0}, {0, 0, 0}});
}

TEST(HeadingAlignmentTerm, JacobianMatchesCentralDifferences) {
  const HeadingAlignmentTerm t;
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p = testing::RandomPose(rng);
    return Blocks{p, testing::NextPose(rng, p)};
  });
  EXPECT_EQ(s.active, 1000);
}

}  // namespace
}  // namespace coopnav::planner
