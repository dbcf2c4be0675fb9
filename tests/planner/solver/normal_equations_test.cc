#include "planner/solver/normal_equations.h"

#include <gtest/gtest.h>

#include <array>
#include <deque>
#include <random>
#include <vector>

#include "tests/planner/solver/test_terms.h"

namespace coopnav::planner {
namespace {

using testing::LinearTerm;

// Three pose blocks and two time blocks, block 1 fixed, terms over 1-3 blocks.
struct Fixture {
  std::vector<std::vector<double>> values;
  std::vector<LinearTerm> terms;
  std::vector<std::vector<int>> term_blocks;
  std::vector<double> weights;
  Problem problem;
};

void BuildFixture(Fixture& f, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<int> sizes = {3, 3, 1, 3, 1};
  for (int s : sizes) {
    f.values.emplace_back(s);
    for (double& v : f.values.back()) v = u(rng);
  }
  f.term_blocks = {{0}, {0, 1}, {1, 2, 3}, {3, 4}, {4, 0}, {2}, {1}};
  for (const auto& blocks : f.term_blocks) {
    const int nr = 2;
    std::vector<int> bs;
    std::vector<std::vector<double>> a;
    for (int b : blocks) {
      bs.push_back(sizes[b]);
      a.emplace_back(nr * sizes[b]);
      for (double& v : a.back()) v = u(rng);
    }
    f.terms.emplace_back(bs, a, std::vector<double>{u(rng), u(rng)});
    f.weights.push_back(1.0 + std::abs(u(rng)));
  }
  const BlockKey keys[] = {{0, 0}, {0, 1}, {-1, 0}, {1, 1}, {-1, 1}};
  for (size_t b = 0; b < sizes.size(); ++b) {
    if (sizes[b] == 3) {
      f.problem.AddPoseBlock(f.values[b].data(), keys[b]);
    } else {
      f.problem.AddTimeBlock(f.values[b].data(), keys[b]);
    }
  }
  f.problem.SetFixed(1, true);
  for (size_t t = 0; t < f.terms.size(); ++t) {
    f.problem.AddTerm(&f.terms[t], f.weights[t], std::span<const int>(f.term_blocks[t]));
  }
}

class NormalEquationsTest : public ::testing::TestWithParam<VariableOrdering> {};

TEST_P(NormalEquationsTest, MatchesDenseJacobianProducts) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Fixture f;
    BuildFixture(f, seed);
    NormalEquations eq;
    eq.Build(f.problem, GetParam());
    ASSERT_TRUE(eq.IsBuiltFor(f.problem, GetParam()));
    EXPECT_EQ(eq.num_variables(), 3 + 1 + 3 + 1);  // block 1 is fixed
    EXPECT_EQ(eq.offset(1), -1);
    double cost = 0.0;
    ASSERT_TRUE(eq.Assemble(f.problem, &cost));

    // Dense J (rows: all residuals, columns: system variables) and weighted r.
    const int n = eq.num_variables();
    std::vector<std::vector<double>> j_rows;
    std::vector<double> r_all;
    double expected_cost = 0.0;
    for (size_t t = 0; t < f.terms.size(); ++t) {
      const auto& blocks = f.term_blocks[t];
      std::vector<const double*> params;
      std::vector<std::vector<double>> jb;
      std::vector<double*> jp;
      for (int b : blocks) {
        params.push_back(f.values[b].data());
        jb.emplace_back(2 * f.values[b].size());
      }
      for (auto& v : jb) jp.push_back(v.data());
      double r[2];
      ASSERT_TRUE(f.terms[t].Evaluate(params.data(), r, jp.data()));
      const double sw = std::sqrt(f.weights[t]);
      for (int k = 0; k < 2; ++k) {
        std::vector<double> row(n, 0.0);
        for (size_t i = 0; i < blocks.size(); ++i) {
          const int off = eq.offset(blocks[i]);
          if (off < 0) continue;
          const int s = static_cast<int>(f.values[blocks[i]].size());
          for (int c = 0; c < s; ++c) row[off + c] = sw * jb[i][k * s + c];
        }
        j_rows.push_back(row);
        r_all.push_back(sw * r[k]);
        expected_cost += sw * r[k] * sw * r[k];
      }
    }
    EXPECT_NEAR(cost, expected_cost, 1e-12);

    // Dense H from the CSC upper triangle; must be J^T J, and every pattern entry is upper.
    const SymmetricPattern p = eq.pattern();
    std::vector<std::vector<double>> h(n, std::vector<double>(n, 0.0));
    for (int c = 0; c < n; ++c) {
      EXPECT_EQ(p.row_idx[eq.diagonal_index(c)], c);
      for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
        ASSERT_LE(p.row_idx[k], c);
        if (k > p.col_ptr[c]) {
          ASSERT_LT(p.row_idx[k - 1], p.row_idx[k]);
        }
        h[p.row_idx[k]][c] = eq.hessian_values()[k];
        h[c][p.row_idx[k]] = eq.hessian_values()[k];
      }
    }
    for (int a = 0; a < n; ++a) {
      double g = 0.0;
      for (size_t k = 0; k < r_all.size(); ++k) g += j_rows[k][a] * r_all[k];
      EXPECT_NEAR(eq.gradient()[a], g, 1e-12);
      for (int b = 0; b < n; ++b) {
        double sum = 0.0;
        for (size_t k = 0; k < r_all.size(); ++k) sum += j_rows[k][a] * j_rows[k][b];
        EXPECT_NEAR(h[a][b], sum, 1e-12) << "seed " << seed << " H(" << a << "," << b << ")";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Orderings, NormalEquationsTest,
                         ::testing::Values(VariableOrdering::kAgentMajor,
                                           VariableOrdering::kTimeMajor, VariableOrdering::kAmd,
                                           VariableOrdering::kPeopleFirst,
                                           VariableOrdering::kAuto));

// A term whose curvature is kept within each agent: H has exactly the full H's same-agent
// blocks and no cross-agent block of that term (not even in the pattern); cost and gradient are
// the full ones. Blocks: a (agent 1, t1), b (agent 2, t1), c (agent 1, t2).
TEST(NormalEquationsCurvatureTest, WithinAgentLeavesOutOnlyTheCrossAgentBlocks) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::vector<double>> a(3, std::vector<double>(2 * 3));
  for (auto& m : a) {
    for (double& v : m) v = u(rng);
  }
  const LinearTerm triple({3, 3, 3}, a, {0.3, -0.2});
  const LinearTerm prior({3}, {{1, 0, 0, 0, 1, 0}}, {0.1, 0.4});
  std::array<std::array<double, 3>, 3> values = {{{0.1, 0.2, 0.3}, {-0.4, 0.5, 0.0}, {1, 2, 3}}};
  auto build = [&](Problem& problem, Problem::Curvature curvature) {
    const int pa = problem.AddPoseBlock(values[0].data(), {1, 1});
    const int pb = problem.AddPoseBlock(values[1].data(), {2, 1});
    const int pc = problem.AddPoseBlock(values[2].data(), {1, 2});
    problem.AddTerm(&triple, 2.0, {pa, pb, pc}, curvature);
    problem.AddTerm(&prior, 1.0, {pb});
  };
  Problem full_problem;
  Problem within_problem;
  build(full_problem, Problem::Curvature::kFull);
  build(within_problem, Problem::Curvature::kWithinAgent);
  for (VariableOrdering ordering : {VariableOrdering::kAgentMajor, VariableOrdering::kPeopleFirst}) {
    NormalEquations full;
    NormalEquations within;
    full.Build(full_problem, ordering);
    within.Build(within_problem, ordering);
    double full_cost = 0.0;
    double within_cost = 0.0;
    ASSERT_TRUE(full.Assemble(full_problem, &full_cost));
    ASSERT_TRUE(within.Assemble(within_problem, &within_cost));
    EXPECT_EQ(within_cost, full_cost);
    auto dense = [](const NormalEquations& eq) {
      const SymmetricPattern p = eq.pattern();
      std::vector<std::vector<double>> h(p.n, std::vector<double>(p.n, 0.0));
      std::vector<std::vector<bool>> present(p.n, std::vector<bool>(p.n, false));
      for (int c = 0; c < p.n; ++c) {
        for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
          h[p.row_idx[k]][c] = h[c][p.row_idx[k]] = eq.hessian_values()[k];
          present[p.row_idx[k]][c] = present[c][p.row_idx[k]] = true;
        }
      }
      return std::pair{h, present};
    };
    const auto [h_full, present_full] = dense(full);
    const auto [h_within, present_within] = dense(within);
    // Same layout in both (the blocks and the order are the same).
    for (int block = 0; block < 3; ++block) ASSERT_EQ(within.offset(block), full.offset(block));
    const int agent_of_block[] = {1, 2, 1};
    for (int i = 0; i < 9; ++i) {
      EXPECT_EQ(within.gradient()[i], full.gradient()[i]);
    }
    for (int bi = 0; bi < 3; ++bi) {
      for (int bj = 0; bj < 3; ++bj) {
        const bool same_agent = agent_of_block[bi] == agent_of_block[bj];
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) {
            const int i = full.offset(bi) + r;
            const int j = full.offset(bj) + c;
            EXPECT_TRUE(present_full[i][j]);
            EXPECT_EQ(present_within[i][j], same_agent) << bi << " " << bj;
            if (same_agent) {
              EXPECT_NEAR(h_within[i][j], h_full[i][j], 1e-15);
            }
          }
        }
      }
    }
  }
}

// Band-shaped problems: agent 0 (the robot) and h people with `poses` poses each, shared
// intervals, chain terms along each band (poses t, t+1, t+2 and intervals t, t+1), a social
// term robot t - person t and a pair term between every two people at every time.
struct BandProblem {
  std::vector<std::array<double, 3>> poses;
  std::vector<double> intervals;
  std::deque<LinearTerm> terms;  // stable addresses
  Problem problem;
};
void BuildBandProblem(BandProblem& b, int people, int poses, Problem::Curvature pair_curvature) {
  const int agents = people + 1;
  b.poses.assign(static_cast<size_t>(agents) * poses, {0.0, 0.0, 0.0});
  b.intervals.assign(poses - 1, 0.3);
  std::vector<int> pose(static_cast<size_t>(agents) * poses);
  std::vector<int> dt(poses - 1);
  for (int t = 0; t + 1 < poses; ++t) dt[t] = b.problem.AddTimeBlock(&b.intervals[t], {-1, t});
  for (int a = 0; a < agents; ++a) {
    for (int t = 0; t < poses; ++t) {
      pose[a * poses + t] = b.problem.AddPoseBlock(b.poses[a * poses + t].data(), {a, t});
    }
  }
  auto term = [](std::vector<int> sizes) {
    std::vector<std::vector<double>> a;
    for (int s : sizes) a.emplace_back(s, 1.0);
    return LinearTerm(sizes, a, {0.0});
  };
  for (int a = 0; a < agents; ++a) {
    for (int t = 0; t + 2 < poses; ++t) {
      b.terms.push_back(term({3, 3, 3, 1, 1}));
      b.problem.AddTerm(&b.terms.back(), 1.0,
                        {pose[a * poses + t], pose[a * poses + t + 1], pose[a * poses + t + 2],
                         dt[t], dt[t + 1]});
    }
  }
  for (int k = 1; k < agents; ++k) {
    for (int t = 0; t < poses; ++t) {
      b.terms.push_back(term({3, 3}));
      b.problem.AddTerm(&b.terms.back(), 1.0, {pose[t], pose[k * poses + t]});
      for (int l = k + 1; l < agents; ++l) {
        b.terms.push_back(term({3, 3}));
        b.problem.AddTerm(&b.terms.back(), 1.0, {pose[k * poses + t], pose[l * poses + t]},
                          pair_curvature);
      }
    }
  }
}

TEST(NormalEquationsOrderingTest, PeopleFirstPutsTheRobotAndTheIntervalsLast) {
  BandProblem b;
  BuildBandProblem(b, 2, 3, Problem::Curvature::kWithinAgent);
  NormalEquations eq;
  eq.Build(b.problem, VariableOrdering::kPeopleFirst);
  // Blocks: dt0, dt1 (0, 1), robot t0..t2 (2..4), person 1 (5..7), person 2 (8..10).
  EXPECT_EQ(eq.offset(5), 0);
  EXPECT_EQ(eq.offset(6), 3);
  EXPECT_EQ(eq.offset(8), 9);
  EXPECT_EQ(eq.offset(2), 18);  // robot t0
  EXPECT_EQ(eq.offset(0), 21);  // dt0 after the robot's pose at t0
  EXPECT_EQ(eq.offset(3), 22);
  EXPECT_EQ(eq.offset(1), 25);
  EXPECT_EQ(eq.offset(4), 26);
  EXPECT_EQ(eq.num_variables(), 29);
}

// kWithinAgentWhenSeparated: the pair terms keep their full curvature where auto chooses
// time-major (a few people: H has the cross-person blocks) and leave it out where it chooses
// people-first (a crowd: H is exactly the within-person one).
TEST(NormalEquationsCurvatureTest, WhenSeparatedIsExactOnTimeMajorAndWithinPersonOnPeopleFirst) {
  for (int people : {2, 16}) {
    BandProblem when_separated, full, within;
    BuildBandProblem(when_separated, people, 21, Problem::Curvature::kWithinAgentWhenSeparated);
    BuildBandProblem(full, people, 21, Problem::Curvature::kFull);
    BuildBandProblem(within, people, 21, Problem::Curvature::kWithinAgent);
    NormalEquations eq, eq_full, eq_within;
    eq.Build(when_separated.problem, VariableOrdering::kAuto);
    eq_full.Build(full.problem, eq.resolved_ordering());
    eq_within.Build(within.problem, eq.resolved_ordering());
    if (people == 2) {
      EXPECT_EQ(eq.resolved_ordering(), VariableOrdering::kTimeMajor);
      EXPECT_EQ(eq.pattern().nnz(), eq_full.pattern().nnz());
      EXPECT_GT(eq.pattern().nnz(), eq_within.pattern().nnz());
    } else {
      EXPECT_EQ(eq.resolved_ordering(), VariableOrdering::kPeopleFirst);
      EXPECT_EQ(eq.pattern().nnz(), eq_within.pattern().nnz());
      EXPECT_LT(eq.pattern().nnz(), eq_full.pattern().nnz());
    }
  }
}

// kAuto takes time-major for the robot's band with a person or two, and people-first for a
// crowd whose pairs are kept within each person; with the pairs' full curvature the people are
// coupled to each other and people-first would be the worse order for any crowd.
TEST(NormalEquationsOrderingTest, AutoChoosesByTheEnvelopeWork) {
  struct Case {
    int people;
    Problem::Curvature curvature;
    VariableOrdering expected;
  };
  for (const Case& c : {Case{1, Problem::Curvature::kWithinAgent, VariableOrdering::kTimeMajor},
                        Case{2, Problem::Curvature::kWithinAgent, VariableOrdering::kTimeMajor},
                        Case{16, Problem::Curvature::kWithinAgent, VariableOrdering::kPeopleFirst},
                        Case{32, Problem::Curvature::kWithinAgent, VariableOrdering::kPeopleFirst},
                        Case{16, Problem::Curvature::kFull, VariableOrdering::kTimeMajor},
                        Case{32, Problem::Curvature::kFull, VariableOrdering::kTimeMajor}}) {
    BandProblem b;
    BuildBandProblem(b, c.people, 21, c.curvature);
    NormalEquations eq;
    eq.Build(b.problem, VariableOrdering::kAuto);
    EXPECT_EQ(eq.resolved_ordering(), c.expected) << c.people << " people";
    EXPECT_EQ(eq.ordering(), VariableOrdering::kAuto);
    EXPECT_TRUE(eq.IsBuiltFor(b.problem, VariableOrdering::kAuto));
  }
}

TEST(NormalEquationsOrderingTest, TimeMajorInterleavesAgentsAgentMajorDoesNot) {
  // Two agents x 3 time steps of pose blocks, no terms needed for the layout.
  std::vector<std::array<double, 3>> poses(6);
  Problem problem;
  std::vector<int> ids;
  for (int agent = 0; agent < 2; ++agent) {
    for (int t = 0; t < 3; ++t)
      ids.push_back(problem.AddPoseBlock(poses[agent * 3 + t].data(), {agent, t}));
  }
  NormalEquations eq;
  eq.Build(problem, VariableOrdering::kAgentMajor);
  EXPECT_EQ(eq.offset(ids[0]), 0);
  EXPECT_EQ(eq.offset(ids[1]), 3);
  EXPECT_EQ(eq.offset(ids[3]), 9);
  eq.Build(problem, VariableOrdering::kTimeMajor);
  EXPECT_EQ(eq.offset(ids[0]), 0);
  EXPECT_EQ(eq.offset(ids[3]), 3);  // agent 1 at t0 right after agent 0 at t0
  EXPECT_EQ(eq.offset(ids[1]), 6);
  EXPECT_EQ(eq.pattern().nnz(), 6 * 6);  // six diagonal 3x3 upper triangles
}

}  // namespace
}  // namespace coopnav::planner
