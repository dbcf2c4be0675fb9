#include "planner/solver/linear_solver.h"

#include <cholmod.h>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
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

// Sum of a[k] * b[k]: four accumulators, so the additions do not wait on each other (the
// compiler may not reorder floating-point sums itself).
double Dot(const double* a, const double* b, int len) {
  double s0 = 0.0;
  double s1 = 0.0;
  double s2 = 0.0;
  double s3 = 0.0;
  int k = 0;
  for (; k + 4 <= len; k += 4) {
    s0 += a[k] * b[k];
    s1 += a[k + 1] * b[k + 1];
    s2 += a[k + 2] * b[k + 2];
    s3 += a[k + 3] * b[k + 3];
  }
  for (; k < len; ++k) s0 += a[k] * b[k];
  return (s0 + s1) + (s2 + s3);
}

// Two doubles in one SSE2 register (GCC / Clang vector extension: the baseline x86-64 and
// AArch64 instruction sets both have it, and element-wise multiply and add round exactly as the
// scalar code does, so results do not depend on the machine).
using Double2 = double __attribute__((vector_size(16)));
inline Double2 Load2(const double* p) {
  Double2 v;
  __builtin_memcpy(&v, p, sizeof(v));  // unaligned load (movupd)
  return v;
}

// Rows of L computed together by the envelope factorisation: each loaded entry of an earlier
// row of L serves this many rows (the load, not the multiply, bounds the one-row kernel).
constexpr int kEnvelopeGroupRows = 4;

// s[r][c] += sum_{k < len} y[r][k] * l[c][k] for 4 rows r and 2 columns c: the register-blocked
// inner kernel (8 two-wide accumulators: 6 loads per 8 multiply-adds, against 2 per 1 in a
// single dot product).
void Dot4x2(const double* const* y, const double* l0, const double* l1, int len,
            double s[kEnvelopeGroupRows][2]) {
  Double2 a00 = {0.0, 0.0}, a01 = a00, a10 = a00, a11 = a00;
  Double2 a20 = a00, a21 = a00, a30 = a00, a31 = a00;
  int k = 0;
  for (; k + 2 <= len; k += 2) {
    const Double2 m0 = Load2(l0 + k);
    const Double2 m1 = Load2(l1 + k);
    Double2 v = Load2(y[0] + k);
    a00 += v * m0;
    a01 += v * m1;
    v = Load2(y[1] + k);
    a10 += v * m0;
    a11 += v * m1;
    v = Load2(y[2] + k);
    a20 += v * m0;
    a21 += v * m1;
    v = Load2(y[3] + k);
    a30 += v * m0;
    a31 += v * m1;
  }
  s[0][0] += a00[0] + a00[1];
  s[0][1] += a01[0] + a01[1];
  s[1][0] += a10[0] + a10[1];
  s[1][1] += a11[0] + a11[1];
  s[2][0] += a20[0] + a20[1];
  s[2][1] += a21[0] + a21[1];
  s[3][0] += a30[0] + a30[1];
  s[3][1] += a31[0] + a31[1];
  for (; k < len; ++k) {
    for (int r = 0; r < kEnvelopeGroupRows; ++r) {
      s[r][0] += y[r][k] * l0[k];
      s[r][1] += y[r][k] * l1[k];
    }
  }
}

// s[r] += sum_{k < len} y[r][k] * l[k] for 4 rows (one column left over).
void Dot4x1(const double* const* y, const double* l, int len, double s[kEnvelopeGroupRows]) {
  Double2 a0 = {0.0, 0.0}, a1 = a0, a2 = a0, a3 = a0;
  int k = 0;
  for (; k + 2 <= len; k += 2) {
    const Double2 m = Load2(l + k);
    a0 += Load2(y[0] + k) * m;
    a1 += Load2(y[1] + k) * m;
    a2 += Load2(y[2] + k) * m;
    a3 += Load2(y[3] + k) * m;
  }
  s[0] += a0[0] + a0[1];
  s[1] += a1[0] + a1[1];
  s[2] += a2[0] + a2[1];
  s[3] += a3[0] + a3[1];
  for (; k < len; ++k) {
    for (int r = 0; r < kEnvelopeGroupRows; ++r) s[r] += y[r][k] * l[k];
  }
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
            Dot4x1(at, L(j + c, lead), shared - lead, lead_sum);
            for (int r = 0; r < kEnvelopeGroupRows; ++r) s[r][c] = lead_sum[r];
          }
          for (int r = 0; r < kEnvelopeGroupRows; ++r) at[r] = y[r] + (shared - gf);
          Dot4x2(at, L(j, shared), L(j + 1, shared), j - shared, s);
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
          Dot4x1(at, L(j, k0), j - k0, s0);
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
          y[r][c - gf] -= Dot(y[r] + (k0 - gf), L(c, k0), c - k0);
        }
        // L_ic = y_c / D_c by a multiplication: a division per envelope entry was 8 % of
        // the factorisation (divsd's throughput), the product differs by at most an ulp.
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

  bool Solve(const double* rhs, double* x) override {
    for (int i = 0; i < n_; ++i) {  // L z = b
      const int fi = first_[i];
      x[i] = rhs[i] - Dot(L(i, fi), x + fi, i - fi);
    }
    for (int i = 0; i < n_; ++i) x[i] *= inverse_pivots_[i];  // D w = z
    for (int i = n_ - 1; i >= 0; --i) {                       // L^T x = w
      const int fi = first_[i];
      const double* li = L(i, fi);
      const double xi = x[i];
      for (int k = 0; k < i - fi; ++k) x[fi + k] -= li[k] * xi;
    }
    return AllFinite(x, n_);
  }

  double factor_nonzeros() const override { return static_cast<double>(row_start_[n_] + n_); }

 private:
  // Entry (i, k) of L, k in [stored_first_[i], i): row i is contiguous from there.
  const double* L(int i, int k) const {
    return envelope_.data() + row_start_[i] + (k - stored_first_[i]);
  }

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

std::unique_ptr<LinearSolver> MakeLinearSolver(LinearSolverType type, bool use_cholmod_amd) {
  switch (type) {
    case LinearSolverType::kEigenSimplicialLdlt:
      return std::make_unique<EigenLdltSolver>();
    case LinearSolverType::kCholmodSimplicial:
      return std::make_unique<CholmodSolver>(false, use_cholmod_amd);
    case LinearSolverType::kCholmodSupernodal:
      return std::make_unique<CholmodSolver>(true, use_cholmod_amd);
    case LinearSolverType::kEnvelopeLdlt:
      return std::make_unique<EnvelopeLdltSolver>();
  }
  return nullptr;
}

}  // namespace coopnav::planner
