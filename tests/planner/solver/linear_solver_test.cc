// Every linear solver against a dense LDL^T on random positive definite matrices with varied
// (banded, staggered, arrow-shaped) patterns and sizes around the envelope solver's row-group
// boundaries: the blocked kernels have separate code paths for the group's leading columns,
// pairs of columns, a left-over column and a short last group. The envelope solver's AVX2 and
// portable kernels are compared bit for bit (EnvelopeKernelsTest).
#include "planner/solver/linear_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace coopnav::planner {
namespace {

struct RandomMatrix {
  int n = 0;
  std::vector<int> col_ptr;
  std::vector<int> row_idx;
  std::vector<double> values;
  std::vector<std::vector<double>> dense;  // full symmetric matrix
};

// Column j holds rows from first(j) to j, each after the first kept with probability `density`;
// the diagonal dominates, so the matrix is definite. `first` may draw from the generator.
template <typename First>
RandomMatrix FillMatrix(std::mt19937& rng, int n, double density, First first_row) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> p(0.0, 1.0);
  RandomMatrix m;
  m.n = n;
  m.dense.assign(n, std::vector<double>(n, 0.0));
  m.col_ptr.push_back(0);
  for (int j = 0; j < n; ++j) {
    const int first = first_row(j);
    for (int i = first; i < j; ++i) {
      if (i != first && p(rng) > density) continue;
      const double v = u(rng);
      m.row_idx.push_back(i);
      m.values.push_back(v);
      m.dense[i][j] = m.dense[j][i] = v;
    }
    m.row_idx.push_back(j);
    m.values.push_back(0.0);
    m.col_ptr.push_back(static_cast<int>(m.row_idx.size()));
  }
  for (int j = 0; j < n; ++j) {
    double off = 0.0;
    for (int i = 0; i < n; ++i) off += i == j ? 0.0 : std::abs(m.dense[i][j]);
    const double d = off + 0.1 + p(rng);
    m.values[m.col_ptr[j + 1] - 1] = d;
    m.dense[j][j] = d;
  }
  return m;
}

// first(j) random within `band` of j, sometimes 0 (an arrow).
RandomMatrix MakeMatrix(unsigned seed, int n, int band, double density) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> p(0.0, 1.0);
  return FillMatrix(rng, n, density, [&](int j) {
    int first = std::max(0, j - static_cast<int>(p(rng) * band));
    if (p(rng) < 0.05) first = 0;
    return first;
  });
}

std::vector<double> DenseSolve(std::vector<std::vector<double>> a, std::vector<double> b) {
  const int n = static_cast<int>(b.size());
  for (int c = 0; c < n; ++c) {
    for (int r = c + 1; r < n; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int k = c; k < n; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    for (int k = r + 1; k < n; ++k) b[r] -= a[r][k] * b[k];
    b[r] /= a[r][r];
  }
  return b;
}

class LinearSolverTest : public ::testing::TestWithParam<LinearSolverType> {};

TEST_P(LinearSolverTest, MatchesDenseSolutionWithAndWithoutShift) {
  unsigned seed = 1;
  for (int n : {1, 2, 3, 4, 5, 7, 8, 9, 13, 16, 31, 64, 97}) {
    for (int band : {1, 3, 8, 40}) {
      for (double density : {1.0, 0.5}) {
        RandomMatrix m = MakeMatrix(++seed, n, band, density);
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        std::vector<double> rhs(n);
        for (double& v : rhs) v = u(rng);
        auto solver = MakeLinearSolver(GetParam());
        ASSERT_TRUE(solver->Analyze({n, m.col_ptr.data(), m.row_idx.data()}));
        for (double shift : {0.0, 0.7}) {
          std::vector<std::vector<double>> shifted = m.dense;
          for (int i = 0; i < n; ++i) shifted[i][i] += shift;
          const std::vector<double> expected = DenseSolve(shifted, rhs);
          ASSERT_TRUE(solver->Factorize(m.values.data(), shift));
          std::vector<double> x(n);
          ASSERT_TRUE(solver->Solve(rhs.data(), x.data()));
          for (int i = 0; i < n; ++i) {
            ASSERT_NEAR(x[i], expected[i], 1e-10 * (1.0 + std::abs(expected[i])))
                << "n " << n << " band " << band << " density " << density << " shift " << shift
                << " i " << i;
          }
        }
      }
    }
  }
}

// CHOLMOD's simplicial LDL^T factorises indefinite matrices without complaint (it only stops
// on a zero pivot), so it is not covered here; the optimiser's H + mu I is definite anyway.
TEST_P(LinearSolverTest, IndefiniteMatrixIsRefused) {
  if (GetParam() == LinearSolverType::kCholmodSimplicial) GTEST_SKIP();
  RandomMatrix m = MakeMatrix(3, 12, 4, 1.0);
  m.values[m.col_ptr[10] - 1] = -1.0;  // a negative diagonal entry in column 9
  auto solver = MakeLinearSolver(GetParam());
  ASSERT_TRUE(solver->Analyze({m.n, m.col_ptr.data(), m.row_idx.data()}));
  EXPECT_FALSE(solver->Factorize(m.values.data(), 0.0));
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, LinearSolverTest,
                         ::testing::Values(LinearSolverType::kEigenSimplicialLdlt,
                                           LinearSolverType::kCholmodSimplicial,
                                           LinearSolverType::kEnvelopeLdlt));

// The planner's time-major pattern: `slices` slices of `width` variables, each coupled to its own
// slice and the two before (the acceleration terms), entries kept with probability `density`
// (the first row of the reach always, so the envelope is two slices wide as in the planner).
RandomMatrix MakeSliceMatrix(unsigned seed, int slices, int width, double density) {
  std::mt19937 rng(seed);
  return FillMatrix(rng, slices * width, density,
                    [&](int j) { return std::max(0, (j / width - 2) * width + j % width); });
}

// Sizes n % 4 = 0 .. 3 (the short last row group) up to a few hundred, bands that give kernel
// lengths with every len % 4 (the scalar tails), arrows, and the planner's slice pattern.
std::vector<RandomMatrix> KernelTestMatrices() {
  std::vector<RandomMatrix> matrices;
  unsigned seed = 100;
  for (int n : {4, 5, 6, 7, 32, 33, 34, 35, 96, 97, 98, 99, 252, 253, 254, 255}) {
    for (int band : {3, 9, 40, 130}) {
      for (double density : {1.0, 0.4}) matrices.push_back(MakeMatrix(++seed, n, band, density));
    }
  }
  for (int width : {7, 16, 28, 52}) {  // 3h + 4 at h = 1, 4, 8, 16
    for (double density : {1.0, 0.6}) {
      matrices.push_back(MakeSliceMatrix(++seed, 300 / width, width, density));
    }
  }
  return matrices;
}

struct EnvelopeResult {
  std::vector<double> factor;  // rows of L, then 1 / D
  std::vector<double> solution;
};

EnvelopeResult FactorAndSolve(EnvelopeKernels kernels, const RandomMatrix& m, double shift,
                              const std::vector<double>& rhs) {
  auto solver = MakeLinearSolver(LinearSolverType::kEnvelopeLdlt, false, kernels);
  EnvelopeResult result;
  EXPECT_TRUE(solver->Analyze({m.n, m.col_ptr.data(), m.row_idx.data()}));
  EXPECT_TRUE(solver->Factorize(m.values.data(), shift));
  result.factor = EnvelopeFactorForTesting(*solver);
  result.solution.resize(rhs.size());
  EXPECT_TRUE(solver->Solve(rhs.data(), result.solution.data()));
  return result;
}

// Dense Eigen LDLT (pivoted) of the shifted matrix against the envelope solution: 1e-9 relative.
void ExpectMatchesDenseLdlt(const RandomMatrix& m, double shift, const std::vector<double>& rhs,
                            const std::vector<double>& x) {
  Eigen::MatrixXd a(m.n, m.n);
  for (int i = 0; i < m.n; ++i) {
    for (int j = 0; j < m.n; ++j) a(i, j) = m.dense[i][j] + (i == j ? shift : 0.0);
  }
  const Eigen::VectorXd expected =
      a.ldlt().solve(Eigen::Map<const Eigen::VectorXd>(rhs.data(), m.n));
  const double scale = expected.lpNorm<Eigen::Infinity>();
  for (int i = 0; i < m.n; ++i) {
    ASSERT_NEAR(x[i], expected[i], 1e-9 * scale) << "n " << m.n << " shift " << shift << " i " << i;
  }
}

std::vector<double> RandomRhs(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> rhs(n);
  for (double& v : rhs) v = u(rng);
  return rhs;
}

TEST(EnvelopeKernelsTest, SelectionFollowsTheRequestAndTheCpu) {
  EXPECT_FALSE(EnvelopeAvx2Selected(EnvelopeKernels::kPortable));
  EXPECT_EQ(EnvelopeAvx2Selected(EnvelopeKernels::kAvx2), CpuHasAvx2());
  if (!CpuHasAvx2()) {
    EXPECT_FALSE(EnvelopeAvx2Selected(EnvelopeKernels::kAuto));
  }
  // The other solvers have no envelope factor.
  EXPECT_TRUE(
      EnvelopeFactorForTesting(*MakeLinearSolver(LinearSolverType::kEigenSimplicialLdlt)).empty());
}

TEST(EnvelopeKernelsTest, PortableKernelsMatchDenseEigenLdlt) {
  unsigned seed = 0;
  for (const RandomMatrix& m : KernelTestMatrices()) {
    const std::vector<double> rhs = RandomRhs(++seed, m.n);
    for (double shift : {0.0, 0.7}) {
      const EnvelopeResult portable = FactorAndSolve(EnvelopeKernels::kPortable, m, shift, rhs);
      ASSERT_FALSE(portable.factor.empty());
      ExpectMatchesDenseLdlt(m, shift, rhs, portable.solution);
    }
  }
}

// The AVX2 compilation of the envelope solver gives the portable one's factor and solution bit
// for bit (same four lanes, same order, no FMA), so results do not depend on the machine.
TEST(EnvelopeKernelsTest, Avx2AndPortableKernelsAreBitIdentical) {
  if (!CpuHasAvx2()) GTEST_SKIP() << "the CPU has no AVX2: only the portable kernels run here";
  unsigned seed = 0;
  int compared = 0;
  for (const RandomMatrix& m : KernelTestMatrices()) {
    const std::vector<double> rhs = RandomRhs(++seed, m.n);
    for (double shift : {0.0, 0.7}) {
      const EnvelopeResult portable = FactorAndSolve(EnvelopeKernels::kPortable, m, shift, rhs);
      const EnvelopeResult avx2 = FactorAndSolve(EnvelopeKernels::kAvx2, m, shift, rhs);
      ASSERT_EQ(avx2.factor.size(), portable.factor.size());
      ASSERT_FALSE(avx2.factor.empty());
      EXPECT_EQ(std::memcmp(avx2.factor.data(), portable.factor.data(),
                            avx2.factor.size() * sizeof(double)),
                0)
          << "factor, n " << m.n << " shift " << shift;
      EXPECT_EQ(std::memcmp(avx2.solution.data(), portable.solution.data(),
                            avx2.solution.size() * sizeof(double)),
                0)
          << "solution, n " << m.n << " shift " << shift;
      ExpectMatchesDenseLdlt(m, shift, rhs, avx2.solution);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 2 * static_cast<int>(KernelTestMatrices().size()));
}

}  // namespace
}  // namespace coopnav::planner
