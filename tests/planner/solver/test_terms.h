// Small hand-made terms for the solver tests (not planner terms: those live in planner/terms).
#pragma once

#include <atomic>
#include <cmath>
#include <vector>

#include "common/time.h"
#include "planner/solver/term.h"

namespace coopnav::planner::testing {

// Rosenbrock as least squares over two scalar blocks a, b:
//   r = [1 - a, 10 (b - a^2)], minimum 0 at a = b = 1.
class RosenbrockTerm final : public SizedTerm<2, kTimeBlockSize, kTimeBlockSize> {
 public:
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    const double a = p[0][0];
    const double b = p[1][0];
    r[0] = 1.0 - a;
    r[1] = 10.0 * (b - a * a);
    if (j != nullptr) {
      if (j[0] != nullptr) {
        j[0][0] = -1.0;
        j[0][1] = -20.0 * a;
      }
      if (j[1] != nullptr) {
        j[1][0] = 0.0;
        j[1][1] = 10.0;
      }
    }
    return true;
  }
  const char* name() const override { return "rosenbrock"; }
};

// A pose prior r = pose - target, with the heading difference wrapped to (-pi, pi].
class PosePriorTerm final : public SizedTerm<3, kPoseBlockSize> {
 public:
  PosePriorTerm(double x, double y, double theta) : target_{x, y, theta} {}
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    r[0] = p[0][0] - target_[0];
    r[1] = p[0][1] - target_[1];
    r[2] = std::remainder(p[0][2] - target_[2], 2.0 * M_PI);
    if (j != nullptr && j[0] != nullptr) {
      for (int k = 0; k < 9; ++k) j[0][k] = (k % 4 == 0) ? 1.0 : 0.0;
    }
    return true;
  }
  const char* name() const override { return "pose_prior"; }

 private:
  double target_[3];
};

// A relative-position term between two poses: r = (p1.xy - p0.xy) - d, theta1 - theta0 - dth.
class PoseBetweenTerm final : public SizedTerm<3, kPoseBlockSize, kPoseBlockSize> {
 public:
  PoseBetweenTerm(double dx, double dy, double dtheta) : d_{dx, dy, dtheta} {}
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    for (int k = 0; k < 3; ++k) r[k] = p[1][k] - p[0][k] - d_[k];
    r[2] = std::remainder(r[2], 2.0 * M_PI);
    if (j != nullptr) {
      for (int b = 0; b < 2; ++b) {
        if (j[b] == nullptr) continue;
        for (int k = 0; k < 9; ++k) j[b][k] = (k % 4 == 0) ? (b == 0 ? -1.0 : 1.0) : 0.0;
      }
    }
    return true;
  }
  const char* name() const override { return "pose_between"; }

 private:
  double d_[3];
};

// A general linear term r = sum_b A_b x_b - c over any blocks (dynamic sizes), for linear
// least squares with a known solution. A_b is row-major residual_dim x block size.
class LinearTerm final : public Term {
 public:
  LinearTerm(std::vector<int> sizes, std::vector<std::vector<double>> a, std::vector<double> c)
      : sizes_(std::move(sizes)), a_(std::move(a)), c_(std::move(c)) {}
  int residual_dim() const override { return static_cast<int>(c_.size()); }
  int num_blocks() const override { return static_cast<int>(sizes_.size()); }
  const int* block_sizes() const override { return sizes_.data(); }
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    const int nr = residual_dim();
    for (int k = 0; k < nr; ++k) r[k] = -c_[k];
    for (size_t b = 0; b < sizes_.size(); ++b) {
      for (int k = 0; k < nr; ++k) {
        for (int c = 0; c < sizes_[b]; ++c) r[k] += a_[b][k * sizes_[b] + c] * p[b][c];
      }
      if (j != nullptr && j[b] != nullptr) {
        for (int k = 0; k < nr * sizes_[b]; ++k) j[b][k] = a_[b][k];
      }
    }
    return true;
  }
  const char* name() const override { return "linear"; }

 private:
  std::vector<int> sizes_;
  std::vector<std::vector<double>> a_;
  std::vector<double> c_;
};

// Scalar difference r = b - a - d (a 1-D chain link), optionally failing to evaluate (returns
// false) or returning NaN to exercise the failure paths.
class ChainLinkTerm final : public SizedTerm<1, kTimeBlockSize, kTimeBlockSize> {
 public:
  explicit ChainLinkTerm(double d) : d_(d) {}
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    r[0] = p[1][0] - p[0][0] - d_;
    if (j != nullptr) {
      if (j[0] != nullptr) j[0][0] = -1.0;
      if (j[1] != nullptr) j[1][0] = 1.0;
    }
    return true;
  }
  const char* name() const override { return "chain_link"; }

 private:
  double d_;
};

// Scalar prior r = s * (x - target).
class ScalarPriorTerm final : public SizedTerm<1, kTimeBlockSize> {
 public:
  ScalarPriorTerm(double target, double scale = 1.0) : target_(target), scale_(scale) {}
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    r[0] = scale_ * (p[0][0] - target_);
    if (j != nullptr && j[0] != nullptr) j[0][0] = scale_;
    return true;
  }
  const char* name() const override { return "scalar_prior"; }

 private:
  double target_;
  double scale_;
};

// Residual that cannot be evaluated for x < limit, and is NaN when poisoned.
class FragileTerm final : public SizedTerm<1, kTimeBlockSize> {
 public:
  explicit FragileTerm(double limit) : limit_(limit) {}
  void set_poisoned(bool poisoned) { poisoned_ = poisoned; }
  bool Evaluate(const double* const* p, double* r, double** j) const override {
    if (p[0][0] < limit_) return false;
    r[0] = poisoned_ ? std::nan("") : 1.0 / p[0][0];
    if (j != nullptr && j[0] != nullptr) j[0][0] = -1.0 / (p[0][0] * p[0][0]);
    return true;
  }
  const char* name() const override { return "fragile"; }

 private:
  double limit_;
  bool poisoned_ = false;
};

// Clock that advances by a fixed amount on every read (deterministic timeouts).
class SteppingClock final : public Clock {
 public:
  explicit SteppingClock(Duration step) : step_(step) {}
  Time Now() const override { return Time{now_ns_.fetch_add(step_.ns) + step_.ns}; }
  int reads() const { return static_cast<int>(now_ns_.load() / step_.ns); }

 private:
  Duration step_;
  mutable std::atomic<int64_t> now_ns_{0};
};

}  // namespace coopnav::planner::testing
