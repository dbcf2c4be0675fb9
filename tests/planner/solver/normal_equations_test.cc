#include "planner/solver/normal_equations.h"

#include <gtest/gtest.h>

#include <array>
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
                                           VariableOrdering::kTimeMajor, VariableOrdering::kAmd));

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
