// The Gauss-Newton normal equations H dx = -g of a Problem, H = J^T W J, g = J^T W r, assembled
// into a sparse upper-triangular CSC matrix whose pattern is computed once per structure change.
//
// Layout: the free (non-fixed) blocks are placed one after the other in the chosen variable
// order; every block pair that shares a term gets a dense sub-block of H. Because a block's
// scalars are contiguous, the rows of block a inside any column of block b are contiguous too,
// so assembly adds a term's J_a^T J_b straight into the value array at precomputed offsets:
// no search, no map, no allocation.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/solver/problem.h"

namespace coopnav::planner {

// Order of the free blocks in the linear system; it decides the fill-in of the factor.
enum class VariableOrdering : uint8_t {
  kAgentMajor = 0,  // robot band, then human 1's band, ... (each band in time order)
  kTimeMajor = 1,   // all agents' poses at t0, then at t1, ... (interleaved); a shared block
                    // (agent < 0, the interval dt_t) after the poses of its time index
  kAmd = 2,         // approximate minimum degree on the block graph (SuiteSparse AMD)
  // Measured alternatives (docs/planner_solver.md), all on the block graph:
  kMetis = 3,             // METIS_NodeND nested dissection (through cholmod_metis)
  kNestedDissection = 4,  // CHOLMOD's NESDIS: METIS bisectors, then constrained CCOLAMD
  kAmdIntervalsLast = 5,  // CAMD with the time blocks constrained last (a Schur complement
                          // on the shared intervals, the variables that couple every band)
  // Every human band (agent-major, each in time order), then the robot's poses and the shared
  // intervals interleaved in time: an arrowhead whose head is the robot's band. With the
  // human-human terms' cross-agent curvature left out (Problem::Curvature::kWithinAgent) no
  // two human bands share an entry of H, and the factor grows linearly in the number of
  // people; with them coupled it fills like agent-major.
  kPeopleFirst = 6,
  // Whichever of time-major and people-first gives the envelope LDL^T less work, estimated
  // from the block pattern at each structure change (EnvelopeWork): time-major while the
  // robot's band is the larger part of the problem, people-first once the people's bands
  // dominate and no two of them are coupled.
  kAuto = 7,
};
const char* ToString(VariableOrdering ordering);

// Upper triangle (row <= column, diagonal always present and last in its column) in compressed
// sparse column form, 0-based int indices: what both Eigen and CHOLMOD read without conversion.
struct SymmetricPattern {
  int n = 0;
  const int* col_ptr = nullptr;  // n + 1 entries
  const int* row_idx = nullptr;  // col_ptr[n] entries, ascending within each column
  int nnz() const { return n == 0 ? 0 : col_ptr[n]; }
};

class NormalEquations {
 public:
  // Recomputes the layout and pattern for the problem's current structure (allocates).
  void Build(const Problem& problem, VariableOrdering ordering);
  // True when Build() saw this structure version and ordering.
  bool IsBuiltFor(const Problem& problem, VariableOrdering ordering) const {
    return built_version_ == problem.structure_version() && ordering_ == ordering;
  }
  // Declares this layout valid for the problem's current structure version: for a caller that
  // has checked the structure is identical to the one Build() saw (LevenbergMarquardt's
  // structure cache), so a problem rebuilt block for block and term for term keeps its pattern.
  void Rebind(const Problem& problem) { built_version_ = problem.structure_version(); }
  VariableOrdering ordering() const { return ordering_; }
  // The order actually used (kAuto resolved), and for kAuto the two estimates it compared
  // (multiply-adds of the envelope factorisation; 0 for the other orderings).
  VariableOrdering resolved_ordering() const { return resolved_ordering_; }
  double time_major_work() const { return time_major_work_; }
  double people_first_work() const { return people_first_work_; }

  // Evaluates every term with Jacobians at the current values and fills H, g and the cost
  // sum w ||r||^2. Returns false if a term could not be evaluated or produced a non-finite
  // value. Allocation free.
  bool Assemble(const Problem& problem, double* cost);
  // The same into a second set of buffers, leaving H and g of the current point intact: the
  // optimiser linearises a candidate step once, and keeps or drops it (no separate
  // residual-only pass per accepted step).
  bool AssembleCandidate(const Problem& problem, double* cost);
  // The candidate's H and g become the current ones.
  void AcceptCandidate() { current_ = 1 - current_; }

  int num_variables() const { return n_; }
  SymmetricPattern pattern() const { return {n_, col_ptr_.data(), row_idx_.data()}; }
  const double* hessian_values() const { return values_[current_].data(); }
  const double* gradient() const { return gradient_[current_].data(); }
  // Position of each free block's first scalar in the system (-1 for a fixed block).
  int offset(Problem::BlockId block) const { return block_offset_[block]; }
  // Index of the diagonal entry of column c in the value array.
  int diagonal_index(int c) const { return col_ptr_[c + 1] - 1; }

 private:
  struct PairEntry {
    int row_local = 0;  // position in the term's block list of the row block (earlier in order)
    int col_local = 0;  // ... of the column block
    int prefix = 0;     // offset of the row block inside each column of the column block
  };
  struct TermLayout {
    int first_pair = 0;
    int num_pairs = 0;
    int jacobian_size = 0;  // doubles of Jacobian scratch this term needs
  };

  uint64_t built_version_ = 0;
  VariableOrdering ordering_ = VariableOrdering::kAgentMajor;
  VariableOrdering resolved_ordering_ = VariableOrdering::kAgentMajor;
  double time_major_work_ = 0.0;
  double people_first_work_ = 0.0;
  int n_ = 0;
  std::vector<int> block_offset_;
  std::vector<int> col_ptr_;
  std::vector<int> row_idx_;
  bool AssembleInto(const Problem& problem, int set, double* cost);

  // Two sets of H values and g (current point, candidate); current_ selects.
  std::vector<double> values_[2];
  std::vector<double> gradient_[2];
  int current_ = 0;
  std::vector<TermLayout> term_layout_;
  std::vector<PairEntry> pairs_;
  std::vector<double> jacobian_scratch_;
  std::vector<double> residual_scratch_;
  // Build() scratch, kept so a structure change reuses its capacity (the cycle rebuilds
  // several times a cycle when the people in bands change: one vector per block there was
  // ~40 k allocations a second in the 20-person soak). Row blocks of column block p are
  // rows_[rows_start_[p] .. rows_start_[p + 1]), sorted, with their offsets in prefix_.
  std::vector<int> position_;
  std::vector<int> offset_at_;
  std::vector<int> rows_start_;
  std::vector<int> rows_;
  std::vector<int> prefix_;
  std::vector<int> fill_;
};

}  // namespace coopnav::planner
