// Sparse symmetric positive definite solvers for the damped normal equations (H + mu I) h = b,
// behind one interface so the optimiser and the benchmark can swap them.
//
// All three read the upper-triangular CSC pattern of NormalEquations in place and are given
// the variables already in the chosen order (agent-major, time-major or block AMD): the
// factorisers do not permute again, which keeps the numeric factorisation free of the
// per-call permuted copy both Eigen and CHOLMOD otherwise make (an allocation per
// iteration). CHOLMOD can optionally run its own scalar AMD for comparison in the benchmark.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "planner/solver/normal_equations.h"

namespace coopnav::planner {

enum class LinearSolverType : uint8_t {
  kEigenSimplicialLdlt = 0,  // Eigen 3.4 SimplicialLDLT (header only)
  kCholmodSimplicial = 1,    // CHOLMOD simplicial LDL^T (SuiteSparse 5.12)
  kCholmodSupernodal = 2,    // CHOLMOD supernodal LL^T (BLAS-3 on dense supernodes)
  // Ours: LDL^T in envelope (profile) storage, four rows at a time with contiguous,
  // register-blocked dot products. Fill stays inside the envelope of the given order, so it
  // wants a banded order (time-major); the inner loops run on contiguous memory instead of
  // Eigen's scattered sparse updates.
  kEnvelopeLdlt = 3,
};
const char* ToString(LinearSolverType type);

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;

  // Symbolic analysis (elimination tree, factor pattern) of a new pattern. Allocates; call it
  // once per structure change. The pattern's arrays must stay valid until the next Analyze.
  virtual bool Analyze(const SymmetricPattern& pattern) = 0;
  // Numeric factorisation of H + shift * I, with H's values in the analysed pattern's order.
  // Returns false if the matrix is not numerically positive definite.
  virtual bool Factorize(const double* values, double shift) = 0;
  // solution = (H + shift I)^-1 rhs with the last factorisation. rhs and solution have n
  // entries and may not alias.
  virtual bool Solve(const double* rhs, double* solution) = 0;
  // Entries of the factor L after Analyze (fill-in; for the benchmark's report).
  virtual double factor_nonzeros() const = 0;
};

// The envelope solver's dot-product kernels: four lanes in one AVX2 register, or the same four
// lanes in two SSE2 registers on baseline x86-64. Both give bit-identical factors and solutions
// (same lane-wise operations in the same order, no FMA; docs/planner_solver.md, round 7), so
// the choice only changes the speed. kAuto takes AVX2 if the CPU has it, unless the environment
// variable COOPNAV_NO_AVX2 is set (to anything but "0"; read once per process: benchmarks
// compare the two paths with it). kAvx2 ignores the variable but not the CPU (no AVX2: portable).
enum class EnvelopeKernels : uint8_t { kAuto = 0, kPortable = 1, kAvx2 = 2 };
bool CpuHasAvx2();
// Whether a solver made with `kernels` runs the AVX2 compilation on this machine.
bool EnvelopeAvx2Selected(EnvelopeKernels kernels);

// use_cholmod_amd only affects the CHOLMOD solvers: let CHOLMOD reorder with its own AMD
// (and postorder) on top of the given variable order. Off by default: see linear_solver.h.
// kernels only affects kEnvelopeLdlt.
std::unique_ptr<LinearSolver> MakeLinearSolver(LinearSolverType type, bool use_cholmod_amd = false,
                                               EnvelopeKernels kernels = EnvelopeKernels::kAuto);

// The envelope solver's stored factor after Factorize (rows of L in envelope storage, then
// 1 / D), for tests comparing the kernel paths bit for bit; empty for the other solvers.
std::vector<double> EnvelopeFactorForTesting(const LinearSolver& solver);

}  // namespace coopnav::planner
