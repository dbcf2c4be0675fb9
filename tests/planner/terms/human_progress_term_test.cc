#include "planner/terms/human_progress_term.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

using testing::Blocks;
using testing::Residual;

TEST(HumanProgressTerm, OnlyWalkingBackCosts) {
  HumanProgressTerm t(0.1);
  t.set_direction({1.0, 0.0});  // walking +x
  // Back along -x at 0.5 m/s (0.25 m in 0.5 s): 0.5 - 0.1 = 0.4.
  EXPECT_NEAR(Residual(t, {{1, 0, 0}, {0.75, 0, 0}, {0.5}}), 0.4, 1e-12);
  // Back at 0.1 m/s, the allowance: zero.
  EXPECT_NEAR(Residual(t, {{1, 0, 0}, {0.95, 0, 0}, {0.5}}), 0.0, 1e-12);
  // Forward, sideways and standing are free.
  EXPECT_EQ(Residual(t, {{1, 0, 0}, {1.5, 0, 0}, {0.5}}), 0.0);
  EXPECT_EQ(Residual(t, {{1, 0, 0}, {1, 0.6, 0}, {0.5}}), 0.0);
  EXPECT_EQ(Residual(t, {{1, 0, 0}, {1, 0, 0}, {0.5}}), 0.0);
  // Diagonally back: only the component along -u counts, (0.3 / 0.5) - 0.1 = 0.5.
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {-0.3, 0.4, 0}, {0.5}}), 0.5, 1e-12);
  // Another direction: walking -y (unit), stepping +y 0.2 m in 0.4 s: 0.5 - 0.1.
  t.set_direction({0.0, -1.0});
  EXPECT_NEAR(Residual(t, {{0, 0, 0}, {0, 0.2, 0}, {0.4}}), 0.4, 1e-12);
  // No direction (a person standing still): zero whatever the motion.
  t.set_direction({0.0, 0.0});
  EXPECT_EQ(Residual(t, {{1, 0, 0}, {0, 0, 0}, {0.5}}), 0.0);
  testing::ExpectJacobianFullyWritten(t, {{1, 0, 0}, {0, 0, 0}, {0.5}});
}

TEST(HumanProgressTerm, JacobianMatchesCentralDifferences) {
  HumanProgressTerm t(0.05);
  t.set_direction({std::cos(0.7), std::sin(0.7)});
  const auto s = testing::CheckJacobianAtRandomStates(t, [](std::mt19937& rng) {
    const auto p = testing::RandomPose(rng);
    return Blocks{p, testing::NextPose(rng, p), testing::RandomDt(rng)};
  });
  EXPECT_GE(s.active, 300);
}

}  // namespace
}  // namespace coopnav::planner
