#include "planner/solver/problem.h"

#include <cassert>
#include <cmath>

namespace coopnav::planner {

Problem::BlockId Problem::AddPoseBlock(double* values, BlockKey key) {
  assert(values != nullptr);
  blocks_.push_back(
      Block{values, kPoseBlockSize, false, key, -std::numeric_limits<double>::infinity()});
  ++structure_version_;
  return static_cast<BlockId>(blocks_.size() - 1);
}

Problem::BlockId Problem::AddTimeBlock(double* values, BlockKey key, double min_value) {
  assert(values != nullptr);
  blocks_.push_back(Block{values, kTimeBlockSize, false, key, min_value});
  ++structure_version_;
  return static_cast<BlockId>(blocks_.size() - 1);
}

void Problem::SetFixed(BlockId block, bool fixed) {
  assert(block >= 0 && block < num_blocks());
  if (blocks_[block].fixed != fixed) {
    blocks_[block].fixed = fixed;
    ++structure_version_;
  }
}

Problem::TermId Problem::AddTerm(const Term* term, double weight, std::span<const BlockId> blocks,
                                 Curvature curvature) {
  assert(term != nullptr);
  assert(weight >= 0.0 && std::isfinite(weight));
  assert(static_cast<int>(blocks.size()) == term->num_blocks());
  assert(term->num_blocks() <= kMaxBlocksPerTerm);
  for (size_t i = 0; i < blocks.size(); ++i) {
    assert(blocks[i] >= 0 && blocks[i] < num_blocks());
    assert(blocks_[blocks[i]].size == term->block_sizes()[i]);
    for (size_t j = 0; j < i; ++j) assert(blocks[i] != blocks[j]);  // a block appears once
  }
  const int first = static_cast<int>(term_blocks_.size());
  term_blocks_.insert(term_blocks_.end(), blocks.begin(), blocks.end());
  terms_.push_back(TermEntry{term, weight, first, static_cast<int>(blocks.size()), curvature});
  if (term->residual_dim() > max_residual_dim_) {
    max_residual_dim_ = term->residual_dim();
    residual_scratch_.resize(max_residual_dim_);
  }
  ++structure_version_;
  return static_cast<TermId>(terms_.size() - 1);
}

void Problem::SetWeight(TermId term, double weight) {
  assert(term >= 0 && term < num_terms());
  assert(weight >= 0.0 && std::isfinite(weight));
  terms_[term].weight = weight;
}

void Problem::Clear() {
  blocks_.clear();
  terms_.clear();
  term_blocks_.clear();
  ++structure_version_;
}

double Problem::TermCost(TermId t) const {
  const TermEntry& entry = terms_[t];
  if (entry.weight == 0.0) return 0.0;  // disabled: not evaluated (as in the assembly)
  const double* params[kMaxBlocksPerTerm];
  const BlockId* ids = term_blocks_.data() + entry.first_block;
  for (int i = 0; i < entry.num_blocks; ++i) params[i] = blocks_[ids[i]].values;
  double* r = residual_scratch_.data();
  if (!entry.term->Evaluate(params, r, nullptr)) return std::nan("");
  double sq = 0.0;
  for (int i = 0; i < entry.term->residual_dim(); ++i) sq += r[i] * r[i];
  return entry.weight * sq;
}

bool Problem::EvaluateCost(double* cost) const {
  double total = 0.0;
  for (TermId t = 0; t < num_terms(); ++t) {
    const double c = TermCost(t);
    if (!std::isfinite(c)) return false;
    total += c;
  }
  *cost = total;
  return true;
}

}  // namespace coopnav::planner
