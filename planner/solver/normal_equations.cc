#include "planner/solver/normal_equations.h"

#include <amd.h>
#include <camd.h>
#include <cholmod.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace coopnav::planner {

const char* ToString(VariableOrdering ordering) {
  switch (ordering) {
    case VariableOrdering::kAgentMajor:
      return "agent_major";
    case VariableOrdering::kTimeMajor:
      return "time_major";
    case VariableOrdering::kAmd:
      return "amd";
    case VariableOrdering::kMetis:
      return "metis";
    case VariableOrdering::kNestedDissection:
      return "nested_dissection";
    case VariableOrdering::kAmdIntervalsLast:
      return "amd_intervals_last";
    case VariableOrdering::kPeopleFirst:
      return "people_first";
    case VariableOrdering::kAuto:
      return "auto";
  }
  return "unknown";
}

namespace {

// Whether the order keeps the agents apart, so that kWithinAgentWhenSeparated terms leave
// their cross-agent blocks out (Problem::Curvature).
bool SeparatesAgents(VariableOrdering ordering) {
  return ordering != VariableOrdering::kTimeMajor && ordering != VariableOrdering::kAgentMajor;
}

// Whether term t's curvature couples its blocks i and j in H on this (resolved) order.
bool Couples(const Problem& problem, Problem::TermId t, Problem::BlockId i, Problem::BlockId j,
             VariableOrdering ordering) {
  const Problem::Curvature curvature = problem.term(t).curvature;
  if (curvature == Problem::Curvature::kFull ||
      (curvature == Problem::Curvature::kWithinAgentWhenSeparated && !SeparatesAgents(ordering))) {
    return true;
  }
  return problem.block(i).key.agent == problem.block(j).key.agent;
}

// Calls fn(pi, pj) for every ordered pair of distinct free blocks that share a term and whose
// curvature couples them on `ordering` (Couples), pi and pj their positions (position[block]
// < 0: fixed).
template <typename Fn>
void ForEachCoupledPair(const Problem& problem, const std::vector<int>& position,
                        VariableOrdering ordering, Fn&& fn) {
  for (Problem::TermId t = 0; t < problem.num_terms(); ++t) {
    const auto ids = problem.term_blocks(t);
    for (size_t i = 0; i < ids.size(); ++i) {
      const int pi = position[ids[i]];
      if (pi < 0) continue;
      for (size_t j = 0; j < ids.size(); ++j) {
        const int pj = position[ids[j]];
        if (pj < 0 || pi == pj || !Couples(problem, t, ids[i], ids[j], ordering)) continue;
        fn(pi, pj);
      }
    }
  }
}

// Free blocks in agent-major, time-major or people-first order; agent-major is also the input
// order for AMD (its tie-breaking follows the input order, so a deterministic, structured start
// gives reproducible fill).
std::vector<int> SortedFreeBlocks(const Problem& problem, VariableOrdering ordering) {
  std::vector<int> free_blocks;
  for (int b = 0; b < problem.num_blocks(); ++b) {
    if (!problem.block(b).fixed) free_blocks.push_back(b);
  }
  const bool time_major = ordering == VariableOrdering::kTimeMajor;
  const bool people_first = ordering == VariableOrdering::kPeopleFirst;
  std::stable_sort(free_blocks.begin(), free_blocks.end(), [&](int a, int b) {
    const BlockKey& ka = problem.block(a).key;
    const BlockKey& kb = problem.block(b).key;
    if (people_first) {
      // Every human band (agent >= 1) in agent-major order, then the robot's poses (agent 0)
      // and the shared intervals (agent < 0) interleaved in time. The robot's band and the
      // intervals are what every band is coupled to; eliminated last they are the arrowhead's
      // one dense corner, and each human band adds fill only there.
      const bool human_a = ka.agent >= 1;
      const bool human_b = kb.agent >= 1;
      if (human_a != human_b) return human_a;
      if (human_a) {
        if (ka.agent != kb.agent) return ka.agent < kb.agent;
        return ka.time < kb.time;
      }
      if (ka.time != kb.time) return ka.time < kb.time;
      return ka.agent > kb.agent;  // the robot's pose before the interval that starts there
    }
    if (time_major) {
      if (ka.time != kb.time) return ka.time < kb.time;
      // A shared block (agent < 0: the interval dt_t) after the poses at t_t. The interval
      // couples the poses at t_(t-1) .. t_(t+2) and a pose at t_t the intervals from t_(t-2):
      // with dt_t first in its slice every pose row's envelope reached back to the start of
      // slice t - 2 (2.5 slices wide on average), with dt_t last it reaches back to the same
      // agent's pose at t_(t-2) (2 slices): -20 % envelope, -35 % factorisation work.
      const bool shared_a = ka.agent < 0;
      const bool shared_b = kb.agent < 0;
      if (shared_a != shared_b) return shared_b;
      return ka.agent < kb.agent;
    }
    if (ka.agent != kb.agent) return ka.agent < kb.agent;
    return ka.time < kb.time;
  });
  return free_blocks;
}

// Multiply-adds of the envelope LDL^T (linear_solver.cc) on the free blocks in this order:
// sum over rows i and envelope columns j of the dot product's length j - max(first_i, first_j),
// with first_x the offset of the earliest block coupled to x's block (the envelope solver's
// first(i) is the same, as a block's own diagonal block is dense). Per row and envelope block
// the sum is an arithmetic series, so the estimate costs a pass over the block envelope.
double EnvelopeWork(const Problem& problem, const std::vector<int>& order,
                    VariableOrdering ordering) {
  const int nb = static_cast<int>(order.size());
  std::vector<int> position(static_cast<size_t>(problem.num_blocks()), -1);
  for (int p = 0; p < nb; ++p) position[order[p]] = p;
  std::vector<int> first(static_cast<size_t>(nb));  // earliest coupled block position
  std::iota(first.begin(), first.end(), 0);
  ForEachCoupledPair(problem, position, ordering,
                     [&](int pi, int pj) { first[pi] = std::min(first[pi], pj); });
  std::vector<double> offset(static_cast<size_t>(nb) + 1, 0.0);
  for (int p = 0; p < nb; ++p) offset[p + 1] = offset[p] + problem.block(order[p]).size;
  double work = 0.0;
  for (int p = 0; p < nb; ++p) {
    const double f = offset[first[p]];
    for (int k = 0; k < problem.block(order[p]).size; ++k) {
      const double i = offset[p] + k;  // the row
      for (int q = first[p]; q <= p; ++q) {
        const double a = offset[q];
        const double b = std::min(offset[q + 1], i);
        if (b <= a) continue;
        const double g = std::max(f, offset[first[q]]);
        work += (b - a) * (a + b - 1.0) / 2.0 - (b - a) * g;
      }
    }
  }
  return work;
}

// A fill-reducing ordering of the block graph (AMD, CAMD, METIS or CHOLMOD's nested
// dissection). Returns the blocks in elimination order; falls back to the input order if the
// ordering fails (it only fails on invalid input or when out of memory, both bugs here).
std::vector<int> BlockGraphOrder(const Problem& problem, const std::vector<int>& blocks,
                                 const std::vector<int>& position_of_block,
                                 VariableOrdering ordering) {
  const int nb = static_cast<int>(blocks.size());
  std::vector<std::vector<int>> adjacency(nb);
  ForEachCoupledPair(problem, position_of_block, ordering,
                     [&](int pi, int pj) { adjacency[pi].push_back(pj); });
  std::vector<int> ap(nb + 1, 0);
  std::vector<int> ai;
  for (int p = 0; p < nb; ++p) {
    auto& adj = adjacency[p];
    std::sort(adj.begin(), adj.end());
    adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
    ai.insert(ai.end(), adj.begin(), adj.end());
    ap[p + 1] = static_cast<int>(ai.size());
  }
  std::vector<int> perm(nb);
  if (ai.empty()) ai.push_back(0);  // the orderings want a valid pointer
  bool ok = false;
  if (ordering == VariableOrdering::kAmd) {
    const int status = amd_order(nb, ap.data(), ai.data(), perm.data(), nullptr, nullptr);
    ok = status == AMD_OK || status == AMD_OK_BUT_JUMBLED;
  } else if (ordering == VariableOrdering::kAmdIntervalsLast) {
    std::vector<int> constraint(nb, 0);
    for (int p = 0; p < nb; ++p) {
      if (problem.block(blocks[p]).size == kTimeBlockSize) constraint[p] = 1;
    }
    const int status =
        camd_order(nb, ap.data(), ai.data(), perm.data(), nullptr, nullptr, constraint.data());
    ok = status == CAMD_OK || status == CAMD_OK_BUT_JUMBLED;
  } else if (nb > 0) {
    // Both triangles are given; with stype = 1 CHOLMOD reads the upper one as the symmetric
    // graph (METIS wants the graph, not A A^T).
    cholmod_common common;
    cholmod_start(&common);
    common.print = 0;
    common.error_handler = nullptr;
    cholmod_sparse a{};
    a.nrow = static_cast<size_t>(nb);
    a.ncol = static_cast<size_t>(nb);
    a.nzmax = static_cast<size_t>(ap[nb]);
    a.p = ap.data();
    a.i = ai.data();
    a.stype = 1;
    a.itype = CHOLMOD_INT;
    a.xtype = CHOLMOD_PATTERN;
    a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1;
    a.packed = 1;
    if (ordering == VariableOrdering::kMetis) {
      ok = cholmod_metis(&a, nullptr, 0, 1, perm.data(), &common) != 0;
    } else {
      std::vector<int> cparent(nb);
      std::vector<int> cmember(nb);
      ok = cholmod_nested_dissection(&a, nullptr, 0, perm.data(), cparent.data(), cmember.data(),
                                     &common) >= 0;
    }
    ok = ok && common.status == CHOLMOD_OK;
    cholmod_finish(&common);
  }
  if (!ok) return blocks;
  std::vector<int> ordered(nb);
  for (int k = 0; k < nb; ++k) ordered[k] = blocks[perm[k]];
  return ordered;
}

}  // namespace

void NormalEquations::Build(const Problem& problem, VariableOrdering ordering) {
  const int num_blocks = problem.num_blocks();
  VariableOrdering resolved = ordering;
  time_major_work_ = 0.0;
  people_first_work_ = 0.0;
  std::vector<int> order;
  if (ordering == VariableOrdering::kAuto) {
    std::vector<int> time_major = SortedFreeBlocks(problem, VariableOrdering::kTimeMajor);
    std::vector<int> people_first = SortedFreeBlocks(problem, VariableOrdering::kPeopleFirst);
    time_major_work_ = EnvelopeWork(problem, time_major, VariableOrdering::kTimeMajor);
    people_first_work_ = EnvelopeWork(problem, people_first, VariableOrdering::kPeopleFirst);
    const bool take_people_first = people_first_work_ < time_major_work_;
    resolved = take_people_first ? VariableOrdering::kPeopleFirst : VariableOrdering::kTimeMajor;
    order = std::move(take_people_first ? people_first : time_major);
  } else {
    order = SortedFreeBlocks(problem, resolved);
  }
  resolved_ordering_ = resolved;
  std::vector<int>& position = position_;
  position.assign(num_blocks, -1);
  for (size_t p = 0; p < order.size(); ++p) position[order[p]] = static_cast<int>(p);
  if (resolved != VariableOrdering::kAgentMajor && resolved != VariableOrdering::kTimeMajor &&
      resolved != VariableOrdering::kPeopleFirst) {
    order = BlockGraphOrder(problem, order, position, resolved);
    for (size_t p = 0; p < order.size(); ++p) position[order[p]] = static_cast<int>(p);
  }
  const int nfree = static_cast<int>(order.size());

  block_offset_.assign(num_blocks, -1);
  std::vector<int>& offset_at = offset_at_;
  offset_at.assign(nfree + 1, 0);
  for (int p = 0; p < nfree; ++p) {
    block_offset_[order[p]] = offset_at[p];
    offset_at[p + 1] = offset_at[p] + problem.block(order[p]).size;
  }
  n_ = offset_at[nfree];

  // Row blocks of every column block (earlier-or-equal positions sharing a term), in one flat
  // array: count, place, then sort and deduplicate each column's segment in place.
  // Calls fn(row position, column position) for every pair of free blocks sharing a term, the
  // row block earlier in the order.
  auto for_each_coupling = [&](auto&& fn) {
    ForEachCoupledPair(problem, position, resolved, [&](int pi, int pj) {
      if (pi < pj) fn(pi, pj);
    });
  };
  rows_start_.assign(nfree + 1, 0);
  for (int p = 0; p < nfree; ++p) rows_start_[p + 1] = 1;  // the diagonal block
  for_each_coupling([&](int /*pi*/, int pj) { ++rows_start_[pj + 1]; });
  for (int p = 0; p < nfree; ++p) rows_start_[p + 1] += rows_start_[p];
  rows_.assign(rows_start_[nfree], 0);
  fill_.assign(rows_start_.begin(), rows_start_.end() - 1);
  for (int p = 0; p < nfree; ++p) rows_[fill_[p]++] = p;
  for_each_coupling([&](int pi, int pj) { rows_[fill_[pj]++] = pi; });
  // Compact: column p's unique sorted rows move to [rows_start_[p], new end).
  int write = 0;
  for (int p = 0; p < nfree; ++p) {
    const auto first = rows_.begin() + rows_start_[p];
    const auto last = rows_.begin() + rows_start_[p + 1];
    std::sort(first, last);
    const auto end = std::unique(first, last);
    rows_start_[p] = write;
    for (auto it = first; it != end; ++it) rows_[write++] = *it;
  }
  rows_start_[nfree] = write;
  rows_.resize(write);
  // prefix_[k]: offset of row block rows_[k] inside each column of its column block.
  prefix_.assign(write, 0);
  for (int p = 0; p < nfree; ++p) {
    int prefix = 0;
    for (int k = rows_start_[p]; k < rows_start_[p + 1]; ++k) {
      prefix_[k] = prefix;
      prefix += problem.block(order[rows_[k]]).size;
    }
  }

  col_ptr_.assign(n_ + 1, 0);
  row_idx_.clear();
  for (int p = 0; p < nfree; ++p) {
    const int size = problem.block(order[p]).size;
    for (int c = 0; c < size; ++c) {
      const int column = offset_at[p] + c;
      for (int k = rows_start_[p]; k < rows_start_[p + 1]; ++k) {
        const int a = rows_[k];
        const int row_size = (a == p) ? c + 1 : problem.block(order[a]).size;
        for (int r = 0; r < row_size; ++r) row_idx_.push_back(offset_at[a] + r);
      }
      col_ptr_[column + 1] = static_cast<int>(row_idx_.size());
    }
  }
  for (int set = 0; set < 2; ++set) {
    values_[set].assign(row_idx_.size(), 0.0);
    gradient_[set].assign(n_, 0.0);
  }
  current_ = 0;

  term_layout_.assign(problem.num_terms(), TermLayout{});
  pairs_.clear();
  int max_jacobian = 0;
  for (Problem::TermId t = 0; t < problem.num_terms(); ++t) {
    const auto ids = problem.term_blocks(t);
    TermLayout& layout = term_layout_[t];
    layout.first_pair = static_cast<int>(pairs_.size());
    int free_size = 0;
    for (size_t i = 0; i < ids.size(); ++i) {
      const int pi = position[ids[i]];
      if (pi < 0) continue;
      free_size += problem.block(ids[i]).size;
      for (size_t j = 0; j < ids.size(); ++j) {
        const int pj = position[ids[j]];
        if (pj < 0 || pi > pj) continue;  // (row, column) with row position <= column position
        if (!Couples(problem, t, ids[i], ids[j], resolved)) continue;  // left out of H
        const auto first = rows_.begin() + rows_start_[pj];
        const auto last = rows_.begin() + rows_start_[pj + 1];
        const auto it = std::lower_bound(first, last, pi);
        assert(it != last && *it == pi);
        pairs_.push_back(PairEntry{static_cast<int>(i), static_cast<int>(j),
                                   prefix_[static_cast<size_t>(it - rows_.begin())]});
      }
    }
    layout.num_pairs = static_cast<int>(pairs_.size()) - layout.first_pair;
    layout.jacobian_size = free_size * problem.term(t).term->residual_dim();
    max_jacobian = std::max(max_jacobian, layout.jacobian_size);
  }
  jacobian_scratch_.assign(std::max(max_jacobian, 1), 0.0);
  residual_scratch_.assign(std::max(problem.max_residual_dim(), 1), 0.0);
  built_version_ = problem.structure_version();
  ordering_ = ordering;
}

bool NormalEquations::Assemble(const Problem& problem, double* cost) {
  return AssembleInto(problem, current_, cost);
}

bool NormalEquations::AssembleCandidate(const Problem& problem, double* cost) {
  return AssembleInto(problem, 1 - current_, cost);
}

namespace {

// column(cb)[ra] += sum_k J_a[k][ra] J_b[k][cb] for one block pair of a term: rows ra of block a
// (all of them, or ra <= cb on a diagonal block), J row-major nr x s. With the sizes known at
// compile time the loops unroll completely; the sums run in the same order as the generic
// loop, so H is bit-identical. Written because the assembly was 10-19 % of the cycle at 16
// humans with the generic loops' control around 1-3 multiply-adds; the gain measured within
// the machine's noise (docs/planner_solver.md, round 4).
template <int kNr, int kSa, int kSb>
void AccumulatePairSized(const double* ja, const double* jb, bool diagonal, const int* col_ptr,
                         int prefix, double* values) {
  for (int cb = 0; cb < kSb; ++cb) {
    double* column = values + col_ptr[cb] + prefix;
    const int rows = diagonal ? cb + 1 : kSa;
    for (int ra = 0; ra < rows; ++ra) {
      double sum = 0.0;
      for (int k = 0; k < kNr; ++k) sum += ja[k * kSa + ra] * jb[k * kSb + cb];
      column[ra] += sum;
    }
  }
}

void AccumulatePairGeneric(int nr, int sa, int sb, const double* ja, const double* jb,
                           bool diagonal, const int* col_ptr, int prefix, double* values) {
  for (int cb = 0; cb < sb; ++cb) {
    double* column = values + col_ptr[cb] + prefix;
    const int rows = diagonal ? cb + 1 : sa;
    for (int ra = 0; ra < rows; ++ra) {
      double sum = 0.0;
      for (int k = 0; k < nr; ++k) sum += ja[k * sa + ra] * jb[k * sb + cb];
      column[ra] += sum;
    }
  }
}

// The residual dimensions (1-3) and block sizes (pose 3, interval 1) of the planner's terms get
// the unrolled version; anything else the generic loop.
template <int kNr>
bool AccumulatePairForResidual(int sa, int sb, const double* ja, const double* jb,
                               bool diagonal, const int* col_ptr, int prefix, double* values) {
  if (sa == kPoseBlockSize && sb == kPoseBlockSize) {
    AccumulatePairSized<kNr, 3, 3>(ja, jb, diagonal, col_ptr, prefix, values);
  } else if (sa == kPoseBlockSize && sb == kTimeBlockSize) {
    AccumulatePairSized<kNr, 3, 1>(ja, jb, diagonal, col_ptr, prefix, values);
  } else if (sa == kTimeBlockSize && sb == kPoseBlockSize) {
    AccumulatePairSized<kNr, 1, 3>(ja, jb, diagonal, col_ptr, prefix, values);
  } else if (sa == kTimeBlockSize && sb == kTimeBlockSize) {
    AccumulatePairSized<kNr, 1, 1>(ja, jb, diagonal, col_ptr, prefix, values);
  } else {
    return false;
  }
  return true;
}

void AccumulatePair(int nr, int sa, int sb, const double* ja, const double* jb, bool diagonal,
                    const int* col_ptr, int prefix, double* values) {
  bool done = false;
  switch (nr) {
    case 1:
      done = AccumulatePairForResidual<1>(sa, sb, ja, jb, diagonal, col_ptr, prefix, values);
      break;
    case 2:
      done = AccumulatePairForResidual<2>(sa, sb, ja, jb, diagonal, col_ptr, prefix, values);
      break;
    case 3:
      done = AccumulatePairForResidual<3>(sa, sb, ja, jb, diagonal, col_ptr, prefix, values);
      break;
    default:
      break;
  }
  if (!done) AccumulatePairGeneric(nr, sa, sb, ja, jb, diagonal, col_ptr, prefix, values);
}

}  // namespace

bool NormalEquations::AssembleInto(const Problem& problem, int set, double* cost) {
  assert(built_version_ == problem.structure_version());
  std::vector<double>& values = values_[set];
  std::vector<double>& gradient = gradient_[set];
  std::fill(values.begin(), values.end(), 0.0);
  std::fill(gradient.begin(), gradient.end(), 0.0);
  double total = 0.0;
  const double* params[Problem::kMaxBlocksPerTerm];
  double* jacobians[Problem::kMaxBlocksPerTerm];
  int offsets[Problem::kMaxBlocksPerTerm];
  int sizes[Problem::kMaxBlocksPerTerm];
  double* r = residual_scratch_.data();

  for (Problem::TermId t = 0; t < problem.num_terms(); ++t) {
    const Problem::TermEntry& entry = problem.term(t);
    if (entry.weight == 0.0) continue;  // a disabled term contributes nothing
    const auto ids = problem.term_blocks(t);
    const int nr = entry.term->residual_dim();
    double* scratch = jacobian_scratch_.data();
    for (int i = 0; i < entry.num_blocks; ++i) {
      const Problem::Block& block = problem.block(ids[i]);
      params[i] = block.values;
      sizes[i] = block.size;
      offsets[i] = block_offset_[ids[i]];
      if (offsets[i] >= 0) {
        jacobians[i] = scratch;
        scratch += nr * block.size;
      } else {
        jacobians[i] = nullptr;
      }
    }
    if (!entry.term->Evaluate(params, r, jacobians)) return false;

    const double sqrt_weight = std::sqrt(entry.weight);
    double squared = 0.0;
    for (int k = 0; k < nr; ++k) {
      r[k] *= sqrt_weight;
      squared += r[k] * r[k];
    }
    total += squared;
    const int jsize = term_layout_[t].jacobian_size;
    bool any_slope = false;
    for (int k = 0; k < jsize; ++k) {
      jacobian_scratch_[k] *= sqrt_weight;
      any_slope = any_slope || jacobian_scratch_[k] != 0.0;
    }
    // An inactive penalty (a hinge below its threshold: most obstacle, safety and limit terms
    // at any time) has J = 0 and adds exactly nothing to H or g: skip the accumulation.
    if (!any_slope) continue;

    // g += J_i^T r for every free block i.
    for (int i = 0; i < entry.num_blocks; ++i) {
      if (jacobians[i] == nullptr) continue;
      const double* ji = jacobians[i];
      const int si = sizes[i];
      double* g = gradient.data() + offsets[i];
      for (int c = 0; c < si; ++c) {
        double sum = 0.0;
        for (int k = 0; k < nr; ++k) sum += ji[k * si + c] * r[k];
        g[c] += sum;
      }
    }
    // H_ab += J_a^T J_b for every pair (upper triangle only on the diagonal blocks).
    const TermLayout& layout = term_layout_[t];
    for (int q = 0; q < layout.num_pairs; ++q) {
      const PairEntry& pair = pairs_[layout.first_pair + q];
      const int sa = sizes[pair.row_local];
      const int sb = sizes[pair.col_local];
      AccumulatePair(nr, sa, sb, jacobians[pair.row_local], jacobians[pair.col_local],
                     pair.row_local == pair.col_local,
                     col_ptr_.data() + offsets[pair.col_local], pair.prefix, values.data());
    }
  }
  if (!std::isfinite(total)) return false;
  for (int i = 0; i < n_; ++i) {
    if (!std::isfinite(gradient[i])) return false;
  }
  for (int i = 0; i < n_; ++i) {
    if (!std::isfinite(values[diagonal_index(i)])) return false;
  }
  *cost = total;
  return true;
}

}  // namespace coopnav::planner
