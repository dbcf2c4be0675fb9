#include "planner/solver/levenberg_marquardt.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "tests/planner/solver/test_terms.h"

namespace coopnav::planner {
namespace {

using testing::ChainLinkTerm;
using testing::FragileTerm;
using testing::LinearTerm;
using testing::PoseBetweenTerm;
using testing::PosePriorTerm;
using testing::RosenbrockTerm;
using testing::ScalarPriorTerm;
using testing::SteppingClock;

const SteadyClock kClock;

SolverOptions Options(int max_iterations,
                      LinearSolverType type = LinearSolverType::kEigenSimplicialLdlt,
                      VariableOrdering ordering = VariableOrdering::kTimeMajor) {
  SolverOptions options;
  options.max_iterations = max_iterations;
  options.linear_solver = type;
  options.ordering = ordering;
  return options;
}

// Rosenbrock's function from the classic start (-1.2, 1), minimum at (1, 1).
struct Rosenbrock {
  Rosenbrock() {
    const auto ia = problem.AddTimeBlock(&a, {0, 0});
    const auto ib = problem.AddTimeBlock(&b, {0, 1});
    problem.AddTerm(&term, 1.0, {ia, ib});
  }
  double a = -1.2;
  double b = 1.0;
  Problem problem;
  RosenbrockTerm term;
};

TEST(LevenbergMarquardtTest, RosenbrockConvergesToOneOneFromClassicStart) {
  Rosenbrock r;
  double& a = r.a;
  double& b = r.b;
  Problem& problem = r.problem;
  LevenbergMarquardt lm(Options(200));
  const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << ToString(summary.status);
  EXPECT_NEAR(a, 1.0, 1e-6);
  EXPECT_NEAR(b, 1.0, 1e-6);
  EXPECT_NEAR(summary.initial_cost, 2.2 * 2.2 + 10.0 * 10.0 * 0.44 * 0.44, 1e-9);
  EXPECT_LT(summary.final_cost, 1e-12);
  EXPECT_GT(summary.accepted_steps, 5);  // a curved valley: not solvable in one step
  EXPECT_LE(summary.accepted_steps, summary.iterations);
}

TEST(LevenbergMarquardtTest, WeightScalesTheCost) {
  double a = 0.0;
  double b = 0.0;
  Problem problem;
  const auto ia = problem.AddTimeBlock(&a, {0, 0});
  const auto ib = problem.AddTimeBlock(&b, {0, 1});
  RosenbrockTerm term;
  const auto t = problem.AddTerm(&term, 4.0, {ia, ib});
  double cost = 0.0;
  ASSERT_TRUE(problem.EvaluateCost(&cost));
  EXPECT_DOUBLE_EQ(cost, 4.0 * 1.0);  // r = [1, 0]
  EXPECT_DOUBLE_EQ(problem.TermCost(t), 4.0);
  problem.SetWeight(t, 0.0);
  ASSERT_TRUE(problem.EvaluateCost(&cost));
  EXPECT_DOUBLE_EQ(cost, 0.0);
}

// Random overdetermined linear least squares over mixed pose and time blocks: the solution
// of the normal equations computed densely here must be what LM reaches, for each linear
// solver and each ordering.
struct LinearProblem {
  std::vector<std::vector<double>> values;  // per block
  std::vector<LinearTerm> terms;
  std::vector<double> weights;
  std::vector<std::vector<int>> term_blocks;
  std::vector<int> sizes;
};

LinearProblem MakeLinearProblem(unsigned seed, int num_blocks, int num_terms) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  LinearProblem lp;
  for (int b = 0; b < num_blocks; ++b) {
    const int size = (b % 3 == 2) ? 1 : 3;
    lp.sizes.push_back(size);
    lp.values.emplace_back(size, 0.0);
    for (double& v : lp.values.back()) v = 0.1 * u(rng);  // headings stay inside (-pi, pi]
  }
  // A prior on each block keeps it full rank; the rest couple 2-3 random blocks.
  for (int t = 0; t < num_terms + num_blocks; ++t) {
    std::vector<int> blocks;
    if (t < num_blocks) {
      blocks = {t};
    } else {
      const int k = 2 + static_cast<int>(rng() % 2);
      while (static_cast<int>(blocks.size()) < k) {
        const int b = static_cast<int>(rng() % num_blocks);
        if (std::find(blocks.begin(), blocks.end(), b) == blocks.end()) blocks.push_back(b);
      }
    }
    const int nr = 1 + static_cast<int>(rng() % 3);
    std::vector<int> sizes;
    std::vector<std::vector<double>> a;
    for (int b : blocks) {
      sizes.push_back(lp.sizes[b]);
      a.emplace_back(nr * lp.sizes[b]);
      for (double& v : a.back()) v = u(rng);
    }
    std::vector<double> c(nr);
    for (double& v : c) v = 0.2 * u(rng);  // small: the solution keeps |theta| < pi
    lp.terms.emplace_back(sizes, a, c);
    lp.term_blocks.push_back(blocks);
    lp.weights.push_back(0.5 + std::abs(u(rng)));
  }
  return lp;
}

Problem BuildProblem(LinearProblem& lp, Problem::Curvature curvature = Problem::Curvature::kFull) {
  Problem problem;
  for (size_t b = 0; b < lp.values.size(); ++b) {
    const BlockKey key{static_cast<int>(b % 3), static_cast<int>(b / 3)};
    if (lp.sizes[b] == 3) {
      problem.AddPoseBlock(lp.values[b].data(), key);
    } else {
      problem.AddTimeBlock(lp.values[b].data(), key);
    }
  }
  for (size_t t = 0; t < lp.terms.size(); ++t) {
    problem.AddTerm(&lp.terms[t], lp.weights[t], std::span<const int>(lp.term_blocks[t]),
                    curvature);
  }
  return problem;
}

// Dense solution of the weighted normal equations by Gaussian elimination with pivoting.
std::vector<double> DenseSolution(const LinearProblem& lp) {
  std::vector<int> offset(lp.sizes.size() + 1, 0);
  for (size_t b = 0; b < lp.sizes.size(); ++b) offset[b + 1] = offset[b] + lp.sizes[b];
  const int n = offset.back();
  std::vector<std::vector<double>> h(n, std::vector<double>(n + 1, 0.0));
  for (size_t t = 0; t < lp.terms.size(); ++t) {
    const LinearTerm& term = lp.terms[t];
    const int nr = term.residual_dim();
    // J rows over all variables, and c, from the term at x = 0 (r(0) = -c).
    std::vector<std::vector<double>> j(nr, std::vector<double>(n, 0.0));
    std::vector<std::vector<double>> zeros;
    std::vector<const double*> params;
    std::vector<std::vector<double>> jb;
    std::vector<double*> jp;
    for (int b : lp.term_blocks[t]) {
      zeros.emplace_back(lp.sizes[b], 0.0);
      jb.emplace_back(nr * lp.sizes[b]);
    }
    for (size_t i = 0; i < zeros.size(); ++i) {
      params.push_back(zeros[i].data());
      jp.push_back(jb[i].data());
    }
    std::vector<double> r0(nr);
    term.Evaluate(params.data(), r0.data(), jp.data());
    for (size_t i = 0; i < lp.term_blocks[t].size(); ++i) {
      const int b = lp.term_blocks[t][i];
      for (int k = 0; k < nr; ++k) {
        for (int c = 0; c < lp.sizes[b]; ++c) j[k][offset[b] + c] = jb[i][k * lp.sizes[b] + c];
      }
    }
    for (int k = 0; k < nr; ++k) {
      for (int p = 0; p < n; ++p) {
        for (int q = 0; q < n; ++q) h[p][q] += lp.weights[t] * j[k][p] * j[k][q];
        h[p][n] -= lp.weights[t] * j[k][p] * r0[k];
      }
    }
  }
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    for (int r = c + 1; r < n; ++r) {
      if (std::abs(h[r][c]) > std::abs(h[pivot][c])) pivot = r;
    }
    std::swap(h[c], h[pivot]);
    for (int r = 0; r < n; ++r) {
      if (r == c) continue;
      const double f = h[r][c] / h[c][c];
      for (int k = c; k <= n; ++k) h[r][k] -= f * h[c][k];
    }
  }
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = h[i][n] / h[i][i];
  return x;
}

class LinearSolversAgreeTest
    : public ::testing::TestWithParam<std::tuple<LinearSolverType, VariableOrdering>> {};

TEST_P(LinearSolversAgreeTest, LinearLeastSquaresReachesTheDenseSolution) {
  const auto [type, ordering] = GetParam();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    LinearProblem lp = MakeLinearProblem(seed, 30, 60);
    const std::vector<double> expected = DenseSolution(lp);
    Problem problem = BuildProblem(lp);
    LevenbergMarquardt lm(Options(50, type, ordering));
    const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
    EXPECT_EQ(summary.status, SolverStatus::kConverged) << ToString(summary.status);
    int k = 0;
    for (size_t b = 0; b < lp.values.size(); ++b) {
      for (double v : lp.values[b]) {
        EXPECT_NEAR(v, expected[k], 1e-7) << "seed " << seed << " block " << b;
        ++k;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllSolversAndOrderings, LinearSolversAgreeTest,
    ::testing::Combine(::testing::Values(LinearSolverType::kEigenSimplicialLdlt,
                                         LinearSolverType::kCholmodSimplicial,
                                         LinearSolverType::kCholmodSupernodal,
                                         LinearSolverType::kEnvelopeLdlt),
                       ::testing::Values(VariableOrdering::kAgentMajor,
                                         VariableOrdering::kTimeMajor, VariableOrdering::kAmd,
                                         VariableOrdering::kMetis,
                                         VariableOrdering::kNestedDissection,
                                         VariableOrdering::kAmdIntervalsLast,
                                         VariableOrdering::kPeopleFirst,
                                         VariableOrdering::kAuto)));

// Curvature kept within each agent (Problem::Curvature::kWithinAgent) changes the steps, not
// the minimum: every term of the random problem couples blocks of different agents (BlockKey
// agent = block % 3), and the solve still reaches the dense exact solution, in more iterations
// than with the full curvature.
TEST(LevenbergMarquardtTest, WithinAgentCurvatureReachesTheSameMinimum) {
  for (VariableOrdering ordering :
       {VariableOrdering::kTimeMajor, VariableOrdering::kPeopleFirst, VariableOrdering::kAuto}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      LinearProblem lp = MakeLinearProblem(seed, 30, 60);
      const std::vector<double> expected = DenseSolution(lp);
      LinearProblem full_lp = MakeLinearProblem(seed, 30, 60);
      Problem full = BuildProblem(full_lp);
      Problem within = BuildProblem(lp, Problem::Curvature::kWithinAgent);
      // Stopped on the gradient only: the approximate curvature converges linearly, and a
      // cost-change stop would end it early. 1e-7: much smaller, and the cost reductions left
      // (~|g|^2) are below the cost's rounding, so steps are rejected until mu overflows.
      SolverOptions options = Options(1000, LinearSolverType::kEnvelopeLdlt, ordering);
      options.relative_cost_tolerance = 0.0;
      options.step_tolerance = 0.0;
      options.gradient_tolerance = 1e-7;
      LevenbergMarquardt full_lm(options);
      LevenbergMarquardt within_lm(options);
      const SolverSummary full_summary = full_lm.Solve(full, kClock, Duration::Max());
      const SolverSummary within_summary = within_lm.Solve(within, kClock, Duration::Max());
      EXPECT_EQ(within_summary.status, SolverStatus::kConverged)
          << ToString(within_summary.status);
      EXPECT_NEAR(within_summary.final_cost, full_summary.final_cost,
                  1e-12 * full_summary.final_cost);
      EXPECT_EQ(within_summary.reason, ConvergenceReason::kGradient);
      EXPECT_GT(within_summary.iterations, full_summary.iterations) << "seed " << seed;
      // Fewer entries in H: the cross-agent blocks are gone.
      EXPECT_LT(within_lm.normal_equations().pattern().nnz(),
                full_lm.normal_equations().pattern().nnz());
      int k = 0;
      for (size_t b = 0; b < lp.values.size(); ++b) {
        for (double v : lp.values[b]) {
          EXPECT_NEAR(v, expected[k], 1e-6) << "seed " << seed << " block " << b;
          ++k;
        }
      }
    }
  }
}

TEST(LevenbergMarquardtTest, CholmodOwnAmdAgreesWithEigen) {
  LinearProblem lp_eigen = MakeLinearProblem(7, 40, 90);
  LinearProblem lp_cholmod = MakeLinearProblem(7, 40, 90);
  Problem p_eigen = BuildProblem(lp_eigen);
  Problem p_cholmod = BuildProblem(lp_cholmod);
  SolverOptions cholmod_options = Options(50, LinearSolverType::kCholmodSupernodal);
  cholmod_options.use_cholmod_amd = true;
  LevenbergMarquardt lm_eigen(Options(50));
  LevenbergMarquardt lm_cholmod(cholmod_options);
  EXPECT_EQ(lm_eigen.Solve(p_eigen, kClock, Duration::Max()).status, SolverStatus::kConverged);
  EXPECT_EQ(lm_cholmod.Solve(p_cholmod, kClock, Duration::Max()).status, SolverStatus::kConverged);
  for (size_t b = 0; b < lp_eigen.values.size(); ++b) {
    for (size_t c = 0; c < lp_eigen.values[b].size(); ++c) {
      EXPECT_NEAR(lp_eigen.values[b][c], lp_cholmod.values[b][c], 1e-9);
    }
  }
}

// A 1-D chain x0 (fixed at 2) -> x1 -> ... -> x9, links of length 0.5 and a prior pulling the
// last one to 10: the least-squares solution spreads the misfit evenly over the 10 terms.
TEST(LevenbergMarquardtTest, ChainWithFixedStartSpreadsTheMisfitAndKeepsTheStart) {
  constexpr int kN = 10;
  std::vector<double> x(kN, 0.0);
  x[0] = 2.0;
  Problem problem;
  std::vector<int> ids;
  for (int i = 0; i < kN; ++i) ids.push_back(problem.AddTimeBlock(&x[i], {0, i}));
  problem.SetFixed(ids[0], true);
  ChainLinkTerm link(0.5);
  ScalarPriorTerm goal(10.0);
  for (int i = 0; i + 1 < kN; ++i) problem.AddTerm(&link, 1.0, {ids[i], ids[i + 1]});
  problem.AddTerm(&goal, 1.0, {ids[kN - 1]});
  LevenbergMarquardt lm(Options(20));
  const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_EQ(summary.status, SolverStatus::kConverged);
  EXPECT_EQ(x[0], 2.0);  // bit-exact: a fixed block is never written
  // Misfit: 2 + 9 * 0.5 = 6.5 vs 10, i.e. 3.5 shared by 10 equal residuals of 0.35.
  for (int i = 1; i < kN; ++i) EXPECT_NEAR(x[i], 2.0 + i * 0.85, 1e-8) << i;
  EXPECT_NEAR(summary.final_cost, 10 * 0.35 * 0.35, 1e-10);
  EXPECT_EQ(lm.normal_equations().num_variables(), kN - 1);
}

TEST(LevenbergMarquardtTest, FixingABlockChangesTheStructureAndIsRespected) {
  double pose_a[3] = {0.0, 0.0, 0.0};
  double pose_b[3] = {5.0, 5.0, 1.0};
  Problem problem;
  const auto a = problem.AddPoseBlock(pose_a, {0, 0});
  const auto b = problem.AddPoseBlock(pose_b, {0, 1});
  PosePriorTerm prior_a(1.0, 2.0, 0.5);
  PoseBetweenTerm between(1.0, 0.0, 0.0);
  problem.AddTerm(&prior_a, 1.0, {a});
  problem.AddTerm(&between, 1.0, {a, b});
  LevenbergMarquardt lm(Options(20));
  SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_TRUE(summary.structure_rebuilt);
  EXPECT_NEAR(pose_b[0], 2.0, 1e-8);
  EXPECT_NEAR(pose_b[1], 2.0, 1e-8);
  EXPECT_NEAR(pose_b[2], 0.5, 1e-8);

  summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_FALSE(summary.structure_rebuilt);

  problem.SetFixed(b, true);
  pose_b[0] = 7.0;
  pose_b[1] = -1.0;
  pose_b[2] = 0.25;
  summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_TRUE(summary.structure_rebuilt);
  EXPECT_EQ(pose_b[0], 7.0);
  EXPECT_EQ(pose_b[1], -1.0);
  EXPECT_EQ(pose_b[2], 0.25);
  // a now balances its prior (1, 2, 0.5) and b - (1, 0, 0) = (6, -1, 0.25): the mean.
  EXPECT_NEAR(pose_a[0], 3.5, 1e-8);
  EXPECT_NEAR(pose_a[1], 0.5, 1e-8);
  EXPECT_NEAR(pose_a[2], 0.375, 1e-8);
}

// A chain a0 - a1 - ... of `poses` poses: a prior on a0, unit steps along x between
// neighbours (or, with `skip`, from a0 straight to every other pose: same counts, other graph).
void BuildChain(Problem& problem, std::vector<std::array<double, 3>>& storage, int poses,
                const PosePriorTerm& prior, const PoseBetweenTerm& between, bool skip = false) {
  problem.Clear();
  for (int i = 0; i < poses; ++i) {
    storage[i] = {0.3 * i, 0.1 * (i % 3), 0.05 * i};
    problem.AddPoseBlock(storage[i].data(), {0, i});
  }
  problem.AddTerm(&prior, 1.0, {0});
  for (int i = 1; i < poses; ++i) problem.AddTerm(&between, 1.0, {skip ? 0 : i - 1, i});
}

TEST(LevenbergMarquardtTest, RebuiltIdenticalStructureReusesTheCachedPatternExactly) {
  PosePriorTerm prior(1.0, 2.0, 0.5);
  PoseBetweenTerm between(1.0, 0.0, 0.0);
  std::vector<std::array<double, 3>> storage(8);
  Problem problem;
  LevenbergMarquardt lm(Options(3));  // 3 iterations: not converged, so values show any change
  BuildChain(problem, storage, 6, prior, between);
  SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_TRUE(summary.structure_rebuilt);
  EXPECT_FALSE(summary.structure_reused);

  BuildChain(problem, storage, 7, prior, between);  // another length: a new structure
  summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_TRUE(summary.structure_rebuilt);
  EXPECT_EQ(lm.normal_equations().num_variables(), 21);

  BuildChain(problem, storage, 6, prior, between, /*skip=*/true);  // same counts, other graph
  summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_TRUE(summary.structure_rebuilt);
  EXPECT_FALSE(summary.structure_reused);
  const std::vector<std::array<double, 3>> skip_result(storage.begin(), storage.begin() + 6);

  BuildChain(problem, storage, 6, prior, between);  // the first structure again: cached
  summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_FALSE(summary.structure_rebuilt);
  EXPECT_TRUE(summary.structure_reused);
  EXPECT_EQ(lm.normal_equations().num_variables(), 18);
  const std::vector<std::array<double, 3>> cached(storage.begin(), storage.begin() + 6);

  // The same solve by a fresh solver: bit-identical values.
  LevenbergMarquardt fresh(Options(3));
  BuildChain(problem, storage, 6, prior, between);
  const SolverSummary reference = fresh.Solve(problem, kClock, Duration::Max());
  EXPECT_EQ(summary.final_cost, reference.final_cost);
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(cached[i][k], storage[i][k]) << i << " " << k;
  }
  // And the skip graph was really solved as a different problem.
  EXPECT_NE(skip_result[5][0], cached[5][0]);
}

TEST(LevenbergMarquardtTest, StructureCacheOfOneKeepsOnlyTheCurrentStructure) {
  PosePriorTerm prior(1.0, 2.0, 0.5);
  PoseBetweenTerm between(1.0, 0.0, 0.0);
  std::vector<std::array<double, 3>> storage(8);
  Problem problem;
  SolverOptions options = Options(3);
  options.structure_cache_size = 1;
  LevenbergMarquardt lm(options);
  BuildChain(problem, storage, 6, prior, between);
  lm.Solve(problem, kClock, Duration::Max());
  BuildChain(problem, storage, 6, prior, between);  // rebuilt, identical: reused
  SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_TRUE(summary.structure_reused);
  BuildChain(problem, storage, 7, prior, between);
  summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_TRUE(summary.structure_rebuilt);
  BuildChain(problem, storage, 6, prior, between);  // evicted by the 7-pose chain
  summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_TRUE(summary.structure_rebuilt);
  EXPECT_FALSE(summary.structure_reused);
}

TEST(LevenbergMarquardtTest, HeadingIsNormalisedAfterAcceptedSteps) {
  // Start at 3.0 rad, pulled towards 3.0 + 0.6 (= -2.683 wrapped); the wrapped prior residual
  // moves the heading across +pi, and the stored heading must come back into (-pi, pi].
  double pose[3] = {0.0, 0.0, 3.0};
  Problem problem;
  const auto p = problem.AddPoseBlock(pose, {0, 0});
  PosePriorTerm prior(0.0, 0.0, 3.6);
  problem.AddTerm(&prior, 1.0, {p});
  LevenbergMarquardt lm(Options(20));
  const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_EQ(summary.status, SolverStatus::kConverged);
  EXPECT_LE(pose[2], M_PI);
  EXPECT_GT(pose[2], -M_PI);
  EXPECT_NEAR(pose[2], 3.6 - 2.0 * M_PI, 1e-8);
}

TEST(LevenbergMarquardtTest, TimeBlockLowerBoundIsRespected) {
  // Prior pulls dt to -1 but dt may not go below 0.05.
  double dt = 0.3;
  Problem problem;
  const auto b = problem.AddTimeBlock(&dt, {0, 0}, 0.05);
  ScalarPriorTerm prior(-1.0);
  problem.AddTerm(&prior, 1.0, {b});
  LevenbergMarquardt lm(Options(30));
  lm.Solve(problem, kClock, Duration::Max());
  EXPECT_GE(dt, 0.05);
  EXPECT_NEAR(dt, 0.05, 1e-6);
}

TEST(LevenbergMarquardtTest, TimeoutStopsWithTheBestAcceptedPoint) {
  Rosenbrock r;
  Problem& problem = r.problem;
  // Every clock read advances 1 ms; a 10 ms budget allows only a few steps.
  SteppingClock clock(Duration::FromMilliseconds(1.0));
  LevenbergMarquardt lm(Options(1000));
  const SolverSummary summary = lm.Solve(problem, clock, Duration::FromMilliseconds(10.0));
  EXPECT_EQ(summary.status, SolverStatus::kTimeout);
  EXPECT_GE(summary.iterations, 1);
  EXPECT_LT(summary.iterations, 10);
  // Each step reads the clock three times (3 ms here): the solver does not start a step that
  // would end past the budget, so it never overruns it.
  EXPECT_LE(summary.elapsed, Duration::FromMilliseconds(10.0));
  EXPECT_GE(summary.elapsed, Duration::FromMilliseconds(7.0));
  // The values are those of the last accepted step: their cost is the reported final cost.
  double cost = 0.0;
  ASSERT_TRUE(problem.EvaluateCost(&cost));
  EXPECT_DOUBLE_EQ(cost, summary.final_cost);
  EXPECT_LE(summary.final_cost, summary.initial_cost);
}

TEST(LevenbergMarquardtTest, AllBlocksFixedIsConvergedAndTouchesNothing) {
  double a = 0.5;
  double b = 2.0;
  Problem problem;
  const auto ia = problem.AddTimeBlock(&a, {0, 0});
  const auto ib = problem.AddTimeBlock(&b, {0, 1});
  problem.SetFixed(ia, true);
  problem.SetFixed(ib, true);
  RosenbrockTerm term;
  problem.AddTerm(&term, 1.0, {ia, ib});
  for (const auto type :
       {LinearSolverType::kEigenSimplicialLdlt, LinearSolverType::kCholmodSimplicial,
        LinearSolverType::kCholmodSupernodal}) {
    LevenbergMarquardt lm(Options(10, type));
    const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
    EXPECT_EQ(summary.status, SolverStatus::kConverged);
    EXPECT_EQ(summary.iterations, 0);
    EXPECT_DOUBLE_EQ(summary.final_cost, 0.25 + 100.0 * 1.75 * 1.75);
    EXPECT_EQ(a, 0.5);
    EXPECT_EQ(b, 2.0);
  }
}

TEST(LevenbergMarquardtTest, MaxIterationsIsReportedAndBoundsTheWork) {
  Rosenbrock r;
  Problem& problem = r.problem;
  LevenbergMarquardt lm(Options(3));
  const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_EQ(summary.status, SolverStatus::kMaxIterations);
  EXPECT_EQ(summary.iterations, 3);
  EXPECT_LT(summary.final_cost, summary.initial_cost);
}

TEST(LevenbergMarquardtTest, SingularSystemStillConverges) {
  // Only x - y is observed: H is singular (rank 1 of 2). The identity damping keeps every
  // factorisation positive definite; the solver must converge to a point on the minimiser
  // line, not fail. Checked for every linear solver.
  for (const auto type :
       {LinearSolverType::kEigenSimplicialLdlt, LinearSolverType::kCholmodSimplicial,
        LinearSolverType::kCholmodSupernodal}) {
    double x = 0.0;
    double y = 0.0;
    Problem problem;
    const auto ix = problem.AddTimeBlock(&x, {0, 0});
    const auto iy = problem.AddTimeBlock(&y, {0, 1});
    ChainLinkTerm diff(3.0);  // r = y - x - 3
    problem.AddTerm(&diff, 1.0, {ix, iy});
    LevenbergMarquardt lm(Options(50, type));
    const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
    EXPECT_EQ(summary.status, SolverStatus::kConverged) << ToString(type);
    EXPECT_NEAR(y - x, 3.0, 1e-6) << ToString(type);
    EXPECT_LT(summary.final_cost, 1e-12);
  }
}

TEST(LevenbergMarquardtTest, UnconstrainedVariableDoesNotBreakTheSolve) {
  // A block no term touches has an all-zero row in H; it must stay where it is.
  double free_x = 0.7;
  double x = 5.0;
  Problem problem;
  problem.AddTimeBlock(&free_x, {0, 0});
  const auto ix = problem.AddTimeBlock(&x, {0, 1});
  ScalarPriorTerm prior(1.0);
  problem.AddTerm(&prior, 1.0, {ix});
  LevenbergMarquardt lm(Options(20));
  const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_EQ(summary.status, SolverStatus::kConverged);
  EXPECT_NEAR(x, 1.0, 1e-8);
  EXPECT_EQ(free_x, 0.7);
}

TEST(LevenbergMarquardtTest, StartingAtTheMinimumIsConvergenceNotFailure) {
  // Two stiff conflicting priors: the minimum x = 0 has a large cost (2e6), so near it any
  // cost reduction is below the cost's rounding; the solver must see that the model cannot
  // improve meaningfully and stop as converged, not reject until the damping blows up.
  for (const double start : {1e-12, 3e-12, 7e-12, -5e-12, 1e-11, 2.5e-11, -4e-11, 1e-10}) {
    double x = start;
    Problem problem;
    const auto ix = problem.AddTimeBlock(&x, {0, 0});
    ScalarPriorTerm left(-1.0);
    ScalarPriorTerm right(1.0);
    problem.AddTerm(&left, 1e6, {ix});
    problem.AddTerm(&right, 1e6, {ix});
    LevenbergMarquardt lm(Options(100));
    const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
    EXPECT_EQ(summary.status, SolverStatus::kConverged) << ToString(summary.status) << " " << start;
    EXPECT_NEAR(x, 0.0, 1e-9);
    EXPECT_NEAR(summary.final_cost, 2e6, 1e-6);
  }
}

TEST(LevenbergMarquardtTest, UnevaluableStartIsANumericalFailure) {
  double x = -1.0;  // FragileTerm cannot evaluate below 0.1
  Problem problem;
  const auto ix = problem.AddTimeBlock(&x, {0, 0});
  FragileTerm fragile(0.1);
  problem.AddTerm(&fragile, 1.0, {ix});
  LevenbergMarquardt lm(Options(10));
  EXPECT_EQ(lm.Solve(problem, kClock, Duration::Max()).status, SolverStatus::kNumericalFailure);
  EXPECT_EQ(x, -1.0);
}

TEST(LevenbergMarquardtTest, NanResidualIsANumericalFailure) {
  double x = 1.0;
  Problem problem;
  const auto ix = problem.AddTimeBlock(&x, {0, 0});
  FragileTerm fragile(0.1);
  fragile.set_poisoned(true);
  problem.AddTerm(&fragile, 1.0, {ix});
  LevenbergMarquardt lm(Options(10));
  EXPECT_EQ(lm.Solve(problem, kClock, Duration::Max()).status, SolverStatus::kNumericalFailure);
}

// x starts at 0.15 next to FragileTerm's limit (it refuses x < 0.1, weight 0.001) with a prior
// pulling it to 0, beyond the limit: full steps to the left land where the term cannot be
// evaluated.
struct NearTheLimit {
  NearTheLimit() {
    const auto ix = problem.AddTimeBlock(&x, {0, 0});
    problem.AddTerm(&fragile, 0.001, {ix});
    problem.AddTerm(&prior, 1.0, {ix});
  }
  double x = 0.15;
  Problem problem;
  FragileTerm fragile{0.1};
  ScalarPriorTerm prior{0.0, 3.0};
};

TEST(LevenbergMarquardtTest, StepsIntoUnevaluableRegionAreRejectedNotFatal) {
  // Such a step must be rejected and the solve continue.
  NearTheLimit p;
  double& x = p.x;
  LevenbergMarquardt lm(Options(100));
  const SolverSummary summary = lm.Solve(p.problem, kClock, Duration::Max());
  EXPECT_NE(summary.status, SolverStatus::kNumericalFailure);
  EXPECT_GE(x, 0.1);
  EXPECT_LT(summary.iterations, 100);
  EXPECT_GT(summary.iterations, summary.accepted_steps);  // some steps were rejected
  EXPECT_LT(summary.final_cost, summary.initial_cost);
}

TEST(LevenbergMarquardtTest, LineSearchShortensAStepIntoAnUnevaluableRegionInsteadOfRejectingIt) {
  // With the line search the steps below FragileTerm's limit are shortened into the evaluable
  // region and taken, so no factorisation is spent on a rejected step.
  NearTheLimit p;
  double& x = p.x;
  SolverOptions options = Options(100);
  options.line_search_steps = 10;
  LevenbergMarquardt lm(options);
  const SolverSummary summary = lm.Solve(p.problem, kClock, Duration::Max());
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << ToString(summary.status);
  EXPECT_GE(x, 0.1);
  EXPECT_GT(summary.line_search_trials, 0);
  EXPECT_EQ(summary.iterations, summary.accepted_steps);  // nothing rejected
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  // The minimum of 0.001 / x^2 + (3 x)^2, just above the limit: x^4 = 0.002 / 18.
  EXPECT_NEAR(x, std::pow(0.002 / 18.0, 0.25), 1e-6);
}

TEST(LevenbergMarquardtTest, LineSearchKeepsTheRosenbrockSolution) {
  Rosenbrock r;
  double& a = r.a;
  double& b = r.b;
  Problem& problem = r.problem;
  SolverOptions options = Options(200);
  options.line_search_steps = 4;
  options.initial_damping_factor = 1e-8;  // large first steps: the valley's wall is hit
  LevenbergMarquardt lm(options);
  const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << ToString(summary.status);
  EXPECT_NEAR(a, 1.0, 1e-6);
  EXPECT_NEAR(b, 1.0, 1e-6);
  EXPECT_GT(summary.line_search_trials, 0);
  EXPECT_LT(summary.final_cost, 1e-12);
}

TEST(LevenbergMarquardtTest, LineSearchTrialsAreBoundedAndAFailedSearchIsARejection) {
  // Every point left of the start is unevaluable and the prior pulls left: no trial of the
  // search can succeed, so each step costs at most line_search_steps trials and is rejected;
  // the solve ends with the start values, not a failure.
  double x = 0.1;
  Problem problem;
  const auto ix = problem.AddTimeBlock(&x, {0, 0});
  FragileTerm fragile(0.1);
  ScalarPriorTerm prior(-5.0, 1.0);
  problem.AddTerm(&fragile, 1e-6, {ix});
  problem.AddTerm(&prior, 1.0, {ix});
  SolverOptions options = Options(6);
  options.line_search_steps = 3;
  LevenbergMarquardt lm(options);
  const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
  EXPECT_NE(summary.status, SolverStatus::kNumericalFailure);
  EXPECT_EQ(summary.accepted_steps, 0);
  EXPECT_EQ(summary.line_search_trials, 3 * summary.iterations);
  EXPECT_EQ(x, 0.1);
}

TEST(LevenbergMarquardtTest, MinGainRatioRejectsStepsThatTheDefaultAccepts) {
  auto solve = [](double min_gain_ratio) {
    Rosenbrock r;
    double& a = r.a;
    double& b = r.b;
    Problem& problem = r.problem;
    SolverOptions options = Options(500);
    options.min_gain_ratio = min_gain_ratio;
    LevenbergMarquardt lm(options);
    const SolverSummary summary = lm.Solve(problem, kClock, Duration::Max());
    EXPECT_EQ(summary.status, SolverStatus::kConverged) << ToString(summary.status);
    EXPECT_NEAR(a, 1.0, 1e-6);
    EXPECT_NEAR(b, 1.0, 1e-6);
    return summary.iterations - summary.accepted_steps;
  };
  EXPECT_GT(solve(0.9), solve(0.0));
}

// Ten scalars x_i = 1 with priors r = x_i (H = J^T W J = w_i, g = w_i x_i): nine soft (w = 1)
// and one stiff (w = 1e8), the diagonal a crowd's collision hinge gives a few variables. One
// identity-damped step moves x_i to mu / (w_i + mu) (h = -g / (w + mu)).
struct OneStiffAmongSoft {
  OneStiffAmongSoft() {
    for (int i = 0; i < 10; ++i) {
      x[i] = 1.0;
      problem.AddTerm(&prior, i == 9 ? 1e8 : 1.0, {problem.AddTimeBlock(&x[i], {0, i})});
    }
  }
  // x_0 after one step with the given quantile and outlier ratio (tau = 1e-4).
  double SoftAfterOneStep(double quantile, double ratio) {
    SolverOptions options = Options(1);
    options.initial_damping_quantile = quantile;
    options.initial_damping_outlier_ratio = ratio;
    LevenbergMarquardt lm(options);
    EXPECT_EQ(lm.Solve(problem, kClock, Duration::Max()).accepted_steps, 1);
    return x[0];
  }
  double x[10];
  ScalarPriorTerm prior{0.0};
  Problem problem;
};

TEST(LevenbergMarquardtTest, OutlierRobustInitialDampingIgnoresAFewHugeCurvatures) {
  // Default: mu0 = 1e-4 * max diag = 1e4, the soft variables barely move: 1e4 / (1 + 1e4).
  EXPECT_NEAR(OneStiffAmongSoft().SoftAfterOneStep(1.0, 10.0), 1e4 / (1.0 + 1e4), 1e-12);
  // Median (sorted diagonal[5] = 1) times 10: mu0 = 1e-3, the soft variables take nearly the
  // Gauss-Newton step: 1e-3 / (1 + 1e-3).
  OneStiffAmongSoft robust;
  EXPECT_NEAR(robust.SoftAfterOneStep(0.5, 10.0), 1e-3 / (1.0 + 1e-3), 1e-12);
  EXPECT_NEAR(robust.x[9], 1e-3 / (1e8 + 1e-3), 1e-18);  // the stiff one as well
  // Unchanged where the quantile is within the ratio of the maximum, or is the maximum
  // (index floor(0.99 * 10) = 9): the same bits as the default.
  const double by_default = OneStiffAmongSoft().SoftAfterOneStep(1.0, 10.0);
  EXPECT_EQ(OneStiffAmongSoft().SoftAfterOneStep(0.5, 1e9), by_default);
  EXPECT_EQ(OneStiffAmongSoft().SoftAfterOneStep(0.99, 1.0), by_default);
}

TEST(LevenbergMarquardtTest, OutlierRobustInitialDampingKeepsTheMaximumOverUncurvedVariables) {
  // Seven of ten scalars appear in no term (diag(H) = 0, held only by the damping): the median
  // is 0 and mu0 would be 0 (no rejection could raise it); the maximum is used instead.
  auto solve = [](double quantile) {
    double x[10];
    Problem problem;
    ScalarPriorTerm prior{0.0};
    for (int i = 0; i < 10; ++i) {
      x[i] = 1.0;
      const auto b = problem.AddTimeBlock(&x[i], {0, i});
      if (i >= 7) problem.AddTerm(&prior, 1.0, {b});
    }
    SolverOptions options = Options(1);
    options.initial_damping_quantile = quantile;
    LevenbergMarquardt lm(options);
    EXPECT_EQ(lm.Solve(problem, kClock, Duration::Max()).accepted_steps, 1);
    return x[9];
  };
  EXPECT_NEAR(solve(0.5), 1e-4 / (1.0 + 1e-4), 1e-15);  // mu0 = 1e-4 * max diag = 1e-4
  EXPECT_EQ(solve(0.5), solve(1.0));
}

TEST(LevenbergMarquardtTest, JacobiScaledDampingReachesTheSolutions) {
  for (DampingType damping : {DampingType::kDiagonal, DampingType::kJacobiScaled}) {
    Rosenbrock r;
    double& a = r.a;
    double& b = r.b;
    Problem& problem = r.problem;
    SolverOptions options = Options(200);
    options.damping = damping;
    LevenbergMarquardt lm(options);
    EXPECT_EQ(lm.Solve(problem, kClock, Duration::Max()).status, SolverStatus::kConverged);
    EXPECT_NEAR(a, 1.0, 1e-6);
    EXPECT_NEAR(b, 1.0, 1e-6);
  }
  LinearProblem lp = MakeLinearProblem(3, 30, 60);
  const std::vector<double> expected = DenseSolution(lp);
  Problem problem = BuildProblem(lp);
  SolverOptions options = Options(50);
  options.damping = DampingType::kJacobiScaled;
  LevenbergMarquardt lm(options);
  EXPECT_EQ(lm.Solve(problem, kClock, Duration::Max()).status, SolverStatus::kConverged);
  int k = 0;
  for (const auto& block : lp.values) {
    for (double v : block) EXPECT_NEAR(v, expected[k++], 1e-7);
  }
}

TEST(LevenbergMarquardtTest, JacobiScaledDampingFloorIsInTheScaledVariables) {
  // r = 100 (x - 1): H = 10^4, s = 1 / (1 + 100). With min_diagonal 10 the floor binds in the
  // scaled variables (s^2 H ~ 0.98 < 10): D = 10 (1 + 100)^2 = 102 010, where Marquardt's
  // diag(H) uses max(H, 10) = 10^4. One step with mu = tau = 1 moves x by
  // -H (x0 - 1) / (H + D): half of the Gauss-Newton step with diag(H), 8.9 % with the scaling.
  auto one_step = [](DampingType damping) {
    double x = 2.0;
    Problem problem;
    const auto ix = problem.AddTimeBlock(&x, {0, 0});
    ScalarPriorTerm line(1.0, 100.0);
    problem.AddTerm(&line, 1.0, {ix});
    SolverOptions options = Options(1);
    options.damping = damping;
    options.initial_damping_factor = 1.0;
    options.min_diagonal = 10.0;
    LevenbergMarquardt lm(options);
    lm.Solve(problem, kClock, Duration::Max());
    return 2.0 - x;
  };
  EXPECT_NEAR(one_step(DampingType::kDiagonal), 0.5, 1e-12);
  EXPECT_NEAR(one_step(DampingType::kJacobiScaled), 1e4 / (1e4 + 10.0 * 101.0 * 101.0), 1e-12);
}

}  // namespace
}  // namespace coopnav::planner
