// The sparse problem graph: variable blocks (robot and human poses, time intervals) and the
// weighted terms that connect them.
//
// The graph does not own the variables' memory: a block is a pointer into the caller's storage
// (a band's pose array), so the optimiser updates the bands in place and the caller reads the
// result without copying. Terms are not owned either; they are created once and reused.
//
// Structure versus values: adding blocks or terms, and fixing or freeing a block, change the
// *structure* (the sparsity pattern of the normal equations) and bump structure_version(); the
// solver then recomputes the pattern and the symbolic factorisation. Changing a term's weight
// or the variables' values does not.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "planner/solver/term.h"

namespace coopnav::planner {

// Where a block sits in the problem, used only to order the variables (agent-major or
// time-major). agent: 0 robot, 1.. humans; a block shared by all agents (a shared time
// interval) may use any agent id (conventionally -1). time: the index on the time grid.
struct BlockKey {
  int agent = 0;
  int time = 0;
};

class Problem {
 public:
  using BlockId = int;
  using TermId = int;

  // Longest block list a term may have (the social terms use 6 blocks).
  static constexpr int kMaxBlocksPerTerm = 12;

  // A pose block (x [m], y [m], theta [rad]); theta is normalised to (-pi, pi] after every
  // accepted step. values must stay valid while the block is in the problem.
  BlockId AddPoseBlock(double* values, BlockKey key);
  // A time-interval block dt [s]. A step never takes it below min_value (projected step):
  // durations must stay positive for the velocity terms, which divide by them.
  BlockId AddTimeBlock(double* values, BlockKey key,
                       double min_value = -std::numeric_limits<double>::infinity());

  // A fixed block is read by its terms but never moved (the measured start poses).
  void SetFixed(BlockId block, bool fixed);
  bool IsFixed(BlockId block) const { return blocks_[block].fixed; }

  // How a term's curvature enters the Gauss-Newton matrix H = sum J^T W J.
  enum class Curvature : uint8_t {
    kFull = 0,
    // Only the blocks J_a^T W J_b of blocks a, b of the same agent (BlockKey::agent): the
    // cross-agent blocks are left out of H, so the term couples no two agents in the linear
    // system (its pattern and its fill). The gradient and the cost stay exact, so the
    // optimiser's fixed points do not change; the model is a block-diagonal (Jacobi)
    // approximation of the term's curvature. For a term J = [A B] over two agents,
    // 2 diag(A^T A, B^T B) - J^T J = [A -B]^T [A -B] >= 0: the kept part is at least half the
    // true curvature in every direction, so a step is at most twice as long as the exact
    // model's along the coupled direction, and the gain-ratio test (against the same H)
    // handles the rest. What it is for: the human-human terms, the only terms coupling two
    // human bands, which make the factor cubic in the number of people (planner_solver.md).
    kWithinAgent = 1,
    // kWithinAgent where the variable order keeps the agents apart (people-first, and the
    // fill-reducing block orders), where leaving the cross-agent blocks out is what makes the
    // factor small; kFull on the time- and agent-major orders, whose envelope holds those
    // blocks anyway (the approximation would buy nothing there).
    kWithinAgentWhenSeparated = 2,
  };
  // Adds weight * ||term(blocks)||^2 to the cost. The blocks' sizes must match the term's.
  TermId AddTerm(const Term* term, double weight, std::span<const BlockId> blocks,
                 Curvature curvature = Curvature::kFull);
  TermId AddTerm(const Term* term, double weight, std::initializer_list<BlockId> blocks,
                 Curvature curvature = Curvature::kFull) {
    return AddTerm(term, weight, std::span<const BlockId>(blocks.begin(), blocks.size()),
                   curvature);
  }
  // Changes a weight without changing the structure. weight >= 0; 0 disables the term's cost
  // but keeps its place in the pattern (cheap to re-enable).
  void SetWeight(TermId term, double weight);
  double weight(TermId term) const { return terms_[term].weight; }

  // Rebinds a block to other storage of the same size (not a structure change).
  void SetBlockValues(BlockId block, double* values) { blocks_[block].values = values; }

  // Removes every block and term; keeps the capacity of the internal arrays so a rebuild of a
  // problem of similar size does not allocate.
  void Clear();

  // Weighted cost sum_t w_t ||r_t||^2 at the current values; false if a term cannot be
  // evaluated. Allocation free.
  bool EvaluateCost(double* cost) const;
  // Weighted cost of one term at the current values (NaN if it cannot be evaluated).
  double TermCost(TermId term) const;

  int num_blocks() const { return static_cast<int>(blocks_.size()); }
  int num_terms() const { return static_cast<int>(terms_.size()); }
  uint64_t structure_version() const { return structure_version_; }

  struct Block {
    double* values = nullptr;
    int size = 0;
    bool fixed = false;
    BlockKey key;
    double min_value = -std::numeric_limits<double>::infinity();  // time blocks only
  };
  struct TermEntry {
    const Term* term = nullptr;
    double weight = 1.0;
    int first_block = 0;  // index into term_blocks()
    int num_blocks = 0;
    Curvature curvature = Curvature::kFull;
  };
  const Block& block(BlockId b) const { return blocks_[b]; }
  const TermEntry& term(TermId t) const { return terms_[t]; }
  std::span<const BlockId> term_blocks(TermId t) const {
    return {term_blocks_.data() + terms_[t].first_block, static_cast<size_t>(terms_[t].num_blocks)};
  }
  int max_residual_dim() const { return max_residual_dim_; }

 private:
  std::vector<Block> blocks_;
  std::vector<TermEntry> terms_;
  std::vector<BlockId> term_blocks_;
  int max_residual_dim_ = 0;
  // Residual scratch for the cost evaluations (sized when terms are added, so evaluating does
  // not allocate). A Problem is used by one thread at a time.
  mutable std::vector<double> residual_scratch_;
  uint64_t structure_version_ = 1;
};

}  // namespace coopnav::planner
