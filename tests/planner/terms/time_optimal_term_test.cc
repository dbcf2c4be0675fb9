#include "planner/terms/time_optimal_term.h"

#include <gtest/gtest.h>

#include <cstring>

#include "tests/planner/terms/term_test_util.h"

namespace coopnav::planner {
namespace {

TEST(TimeOptimalTerm, ResidualIsTheTimeInterval) {
  const TimeOptimalTerm t;
  EXPECT_EQ(testing::Residual(t, {{0.3}}), 0.3);
  EXPECT_EQ(testing::Residual(t, {{0.0}}), 0.0);
  EXPECT_STREQ(t.name(), "robot_time_optimal");
  EXPECT_STREQ(TimeOptimalTerm("human_time_optimal").name(), "human_time_optimal");
  EXPECT_FALSE(testing::Eval(t, {{NAN}}).ok);
}

TEST(TimeOptimalTerm, JacobianMatchesCentralDifferences) {
  const TimeOptimalTerm t;
  const auto s = testing::CheckJacobianAtRandomStates(
      t, [](std::mt19937& rng) { return testing::Blocks{testing::RandomDt(rng)}; });
  EXPECT_EQ(s.active, 1000);
}

}  // namespace
}  // namespace coopnav::planner
