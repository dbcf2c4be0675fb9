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

// LDL^T with row i of L stored densely from its first structural non-zero first(i) (the
// smallest row index in column i of the upper triangle) to i - 1: the envelope, which contains
// all fill. Row i: y_j = A_ij - sum_k y_k L_jk for j = first(i) .. i - 1 (y_j = L_ij D_j), then
// L_ij = y_j / D_j and D_i = A_ii - sum_j y_j L_ij. Every sum runs over contiguous memory.
class EnvelopeLdltSolver final : public LinearSolver {
 public:
  bool Analyze(const SymmetricPattern& pattern) override {
    n_ = pattern.n;
    col_ptr_ = pattern.col_ptr;
    row_idx_ = pattern.row_idx;
    first_.assign(static_cast<size_t>(n_), 0);
    row_start_.assign(static_cast<size_t>(n_) + 1, 0);
    for (int i = 0; i < n_; ++i) {
      // Rows ascend within a column and the diagonal is last: the first entry is the smallest.
      first_[i] = pattern.row_idx[pattern.col_ptr[i]];
      row_start_[i + 1] = row_start_[i] + (i - first_[i]);
    }
    envelope_.assign(static_cast<size_t>(row_start_[n_]), 0.0);
    pivots_.assign(static_cast<size_t>(n_), 0.0);
    return true;
  }

  bool Factorize(const double* values, double shift) override {
    for (int i = 0; i < n_; ++i) {
      const int fi = first_[i];
      double* y = envelope_.data() + row_start_[i];
      std::fill(y, y + (i - fi), 0.0);
      const int diagonal = col_ptr_[i + 1] - 1;
      for (int k = col_ptr_[i]; k < diagonal; ++k) y[row_idx_[k] - fi] = values[k];
      for (int j = fi; j < i; ++j) {
        const int k0 = std::max(fi, first_[j]);
        const double* lj = envelope_.data() + row_start_[j];
        y[j - fi] -= Dot(y + (k0 - fi), lj + (k0 - first_[j]), j - k0);
      }
      double d = values[diagonal] + shift;
      for (int j = fi; j < i; ++j) {
        const double l = y[j - fi] / pivots_[j];
        d -= l * y[j - fi];
        y[j - fi] = l;
      }
      if (!(d > 0.0) || !std::isfinite(d)) return false;
      pivots_[i] = d;
    }
    return true;
  }

  bool Solve(const double* rhs, double* x) override {
    for (int i = 0; i < n_; ++i) {  // L z = b
      const int fi = first_[i];
      x[i] = rhs[i] - Dot(envelope_.data() + row_start_[i], x + fi, i - fi);
    }
    for (int i = 0; i < n_; ++i) x[i] /= pivots_[i];  // D w = z
    for (int i = n_ - 1; i >= 0; --i) {               // L^T x = w
      const int fi = first_[i];
      const double* li = envelope_.data() + row_start_[i];
      const double xi = x[i];
      for (int k = 0; k < i - fi; ++k) x[fi + k] -= li[k] * xi;
    }
    return AllFinite(x, n_);
  }

  double factor_nonzeros() const override { return static_cast<double>(row_start_[n_] + n_); }

 private:
  int n_ = 0;
  const int* col_ptr_ = nullptr;
  const int* row_idx_ = nullptr;
  std::vector<int> first_;
  std::vector<int> row_start_;
  std::vector<double> envelope_;
  std::vector<double> pivots_;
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
