#include "planner/solver/linear_solver.h"

#include <cholmod.h>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace coopnav::planner {

const char* ToString(LinearSolverType type) {
  switch (type) {
    case LinearSolverType::kEigenSimplicialLdlt:
      return "eigen_simplicial_ldlt";
    case LinearSolverType::kCholmodSimplicial:
      return "cholmod_simplicial";
    case LinearSolverType::kCholmodSupernodal:
      return "cholmod_supernodal";
    case LinearSolverType::kEnvelopeLdlt:
      return "envelope_ldlt";
  }
  return "unknown";
}

namespace {

bool AllFinite(const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

using EigenMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// SimplicialLDLT::factorize() constructs an (unused, with the natural ordering) temporary
// sparse matrix on every call, i.e. one heap allocation per iteration. With the natural
// ordering and the upper triangle that temporary is never read, so we call the factorisation
// proper (factorize_preordered, protected) directly on our matrix.
class InPlaceLdlt final
    : public Eigen::SimplicialLDLT<EigenMatrix, Eigen::Upper, Eigen::NaturalOrdering<int>> {
 public:
  void FactorizeInPlace(const EigenMatrix& a) { this->template factorize_preordered<true>(a); }
  // vectorD() returns a copy (an allocation); this is the stored pivot vector itself.
  const Eigen::VectorXd& pivots() const { return this->m_diag; }
  double factor_nonzeros() const { return static_cast<double>(this->m_matrix.nonZeros()); }
};

// Eigen's SimplicialLDLT with the natural ordering: the variables arrive already ordered.
class EigenLdltSolver final : public LinearSolver {
 public:
  using Matrix = EigenMatrix;

  bool Analyze(const SymmetricPattern& pattern) override {
    n_ = pattern.n;
    matrix_.resize(n_, n_);
    matrix_.resizeNonZeros(pattern.nnz());
    std::copy(pattern.col_ptr, pattern.col_ptr + n_ + 1, matrix_.outerIndexPtr());
    std::copy(pattern.row_idx, pattern.row_idx + pattern.nnz(), matrix_.innerIndexPtr());
    std::fill(matrix_.valuePtr(), matrix_.valuePtr() + pattern.nnz(), 0.0);
    ldlt_.analyzePattern(matrix_);
    return ldlt_.info() == Eigen::Success;
  }

  bool Factorize(const double* values, double shift) override {
    std::copy(values, values + matrix_.nonZeros(), matrix_.valuePtr());
    ldlt_.setShift(shift);
    ldlt_.FactorizeInPlace(matrix_);
    if (ldlt_.info() != Eigen::Success) return false;
    // LDL^T does not fail on negative pivots; a positive definite matrix has none.
    const Eigen::VectorXd& d = ldlt_.pivots();
    for (Eigen::Index i = 0; i < d.size(); ++i) {
      if (!(d[i] > 0.0)) return false;
    }
    return true;
  }

  bool Solve(const double* rhs, double* solution) override {
    // x = L^-T D^-1 L^-1 b in place: `x = ldlt_.solve(b)` into a Map goes through a
    // temporary vector (one allocation per call).
    std::copy(rhs, rhs + n_, solution);
    Eigen::Map<Eigen::VectorXd> x(solution, n_);
    ldlt_.matrixL().solveInPlace(x);
    x.array() /= ldlt_.pivots().array();
    ldlt_.matrixU().solveInPlace(x);
    return AllFinite(solution, n_);
  }

  // Strictly lower entries plus the diagonal D, comparable with CHOLMOD's lnz.
  double factor_nonzeros() const override { return ldlt_.factor_nonzeros() + n_; }

 private:
  int n_ = 0;
  Matrix matrix_;
  InPlaceLdlt ldlt_;
};

// CHOLMOD reading our arrays through stack headers (no conversion, no copy). Solve uses
// cholmod_solve2, which keeps its result and workspace between calls.
class CholmodSolver final : public LinearSolver {
 public:
  CholmodSolver(bool supernodal, bool use_amd) {
    cholmod_start(&common_);
    common_.supernodal = supernodal ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
    common_.nmethods = 1;
    common_.method[0].ordering = use_amd ? CHOLMOD_AMD : CHOLMOD_NATURAL;
    common_.postorder = use_amd ? 1 : 0;
    common_.print = 0;
    common_.error_handler = nullptr;  // failures are reported through the return values
  }
  ~CholmodSolver() override {
    FreeFactor();
    if (x_ != nullptr) cholmod_free_dense(&x_, &common_);
    if (y_ != nullptr) cholmod_free_dense(&y_, &common_);
    if (e_ != nullptr) cholmod_free_dense(&e_, &common_);
    cholmod_finish(&common_);
  }
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  bool Analyze(const SymmetricPattern& pattern) override {
    FreeFactor();
    n_ = pattern.n;
    matrix_ = cholmod_sparse{};
    matrix_.nrow = static_cast<size_t>(pattern.n);
    matrix_.ncol = static_cast<size_t>(pattern.n);
    matrix_.nzmax = static_cast<size_t>(pattern.nnz());
    matrix_.p = const_cast<int*>(pattern.col_ptr);
    matrix_.i = const_cast<int*>(pattern.row_idx);
    matrix_.nz = nullptr;
    matrix_.x = nullptr;
    matrix_.z = nullptr;
    matrix_.stype = 1;  // upper triangle stored
    matrix_.itype = CHOLMOD_INT;
    matrix_.xtype = CHOLMOD_PATTERN;
    matrix_.dtype = CHOLMOD_DOUBLE;
    matrix_.sorted = 1;
    matrix_.packed = 1;
    factor_ = cholmod_analyze(&matrix_, &common_);
    return factor_ != nullptr && common_.status == CHOLMOD_OK;
  }

  bool Factorize(const double* values, double shift) override {
    if (factor_ == nullptr) return false;
    matrix_.xtype = CHOLMOD_REAL;
    matrix_.x = const_cast<double*>(values);  // read only
    double beta[2] = {shift, 0.0};
    const int ok = cholmod_factorize_p(&matrix_, beta, nullptr, 0, factor_, &common_);
    matrix_.x = nullptr;
    matrix_.xtype = CHOLMOD_PATTERN;
    return ok != 0 && common_.status == CHOLMOD_OK && factor_->minor == factor_->n;
  }

  bool Solve(const double* rhs, double* solution) override {
    if (factor_ == nullptr) return false;
    if (!factor_->is_super && !factor_->is_ll && factor_->ordering == CHOLMOD_NATURAL &&
        factor_->itype == CHOLMOD_INT) {
      SolveSimplicialLdl(rhs, solution);
      return AllFinite(solution, n_);
    }
    cholmod_dense b{};
    b.nrow = static_cast<size_t>(n_);
    b.ncol = 1;
    b.nzmax = static_cast<size_t>(n_);
    b.d = static_cast<size_t>(n_);
    b.x = const_cast<double*>(rhs);
    b.z = nullptr;
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_solve2(CHOLMOD_A, factor_, &b, nullptr, &x_, nullptr, &y_, &e_, &common_)) {
      return false;
    }
    const double* x = static_cast<const double*>(x_->x);
    std::copy(x, x + n_, solution);
    return AllFinite(solution, n_);
  }

  double factor_nonzeros() const override { return common_.lnz; }

 private:
  // cholmod_solve2 re-allocates its workspace on every call (measured: two allocations per
  // solve in SuiteSparse 5.12), so for the simplicial LDL^T with the natural ordering we do
  // the two triangular solves on CHOLMOD's factor ourselves. Column j of L holds the pivot
  // D_j first, then the below-diagonal entries (rows in Li).
  void SolveSimplicialLdl(const double* rhs, double* x) const {
    const int* lp = static_cast<const int*>(factor_->p);
    const int* li = static_cast<const int*>(factor_->i);
    const int* lnz = static_cast<const int*>(factor_->nz);
    const double* lx = static_cast<const double*>(factor_->x);
    std::copy(rhs, rhs + n_, x);
    for (int j = 0; j < n_; ++j) {  // L y = b
      const double xj = x[j];
      for (int k = lp[j] + 1; k < lp[j] + lnz[j]; ++k) x[li[k]] -= lx[k] * xj;
    }
    for (int j = 0; j < n_; ++j) x[j] /= lx[lp[j]];  // D z = y
    for (int j = n_ - 1; j >= 0; --j) {              // L^T x = z
      double xj = x[j];
      for (int k = lp[j] + 1; k < lp[j] + lnz[j]; ++k) xj -= lx[k] * x[li[k]];
      x[j] = xj;
    }
  }

  void FreeFactor() {
    if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
  }

  cholmod_common common_{};
  cholmod_sparse matrix_{};
  cholmod_factor* factor_ = nullptr;
  cholmod_dense* x_ = nullptr;
  cholmod_dense* y_ = nullptr;
  cholmod_dense* e_ = nullptr;
  int n_ = 0;
};

// The envelope solver's kernels are written once, as templates on a vector type, and compiled
// twice (EnvelopeLdltSolver::FactorizeAvx2 / FactorizePortable, Solve likewise): with Double4
// under target("avx2"), one 256-bit register, and for baseline x86-64 with the same four lanes
// as two SSE2 registers (Double2x2, or two passes of Double2 where 8 accumulators of four lanes
// would not fit in 16 registers). Lane l of an accumulator sums the products k = l mod 4 in
// increasing k either way, each lane-wise multiply and add is the same IEEE-754 operation, and
// the horizontal sums, (l0 + l1) + (l2 + l3), and the scalar tails (k >= len - len % 4) are
// written out in one fixed order, so both compilations give bit-identical factors and solutions
// (EnvelopeKernelsTest.Avx2AndPortableKernelsAreBitIdentical). target("avx2") deliberately leaves
// FMA out: GCC contracts a * b + c into an FMA by default (-ffp-contract=fast outside ISO mode)
// wherever the target has one, and the fused rounding would differ from the portable path (no
// vfmadd in the object file: docs/planner_solver.md, round 7). GCC does not reassociate
// floating-point arithmetic without -ffast-math, so the scalar code around the kernels, also
// compiled twice, is at most vectorised element-wise.
//
// Why not Double4 for both: GCC does lower a 32-byte vector to pairs of SSE2 operations on
// baseline x86-64, with the same bits, but keeps such vectors in memory (every accumulator
// stored and reloaded per update): the portable cycle measured 45 % slower than the old SSE2
// kernel. The struct of two registers stays in registers.
using Double2 = double __attribute__((vector_size(16)));
using Double4 = double __attribute__((vector_size(32)));
using Long2 = long long __attribute__((vector_size(16)));  // shuffle masks
using Long4 = long long __attribute__((vector_size(32)));
// Unaligned (8-byte), may_alias variants for the loads, returned by reference: a function
// returning a 32-byte vector by value would change the ABI between the compilations (-Wpsabi).
using Double2Unaligned = double __attribute__((vector_size(16), aligned(8), may_alias));
using Double4Unaligned = double __attribute__((vector_size(32), aligned(8), may_alias));

struct Double2x2 {
  Double2 lo;  // lanes 0, 1
  Double2 hi;  // lanes 2, 3
};
[[gnu::always_inline]] inline Double2x2 operator*(const Double2x2& a, const Double2x2& b) {
  return {a.lo * b.lo, a.hi * b.hi};
}
[[gnu::always_inline]] inline Double2x2& operator+=(Double2x2& a, const Double2x2& b) {
  a.lo += b.lo;
  a.hi += b.hi;
  return a;
}

// For each vector type: kWidth lanes, Load of kWidth unaligned doubles, Lane(v, i).
template <typename V>
struct Lanes;
template <>
struct Lanes<Double4> {
  static constexpr int kWidth = 4;
  [[gnu::always_inline]] static const Double4Unaligned& Load(const double* p) {
    return *reinterpret_cast<const Double4Unaligned*>(p);
  }
  [[gnu::always_inline]] static double Lane(const Double4& v, int i) { return v[i]; }
};
template <>
struct Lanes<Double2> {  // two of the four lanes (Dot4x2Body's passes)
  static constexpr int kWidth = 2;
  [[gnu::always_inline]] static const Double2Unaligned& Load(const double* p) {
    return *reinterpret_cast<const Double2Unaligned*>(p);
  }
};
template <>
struct Lanes<Double2x2> {
  static constexpr int kWidth = 4;
  [[gnu::always_inline]] static Double2x2 Load(const double* p) {
    return {*reinterpret_cast<const Double2Unaligned*>(p),
            *reinterpret_cast<const Double2Unaligned*>(p + 2)};
  }
  [[gnu::always_inline]] static double Lane(const Double2x2& v, int i) {
    return i < 2 ? v.lo[i] : v.hi[i - 2];
  }
};

// The horizontal sum, in one order for both types.
template <typename V>
[[gnu::always_inline]] inline double Sum4(const V& a) {
  using T = Lanes<V>;
  return (T::Lane(a, 0) + T::Lane(a, 1)) + (T::Lane(a, 2) + T::Lane(a, 3));
}

// Sum of a[k] * b[k] in four lanes (the additions do not wait on each other; the compiler may
// not reorder floating-point sums itself). The tail goes into lane 0 before the horizontal sum:
// the same bits as the scalar four-accumulator loop this replaced.
template <typename V>
[[gnu::always_inline]] inline double DotBody(const double* a, const double* b, int len) {
  using T = Lanes<V>;
  V acc{};
  int k = 0;
  for (; k + 4 <= len; k += 4) acc += V(T::Load(a + k)) * V(T::Load(b + k));
  double s0 = T::Lane(acc, 0);
  for (; k < len; ++k) s0 += a[k] * b[k];
  return (s0 + T::Lane(acc, 1)) + (T::Lane(acc, 2) + T::Lane(acc, 3));
}

// Rows of L computed together by the envelope factorisation: each loaded entry of an earlier
// row of L serves this many rows (the load, not the multiply, bounds the one-row kernel).
constexpr int kEnvelopeGroupRows = 4;

// acc[2 r + c] += y[r][k .. k + kWidth) * l_c[k .. k + kWidth) for k = first, first + 4, ..
// below whole: the main loop of Dot4x2Body, over kWidth of the four lanes.
template <typename V>
[[gnu::always_inline]] inline void Accumulate4x2(const double* const* y, const double* l0,
                                                 const double* l1, int first, int whole,
                                                 V acc[2 * kEnvelopeGroupRows]) {
  using T = Lanes<V>;
  for (int k = first; k < whole; k += 4) {
    const V m0 = T::Load(l0 + k);
    const V m1 = T::Load(l1 + k);
#pragma GCC unroll 4  // the accumulators must stay registers (constant indices)
    for (int r = 0; r < kEnvelopeGroupRows; ++r) {
      const V v = T::Load(y[r] + k);
      acc[2 * r] += v * m0;
      acc[2 * r + 1] += v * m1;
    }
  }
}

// s[r][c] += sum_{k < len} y[r][k] * l[c][k] for 4 rows r and 2 columns c: the register-blocked
// inner kernel (8 accumulators of four lanes: 6 loads per 8 multiply-adds, against 2 per 1 in a
// single dot product). With AVX2 the 8 accumulators are 8 registers, one pass. On baseline
// x86-64 they would be 16 SSE2 registers, all there are, and spill (the portable cycle measured
// +30 % against the old 2-lane kernel), so there the lanes are swept in two passes, lanes 0-1
// then 2-3, of 8 two-lane accumulators each. Every lane's chain of products is the same in both,
// and so is the horizontal sum (l0 + l1) + (l2 + l3).
template <typename V>
[[gnu::always_inline]] inline void Dot4x2Body(const double* const* y, const double* l0,
                                              const double* l1, int len,
                                              double s[kEnvelopeGroupRows][2]) {
  using T = Lanes<V>;
  constexpr int kAccumulators = 2 * kEnvelopeGroupRows;
  const int whole = len - len % 4;
  // pair[r] = (s[r][0], s[r][1]) + (Sum4 of accumulator 2 r, Sum4 of 2 r + 1), two lanes at a
  // time (element-wise the scalar code's operations: the same bits, fewer instructions).
  Double2 pair[kEnvelopeGroupRows];
  if constexpr (T::kWidth == 4) {
    V acc[kAccumulators] = {};
    Accumulate4x2(y, l0, l1, 0, whole, acc);
#pragma GCC unroll 4
    for (int r = 0; r < kEnvelopeGroupRows; ++r) {
      const V& a = acc[2 * r];
      const V& b = acc[2 * r + 1];
      // (a0 + a1, b0 + b1, a2 + a3, b2 + b3), then its halves added: Sum4's order.
      const V t =
          __builtin_shuffle(a, b, Long4{0, 4, 2, 6}) + __builtin_shuffle(a, b, Long4{1, 5, 3, 7});
      pair[r] = Double2{s[r][0], s[r][1]} + (Double2{t[0], t[1]} + Double2{t[2], t[3]});
    }
  } else {
    static_assert(T::kWidth == 2);
    V low[kAccumulators] = {};
    V high[kAccumulators] = {};
    Accumulate4x2(y, l0, l1, 0, whole, low);
    Accumulate4x2(y, l0, l1, 2, whole, high);
#pragma GCC unroll 4
    for (int r = 0; r < kEnvelopeGroupRows; ++r) {
      const V& la = low[2 * r];
      const V& lb = low[2 * r + 1];
      const V& ha = high[2 * r];
      const V& hb = high[2 * r + 1];
      // (a0 + a1, b0 + b1) + (a2 + a3, b2 + b3): Sum4's order.
      const Double2 lows =
          __builtin_shuffle(la, lb, Long2{0, 2}) + __builtin_shuffle(la, lb, Long2{1, 3});
      const Double2 highs =
          __builtin_shuffle(ha, hb, Long2{0, 2}) + __builtin_shuffle(ha, hb, Long2{1, 3});
      pair[r] = Double2{s[r][0], s[r][1]} + (lows + highs);
    }
  }
  for (int k = whole; k < len; ++k) {
    const Double2 l = {l0[k], l1[k]};
#pragma GCC unroll 4
    for (int r = 0; r < kEnvelopeGroupRows; ++r) pair[r] += Double2{y[r][k], y[r][k]} * l;
  }
#pragma GCC unroll 4
  for (int r = 0; r < kEnvelopeGroupRows; ++r) {
    s[r][0] = pair[r][0];
    s[r][1] = pair[r][1];
  }
}

// s[r] += sum_{k < len} y[r][k] * l[k] for 4 rows (one column left over).
template <typename V>
[[gnu::always_inline]] inline void Dot4x1Body(const double* const* y, const double* l, int len,
                                              double s[kEnvelopeGroupRows]) {
  using T = Lanes<V>;
  V a0{}, a1{}, a2{}, a3{};
  int k = 0;
  for (; k + 4 <= len; k += 4) {
    const V m = T::Load(l + k);
    a0 += V(T::Load(y[0] + k)) * m;
    a1 += V(T::Load(y[1] + k)) * m;
    a2 += V(T::Load(y[2] + k)) * m;
    a3 += V(T::Load(y[3] + k)) * m;
  }
  s[0] += Sum4(a0);
  s[1] += Sum4(a1);
  s[2] += Sum4(a2);
  s[3] += Sum4(a3);
  for (; k < len; ++k) {
    for (int r = 0; r < kEnvelopeGroupRows; ++r) s[r] += y[r][k] * l[k];
  }
}

// The vector types of the two compilations (DotBody and Dot4x1Body take V, Dot4x2Body V4x2).
struct PortableKernels {
  using V = Double2x2;
  using V4x2 = Double2;
};
struct Avx2Kernels {
  using V = Double4;
  using V4x2 = Double4;
};

bool CpuAvx2() {
  static const bool has = [] {
    __builtin_cpu_init();  // safe to call early (e.g. from a static initialiser)
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return has;
}

// COOPNAV_NO_AVX2 (set, not "0"): kAuto takes the portable kernels. Read once per process.
bool Avx2DisabledByEnvironment() {
  static const bool disabled = [] {
    const char* v = std::getenv("COOPNAV_NO_AVX2");
    return v != nullptr && v[0] != '\0' && std::strcmp(v, "0") != 0;
  }();
  return disabled;
}

// LDL^T with row i of L stored densely from first(i) (the smallest row index in column i of the
// upper triangle) to i - 1: the envelope, which contains all fill. Row i: y_j = A_ij -
// sum_k y_k L_jk for j = first(i) .. i - 1 (y_j = L_ij D_j), then L_ij = y_j / D_j and D_i =
// A_ii - sum_j y_j L_ij. Every sum runs over contiguous memory.
//
// Rows are computed in groups of kEnvelopeGroupRows consecutive rows, stored from the group's
// smallest first(i) (the entries a row gains by that are structural zeros and stay exactly
// zero): against the columns before the group the rows are independent, so one pass over an
// earlier row of L serves all of them (Dot4x2); inside the group they are finished one after
// the other. Measured on the planning problem (docs/planner_solver.md, round 4): the
// factorisation, 72 % of the cycle at 16 humans, became ~1.7x faster.
class EnvelopeLdltSolver final : public LinearSolver {
 public:
  explicit EnvelopeLdltSolver(bool avx2) : avx2_(avx2) {}

  bool Analyze(const SymmetricPattern& pattern) override {
    n_ = pattern.n;
    col_ptr_ = pattern.col_ptr;
    row_idx_ = pattern.row_idx;
    first_.assign(static_cast<size_t>(n_), 0);
    stored_first_.assign(static_cast<size_t>(n_), 0);
    row_start_.assign(static_cast<size_t>(n_) + 1, 0);
    for (int i = 0; i < n_; ++i) {
      // Rows ascend within a column and the diagonal is last: the first entry is the smallest.
      first_[i] = pattern.row_idx[pattern.col_ptr[i]];
    }
    for (int i0 = 0; i0 < n_; i0 += kEnvelopeGroupRows) {
      const int end = std::min(n_, i0 + kEnvelopeGroupRows);
      const int group_first = *std::min_element(first_.begin() + i0, first_.begin() + end);
      for (int i = i0; i < end; ++i) {
        stored_first_[i] = group_first;
        row_start_[i + 1] = row_start_[i] + (i - group_first);
      }
    }
    envelope_.assign(static_cast<size_t>(row_start_[n_]), 0.0);
    inverse_pivots_.assign(static_cast<size_t>(n_), 0.0);
    return true;
  }

  bool Factorize(const double* values, double shift) override {
    return avx2_ ? FactorizeAvx2(values, shift) : FactorizePortable(values, shift);
  }

  bool Solve(const double* rhs, double* x) override {
    if (avx2_) {
      SolveAvx2(rhs, x);
    } else {
      SolvePortable(rhs, x);
    }
    return AllFinite(x, n_);
  }

  double factor_nonzeros() const override { return static_cast<double>(row_start_[n_] + n_); }

  // Rows of L (envelope storage), then 1 / D: for the tests comparing the two kernel sets.
  std::vector<double> FactorCopy() const {
    std::vector<double> copy(envelope_);
    copy.insert(copy.end(), inverse_pivots_.begin(), inverse_pivots_.end());
    return copy;
  }

 private:
  // Factorize and Solve compiled twice with their kernels inlined (as the old kernels were):
  // the scalar code around the kernels is compiled with AVX2 too, which without FMA changes no
  // rounding (vectorised element-wise, never reassociated).
  bool FactorizePortable(const double* values, double shift) {
    return FactorizeBody<PortableKernels>(values, shift);
  }
  [[gnu::target("avx2")]] bool FactorizeAvx2(const double* values, double shift) {
    return FactorizeBody<Avx2Kernels>(values, shift);
  }
  void SolvePortable(const double* rhs, double* x) { SolveBody<PortableKernels>(rhs, x); }
  [[gnu::target("avx2")]] void SolveAvx2(const double* rhs, double* x) {
    SolveBody<Avx2Kernels>(rhs, x);
  }

  template <typename K>
  [[gnu::always_inline]] bool FactorizeBody(const double* values, double shift) {
    using V = typename K::V;
    using V4x2 = typename K::V4x2;
    for (int i0 = 0; i0 < n_; i0 += kEnvelopeGroupRows) {
      const int rows = std::min(kEnvelopeGroupRows, n_ - i0);
      const int gf = stored_first_[i0];
      // y[r][k - gf]: row i0 + r at column k (k >= gf).
      double* y[kEnvelopeGroupRows];
      for (int r = 0; r < rows; ++r) {
        const int i = i0 + r;
        y[r] = envelope_.data() + row_start_[i];
        std::fill(y[r], y[r] + (i - gf), 0.0);
        const int diagonal = col_ptr_[i + 1] - 1;
        for (int k = col_ptr_[i]; k < diagonal; ++k) y[r][row_idx_[k] - gf] = values[k];
      }
      int j = gf;
      if (rows == kEnvelopeGroupRows) {
        // The columns before the group, two at a time: column j + 1's sums need y[.][j], so
        // both run over [.., j) and j + 1 gets its last product once y[.][j] is final.
        const double* at[kEnvelopeGroupRows];
        for (; j + 1 < i0; j += 2) {
          const int k0 = std::max(gf, first_[j]);
          const int k1 = std::max(gf, first_[j + 1]);
          const int shared = std::min(std::max(k0, k1), j);
          double s[kEnvelopeGroupRows][2] = {};
          if (k0 < shared || k1 < shared) {
            const int lead = std::min(k0, k1);
            const int c = k0 < shared ? 0 : 1;
            for (int r = 0; r < kEnvelopeGroupRows; ++r) at[r] = y[r] + (lead - gf);
            double lead_sum[kEnvelopeGroupRows] = {};
            Dot4x1Body<V>(at, L(j + c, lead), shared - lead, lead_sum);
            for (int r = 0; r < kEnvelopeGroupRows; ++r) s[r][c] = lead_sum[r];
          }
          for (int r = 0; r < kEnvelopeGroupRows; ++r) at[r] = y[r] + (shared - gf);
          Dot4x2Body<V4x2>(at, L(j, shared), L(j + 1, shared), j - shared, s);
          const double l1_j = k1 <= j ? *L(j + 1, j) : 0.0;
          for (int r = 0; r < kEnvelopeGroupRows; ++r) {
            double& y_j = y[r][j - gf];
            y_j -= s[r][0];
            y[r][j + 1 - gf] -= s[r][1] + y_j * l1_j;
          }
        }
        if (j < i0) {
          const int k0 = std::max(gf, first_[j]);
          for (int r = 0; r < kEnvelopeGroupRows; ++r) at[r] = y[r] + (k0 - gf);
          double s0[kEnvelopeGroupRows] = {};
          Dot4x1Body<V>(at, L(j, k0), j - k0, s0);
          for (int r = 0; r < kEnvelopeGroupRows; ++r) y[r][j - gf] -= s0[r];
          ++j;
        }
      }
      // The rest row by row: the columns before the group not done above (a short last
      // group), then the group's own columns, each needing the rows before it finished.
      for (int r = 0; r < rows; ++r) {
        const int i = i0 + r;
        for (int c = j; c < i; ++c) {
          const int k0 = std::max(gf, first_[c]);
          y[r][c - gf] -= DotBody<V>(y[r] + (k0 - gf), L(c, k0), c - k0);
        }
        // L_ic = y_c / D_c by a multiplication: a division per envelope entry was 8 % of
        // the factorisation (divsd's throughput), the product differs by at most an ulp.
        // D_i = A_ii - sum_c L_ic y_c in four lanes (one serial chain of subtractions was 9 %).
        double d = values[col_ptr_[i + 1] - 1] + shift;
        double* yr = y[r];
        const double* inverse = inverse_pivots_.data() + gf;
        for (int c = 0; c < i - gf; ++c) {
          const double l = yr[c] * inverse[c];
          d -= l * yr[c];
          yr[c] = l;
        }
        if (!(d > 0.0) || !std::isfinite(d)) return false;
        inverse_pivots_[i] = 1.0 / d;
      }
    }
    return true;
  }

  template <typename K>
  [[gnu::always_inline]] void SolveBody(const double* rhs, double* x) {
    for (int i = 0; i < n_; ++i) {  // L z = b
      const int fi = first_[i];
      x[i] = rhs[i] - DotBody<typename K::V>(L(i, fi), x + fi, i - fi);
    }
    for (int i = 0; i < n_; ++i) x[i] *= inverse_pivots_[i];  // D w = z
    for (int i = n_ - 1; i >= 0; --i) {                       // L^T x = w
      const int fi = first_[i];
      const double* li = L(i, fi);
      const double xi = x[i];
      for (int k = 0; k < i - fi; ++k) x[fi + k] -= li[k] * xi;
    }
  }

  // Entry (i, k) of L, k in [stored_first_[i], i): row i is contiguous from there.
  const double* L(int i, int k) const {
    return envelope_.data() + row_start_[i] + (k - stored_first_[i]);
  }

  bool avx2_ = false;  // the AVX2 compilation of Factorize and Solve (bit-identical results)
  int n_ = 0;
  const int* col_ptr_ = nullptr;
  const int* row_idx_ = nullptr;
  std::vector<int> first_;         // first structural non-zero of row i
  std::vector<int> stored_first_;  // where row i's storage starts (its group's smallest first)
  std::vector<int> row_start_;
  std::vector<double> envelope_;
  std::vector<double> inverse_pivots_;  // 1 / D
};

}  // namespace

bool CpuHasAvx2() { return CpuAvx2(); }

bool EnvelopeAvx2Selected(EnvelopeKernels kernels) {
  switch (kernels) {
    case EnvelopeKernels::kAuto:
      return CpuAvx2() && !Avx2DisabledByEnvironment();
    case EnvelopeKernels::kPortable:
      return false;
    case EnvelopeKernels::kAvx2:
      return CpuAvx2();
  }
  return false;
}

std::vector<double> EnvelopeFactorForTesting(const LinearSolver& solver) {
  const auto* envelope = dynamic_cast<const EnvelopeLdltSolver*>(&solver);
  return envelope != nullptr ? envelope->FactorCopy() : std::vector<double>{};
}

std::unique_ptr<LinearSolver> MakeLinearSolver(LinearSolverType type, bool use_cholmod_amd,
                                               EnvelopeKernels kernels) {
  switch (type) {
    case LinearSolverType::kEigenSimplicialLdlt:
      return std::make_unique<EigenLdltSolver>();
    case LinearSolverType::kCholmodSimplicial:
      return std::make_unique<CholmodSolver>(false, use_cholmod_amd);
    case LinearSolverType::kCholmodSupernodal:
      return std::make_unique<CholmodSolver>(true, use_cholmod_amd);
    case LinearSolverType::kEnvelopeLdlt:
      return std::make_unique<EnvelopeLdltSolver>(EnvelopeAvx2Selected(kernels));
  }
  return nullptr;
}

}  // namespace coopnav::planner
