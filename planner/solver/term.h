// The interface between the optimiser and its cost terms.
//
// A term reads a fixed list of variable blocks (robot or human poses: 3 doubles x, y, theta;
// time intervals: 1 double dt) and produces a residual vector r. The optimiser minimises
//   sum over terms of  || sqrt(weight) * r ||^2
// so a term's contribution to the cost is weight * e^2, as in the paper (eq. 1). Terms return
// the *unweighted* residual; the graph applies sqrt(weight) when it assembles the system.
//
// Every term supplies its analytic Jacobian (the reference implementations use numeric ones;
// we do not). The calling convention is deliberately the same as ceres::CostFunction so the
// benchmark can hand exactly the same terms to Ceres as an independent reference solver:
//   parameters[i]  points at block i's values (block_sizes()[i] doubles),
//   residuals      has residual_dim() doubles,
//   jacobians      is null (no Jacobian wanted) or has one entry per block; entry i is null when
//                  block i is fixed, otherwise a row-major residual_dim() x block_sizes()[i]
//                  matrix d r / d block_i.
// Evaluate must not allocate, lock, log or throw: it runs in the real-time planning cycle.
// Terms hold their per-cycle data (an obstacle point, a via-point, a measured start velocity)
// as members updated by setters between cycles, so term objects are created once and reused.
#pragma once

#include <array>
#include <cstddef>

namespace coopnav::planner {

// Sizes of the two kinds of variable block.
inline constexpr int kPoseBlockSize = 3;  // x [m], y [m], theta [rad] in the map frame
inline constexpr int kTimeBlockSize = 1;  // dt [s] between two successive poses

class Term {
 public:
  virtual ~Term() = default;

  virtual int residual_dim() const = 0;
  virtual int num_blocks() const = 0;
  virtual const int* block_sizes() const = 0;

  // Returns false if the residual cannot be evaluated at these values (the solver then rejects
  // the step). Must be finite whenever it returns true.
  virtual bool Evaluate(const double* const* parameters, double* residuals,
                        double** jacobians) const = 0;

  // Short stable name for per-term cost reporting ("velocity", "human_robot_safety", ...).
  virtual const char* name() const = 0;
};

// Convenience base for terms whose sizes are known at compile time, like ceres's
// SizedCostFunction: SizedTerm<2, 3, 3, 1> has a 2-dimensional residual over two pose blocks
// and one time block.
template <int kResidualDim, int... kBlockSizes>
class SizedTerm : public Term {
 public:
  static constexpr int kNumResiduals = kResidualDim;
  static constexpr int kNumBlocks = sizeof...(kBlockSizes);
  static constexpr std::array<int, sizeof...(kBlockSizes)> kSizes{kBlockSizes...};

  int residual_dim() const final { return kResidualDim; }
  int num_blocks() const final { return kNumBlocks; }
  const int* block_sizes() const final { return kSizes.data(); }
};

}  // namespace coopnav::planner
