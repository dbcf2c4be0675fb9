// Proves that a steady-state solve (unchanged structure) does not touch the heap.
//
// This binary replaces the global operator new/delete *and* interposes malloc/calloc/realloc/
// free (forwarding to glibc's __libc_* entry points): Eigen allocates with std::malloc and
// CHOLMOD through SuiteSparse_config's malloc, neither of which goes through operator new, so
// counting operator new alone would miss them.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "planner/solver/levenberg_marquardt.h"
#include "tests/planner/solver/counting_allocator.h"
#include "tests/planner/solver/test_terms.h"

namespace coopnav::planner {
namespace {

using testing::FragileTerm;
using testing::PoseBetweenTerm;
using testing::PosePriorTerm;
using testing::ScalarPriorTerm;

using counting_allocator::CountAllocations;
using counting_allocator::Counts;

// A chain-of-poses problem shaped like a band: 3 agents x 20 poses with shared time blocks.
struct BandLike {
  std::vector<std::array<double, 3>> poses;
  std::vector<double> dts;
  std::vector<PoseBetweenTerm> between;
  std::vector<PosePriorTerm> priors;
  ScalarPriorTerm dt_prior{0.3};
  Problem problem;

  BandLike() {
    constexpr int kAgents = 3;
    constexpr int kPoses = 20;
    poses.resize(kAgents * kPoses);
    dts.assign(kPoses - 1, 0.5);
    between.reserve(kAgents * kPoses);
    priors.reserve(kAgents);
    for (int t = 0; t + 1 < kPoses; ++t) problem.AddTimeBlock(&dts[t], {-1, t}, 0.01);
    for (int a = 0; a < kAgents; ++a) {
      priors.emplace_back(10.0, a, 0.0);
      for (int t = 0; t < kPoses; ++t) {
        poses[a * kPoses + t] = {0.1 * t, 1.0 * a, 0.05 * t};
        problem.AddPoseBlock(poses[a * kPoses + t].data(), {a, t});
      }
    }
    const int first_pose = kPoses - 1;
    for (int a = 0; a < kAgents; ++a) {
      problem.SetFixed(first_pose + a * kPoses, true);
      for (int t = 0; t + 1 < kPoses; ++t) {
        between.emplace_back(0.5, 0.0, 0.0);
        problem.AddTerm(&between.back(), 1.0,
                        {first_pose + a * kPoses + t, first_pose + a * kPoses + t + 1});
      }
      problem.AddTerm(&priors[a], 10.0, {first_pose + a * kPoses + kPoses - 1});
    }
    for (int t = 0; t + 1 < kPoses; ++t) problem.AddTerm(&dt_prior, 1.0, {t});
  }
  void Reset() {
    for (size_t i = 0; i < poses.size(); ++i) poses[i][0] = 0.1 * static_cast<double>(i % 20);
    for (double& dt : dts) dt = 0.5;
  }
};

// A warm-started next cycle: solves once (pattern and symbolic factorisation are built), resets
// the values and solves again on the same structure, counting that second solve's allocations.
struct WarmSolve {
  SolverSummary summary;
  Counts counts;
};
WarmSolve SolveTwiceCountingTheSecond(LevenbergMarquardt& lm, BandLike& band) {
  const SteadyClock clock;
  lm.Solve(band.problem, clock, Duration::Max());
  band.Reset();
  WarmSolve w;
  w.counts = CountAllocations([&] { w.summary = lm.Solve(band.problem, clock, Duration::Max()); });
  return w;
}

class AllocationTest : public ::testing::TestWithParam<LinearSolverType> {};

TEST_P(AllocationTest, SteadyStateSolveDoesNotAllocate) {
  BandLike band;
  SolverOptions options;
  options.max_iterations = 10;
  options.linear_solver = GetParam();
  LevenbergMarquardt lm(options);
  const SteadyClock clock;
  // First solve builds the pattern and the symbolic factorisation: allocation is expected.
  SolverSummary first;
  const Counts build =
      CountAllocations([&] { first = lm.Solve(band.problem, clock, Duration::Max()); });
  EXPECT_TRUE(first.structure_rebuilt);
  EXPECT_GT(build.news + build.mallocs, 0);  // the counter works
  // Steady state: same structure, new values (a warm-started next cycle).
  band.Reset();
  SolverSummary second;
  const Counts steady =
      CountAllocations([&] { second = lm.Solve(band.problem, clock, Duration::Max()); });
  EXPECT_FALSE(second.structure_rebuilt);
  EXPECT_GE(second.iterations, 2);
  EXPECT_LT(second.final_cost, second.initial_cost);
  EXPECT_EQ(steady.news, 0) << ToString(GetParam());
  EXPECT_EQ(steady.mallocs, 0) << ToString(GetParam());
}

TEST(OptionalPathsAllocationTest, SteadyStateSolveWithLineSearchAndJacobiScalingDoesNotAllocate) {
  // The optional paths: the line search's cost-only evaluations and the scaled damping. A
  // term that cannot be evaluated below dt = 0.45 makes the full steps towards the dt prior
  // (0.3) fail, so the search runs.
  BandLike band;
  FragileTerm fragile(0.45);
  band.problem.AddTerm(&fragile, 1e-3, {0});
  SolverOptions options;
  options.max_iterations = 10;
  options.line_search_steps = 4;
  options.damping = DampingType::kJacobiScaled;
  options.initial_damping_factor = 1e-8;
  LevenbergMarquardt lm(options);
  const auto [second, steady] = SolveTwiceCountingTheSecond(lm, band);
  EXPECT_FALSE(second.structure_rebuilt);
  EXPECT_GT(second.line_search_trials, 0);
  EXPECT_LT(second.final_cost, second.initial_cost);
  EXPECT_EQ(steady.news, 0);
  EXPECT_EQ(steady.mallocs, 0);
}

TEST(OptionalPathsAllocationTest, SteadyStateSolveWithOutlierRobustInitialDampingDoesNotAllocate) {
  // The quantile of diag(H) is selected in a buffer sized at the structure change.
  BandLike band;
  SolverOptions options;
  options.max_iterations = 10;
  options.initial_damping_quantile = 0.5;
  options.initial_damping_outlier_ratio = 1.0;
  LevenbergMarquardt lm(options);
  const auto [second, steady] = SolveTwiceCountingTheSecond(lm, band);
  EXPECT_FALSE(second.structure_rebuilt);
  EXPECT_LT(second.final_cost, second.initial_cost);
  EXPECT_EQ(steady.news, 0);
  EXPECT_EQ(steady.mallocs, 0);
}

// Not CHOLMOD supernodal: its numeric factorisation allocates by design (a transposed copy
// of the matrix per call in cholmod_factorize_p, and ATLAS's dsyrk allocates a workspace on
// every supernode update) -- measured ~60 allocations per iteration on this problem. It is
// therefore not eligible as the real-time default (docs/planner_solver.md).
INSTANTIATE_TEST_SUITE_P(RealTimeSolvers, AllocationTest,
                         ::testing::Values(LinearSolverType::kEigenSimplicialLdlt,
                                           LinearSolverType::kCholmodSimplicial,
                                           LinearSolverType::kEnvelopeLdlt));

TEST(SupernodalAllocationTest, AllocatesEveryIterationAsDocumented) {
  BandLike band;
  SolverOptions options;
  options.max_iterations = 10;
  options.linear_solver = LinearSolverType::kCholmodSupernodal;
  LevenbergMarquardt lm(options);
  const auto [second, steady] = SolveTwiceCountingTheSecond(lm, band);
  EXPECT_FALSE(second.structure_rebuilt);
  EXPECT_GE(steady.mallocs, second.iterations);  // at least one per factorisation
}

}  // namespace
}  // namespace coopnav::planner
