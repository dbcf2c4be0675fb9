// Levenberg-Marquardt over a Problem, for the real-time planning cycle.
//
// Damping: (H + mu D) h = -g with Nielsen's update (H. B. Nielsen, "Damping parameter in
// Marquardt's method", 1999; Madsen, Nielsen & Tingleff, "Methods for non-linear least squares
// problems", 2004): on an accepted step mu *= max(1/3, 1 - (2 rho - 1)^3) and nu = 2; on a
// rejected step mu *= nu, nu *= 2. A step is accepted when the gain ratio rho = actual /
// predicted cost reduction exceeds min_gain_ratio (0 by default: any reduction). D is the
// identity by default (mu0 = tau * max diag(H), or optionally tau * a quantile of diag(H) times
// a ratio when that is lower: initial_damping_quantile), Marquardt's clamped diag(H) (mu0 =
// tau), or that diagonal in Ceres's Jacobi-scaled variables (kJacobiScaled). Optionally (off by
// default, line_search_steps) a full step that fails Armijo's sufficient decrease is shortened
// by a projected backtracking line search before it is judged, as Ceres 2.1 does on any
// problem with bounds (ours: the intervals' lower bounds); the gain ratio is then the
// shortened step's actual reduction over the full step's predicted one, so a shortened step
// also raises mu (as Ceres: its model cost change is the full step's). Judging it against the
// shortened step's own model reduction instead was measured: the damping then stays low, the
// next full step overshoots again, and the near-the-limit test problem needs > 100 iterations
// instead of converging. Measured on the planning cycle: the identity
// damping, sized on the stiffest variable, keeps the shared intervals (low curvature) from
// jumping, which the per-outer-iteration re-targeting of the via-points rewards; Marquardt's
// scaling reaches lower costs on one long fixed solve but longer, costlier bands in the cycle
// (docs/planner_solver.md). Either keeps the system positive definite when H is singular (a
// variable no term constrains: the identity, or the floor of D), so singular problems still get
// a minimum-norm-like step instead of a failure. With keep_damping (off by default), a Solve
// starts from min(mu0, the damping the previous Solve ended with).
//
// Stops (status kConverged) on ||g||_inf <= gradient_tolerance, on a step
// ||h|| <= step_tolerance (||x|| + step_tolerance), or on an accepted step whose relative cost
// reduction is <= relative_cost_tolerance; kMaxIterations after max_iterations attempted steps
// (accepted or rejected: a bound on the work, hence on the time); kTimeout when the injected
// clock passes the budget, or the time left is less than the last step took (checked before
// every step, so a solve does not overrun its budget by a step; the values are the best
// accepted so far);
// kNumericalFailure when the start point cannot be evaluated, or the damped system cannot be
// factorised even with a huge damping. Never throws.
//
// Memory: the pattern, the symbolic factorisation and every buffer are rebuilt only when the
// problem's structure_version() changes. A solve of an unchanged structure does not allocate.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/time.h"
#include "planner/solver/linear_solver.h"
#include "planner/solver/normal_equations.h"
#include "planner/solver/problem.h"

namespace coopnav::planner {

enum class SolverStatus : uint8_t {
  kConverged = 0,
  kMaxIterations = 1,
  kTimeout = 2,
  kNumericalFailure = 3,
};
const char* ToString(SolverStatus status);

// Which stop criterion ended a converged solve.
enum class ConvergenceReason : uint8_t {
  kNone = 0,
  kGradient = 1,
  kStep = 2,
  kCostChange = 3,
};

enum class DampingType : uint8_t {
  kIdentity = 0,
  kDiagonal = 1,
  // Marquardt's clamped diag(H) on the pose variables, the identity damping's scale
  // (max diag(H) at the start of the solve) on the time intervals: scale-free steps for poses,
  // whose curvatures span orders of magnitude (collision hinges vs. smoothness), while the
  // shared intervals, whose low curvature lets a scale-free step stretch the whole band, stay
  // as stiff as under the identity damping. mu0 = tau.
  kHybrid = 2,
  // Ceres 2.1's Levenberg-Marquardt scaling, reproduced: the columns of J are scaled by
  // s_i = 1 / (1 + sqrt(diag(H_0)_ii)), computed once at the start of the solve (Ceres's
  // jacobi_scaling), and the damping is mu * clamp(s_i^2 H_ii, min_diagonal, max_diagonal) in
  // the scaled variables, i.e. D_ii = clamp(s_i^2 H_ii, ...) / s_i^2 in ours: Marquardt's
  // diag(H), except that the floor remembers the start's curvature (a variable whose collision
  // hinge was stiff at the start keeps a floor of min_diagonal (1 + sqrt(H0_ii))^2 once the
  // hinge is inactive, where kDiagonal drops to min_diagonal). mu0 = tau.
  kJacobiScaled = 3,
};

struct SolverOptions {
  int max_iterations = 5;                 // attempted steps per Solve (the paper's inner loop)
  double gradient_tolerance = 1e-10;      // on ||J^T W r||_inf
  double step_tolerance = 1e-9;           // relative to ||x||
  double relative_cost_tolerance = 1e-9;  // on (cost_old - cost_new) / cost_old
  // kIdentity: (H + mu I), mu0 = tau * max diag(H). kDiagonal: (H + mu D) with D = diag(H)
  // clamped to [min_diagonal, max_diagonal] (Marquardt's scaling, as Ceres), mu0 = tau. The
  // default by measurement in the planning cycle (docs/planner_solver.md).
  DampingType damping = DampingType::kIdentity;
  double initial_damping_factor = 1e-4;  // tau
  // kIdentity: mu0 = tau * min(max diag(H), initial_damping_outlier_ratio * Q), Q the
  // initial_damping_quantile quantile of diag(H) (the entry at index floor(q n) of the sorted
  // diagonal): a start whose largest curvatures are a few percent of the variables far above the
  // rest (collision hinges of a crowd's overlapping bands, 4.6e9 against a median of 68 at 32
  // people) no longer sizes the damping of every variable on them. 1 (the default) is max
  // diag(H) whatever the ratio; so is any q whose quantile is within the ratio of the maximum.
  // Off by default: measured (docs/planner_solver.md, round 8), 0.99 with ratio 10 never changes
  // mu0 in the behaviour tests but does in the closed loop (mixed to worse there over 20 seeds),
  // and 0.95 reaches Ceres's 20-iteration cost at 11 of 12 crowd sizes (all of 2/4/8/16/32)
  // but fails the confined-corridor behaviour test. The quantile is the cheapest scale-aware
  // fix measured; the gap to Ceres is its per-variable (Jacobi) damping and line search, which
  // the cycle's behaviour does not tolerate either (rounds 5-7).
  double initial_damping_quantile = 1.0;
  double initial_damping_outlier_ratio = 10.0;
  double min_diagonal = 1e-6;  // kDiagonal: floor of D (keeps H + mu D definite)
  double max_diagonal = 1e32;
  double max_damping = 1e32;  // beyond this the problem is numerically hopeless
  // A step is accepted when its gain ratio rho exceeds this (Ceres: min_relative_decrease
  // 1e-3; 0 accepts any cost reduction).
  double min_gain_ratio = 0.0;
  // Projected backtracking line search on a step whose full length fails Armijo's sufficient
  // decrease (cost(alpha) <= cost + 2 c1 alpha g.h, c1 = line_search_sufficient_decrease),
  // as Ceres does on every bounds-constrained problem (ours has the lower bounds on dt): at
  // most this many shorter trials (quadratic interpolation, alpha shrunk by [0.001, 0.6]
  // per trial), each a cost-only evaluation; the gain ratio stays actual / predicted of the
  // full step, so a shortened step also raises the damping. 0 = off: a failed step is
  // rejected and costs a factorisation. Off by default: measured (docs/planner_solver.md,
  // round 5) it lowers the fixed-problem cost at every h and the cycle's at most, but the
  // stronger optimiser makes the robot drive on in the confined-corridor behaviour test
  // (lower cost, less yielding), a terms question; with keep_damping every behaviour test
  // passes.
  int line_search_steps = 0;
  double line_search_sufficient_decrease = 1e-4;
  // Start a Solve with min(mu0, the damping the previous Solve ended with): the outer loop's
  // next inner solve sees nearly the same problem. ResetDamping() forgets it. Off by default:
  // measured, it barely changes the cycle's cost (the identity mu0 is re-seeded from the
  // current H, which already falls as collisions resolve) and it changed the confined-corridor
  // behaviour (a backward creep; docs/planner_solver.md).
  bool keep_damping = false;
  // Defaults chosen by measurement on the planning problem (docs/planner_solver.md, rounds 3
  // and 4): our envelope LDL^T on the time-major order, x1.4-1.6 faster than Eigen's
  // simplicial LDL^T on block AMD (its best order) from 8 humans up in round 3 and x1.5-1.9
  // faster again since (four rows per pass, intervals after their slice), allocation free.
  // The order: time-major or people-first, whichever gives the envelope less work (kAuto; with
  // the human-human curvature within each person people-first wins from ~12 people on,
  // docs/planner_solver.md, round 6).
  LinearSolverType linear_solver = LinearSolverType::kEnvelopeLdlt;
  VariableOrdering ordering = VariableOrdering::kAuto;
  // Off only for the benchmark: redo the symbolic analysis before every factorisation.
  bool reuse_symbolic_factorisation = true;
  bool use_cholmod_amd = false;  // see MakeLinearSolver
  // Structures (pattern, block-AMD order, symbolic factorisation) kept for reuse: a problem
  // rebuilt with a structure identical to a cached one (compared exactly, block for block and
  // term for term) reuses it instead of Build + Analyze. The cycle rebuilds the problem on a
  // re-initialisation and whenever a resize changes the band lengths, and the lengths a band
  // passes through recur (split / merge around dt_ref). 1 keeps only the current structure
  // (still reused when the rebuild produced the same graph). Each slot holds H's pattern, two
  // value sets and the factor's pattern (about 5 MB at 32 humans).
  int structure_cache_size = 4;
};

struct SolverSummary {
  SolverStatus status = SolverStatus::kNumericalFailure;
  ConvergenceReason reason = ConvergenceReason::kNone;
  int iterations = 0;  // attempted steps
  int accepted_steps = 0;
  int line_search_trials = 0;  // cost-only evaluations of shortened steps
  double initial_cost = 0.0;   // sum of weight * ||r||^2
  double final_cost = 0.0;
  bool structure_rebuilt = false;  // this call recomputed pattern and symbolic factorisation
  bool structure_reused = false;   // a changed structure version matched a cached structure
  Duration elapsed;
  Duration linear_solver_time;  // factorisations and solves
};

class LevenbergMarquardt {
 public:
  explicit LevenbergMarquardt(const SolverOptions& options = {});
  ~LevenbergMarquardt();
  LevenbergMarquardt(const LevenbergMarquardt&) = delete;
  LevenbergMarquardt& operator=(const LevenbergMarquardt&) = delete;

  // Minimises the problem's cost, moving its free blocks in place, within budget as read on
  // clock. A budget of Duration::Max() means unbounded.
  SolverSummary Solve(Problem& problem, const Clock& clock, Duration budget);

  // The next Solve starts from mu0 again (a new problem, e.g. bands initialised afresh).
  void ResetDamping() { carried_damping_ = 0.0; }
  double damping() const { return carried_damping_; }  // mu at the end of the last Solve

  const SolverOptions& options() const { return options_; }
  const NormalEquations& normal_equations() const { return *equations_; }
  const LinearSolver& linear_solver() const { return *linear_solver_; }

 private:
  // One cached structure: its exact description, layout and symbolic factorisation.
  struct StructureSlot {
    std::vector<int> signature;  // see WriteSignature
    NormalEquations equations;
    std::unique_ptr<LinearSolver> linear_solver;
    uint64_t last_used = 0;
  };
  // Selects a cached slot for the problem's structure or rebuilds the least recently used one.
  // Returns false if the symbolic analysis failed.
  bool SelectStructure(const Problem& problem, SolverSummary* summary);
  bool Rebuild(const Problem& problem);
  void Gather(const Problem& problem, double* x) const;
  // Writes x + h into the blocks (projected on the time blocks' lower bounds).
  void ScatterStep(Problem& problem, double alpha = 1.0) const;
  void Restore(Problem& problem) const;
  // -(h.g) - h^T H h / 2 for the applied step: the model's cost reduction (in F = cost / 2).
  double PredictedReduction();
  // Backtracks along step_ from a full step whose cost failed Armijo; on success the blocks
  // hold the accepted point (not yet linearised). Allocation free.
  bool LineSearch(Problem& problem, double cost, double slope, double full_cost, int* trials) const;
  // The identity damping's diagonal scale for mu0: max_diagonal, or the outlier-robust
  // min(max_diagonal, ratio * quantile) (initial_damping_quantile < 1). Allocation free.
  double InitialDampingScale(double max_diagonal);

  SolverOptions options_;
  std::vector<StructureSlot> slots_;
  uint64_t use_counter_ = 0;
  // The current slot's layout and solver.
  NormalEquations* equations_ = nullptr;
  LinearSolver* linear_solver_ = nullptr;
  std::vector<int> free_blocks_;     // in problem order, with their offsets in equations_
  std::vector<double> x_;            // values at the current (accepted) point
  std::vector<double> step_;         // solution of the damped system
  std::vector<double> applied_;      // step actually applied (after projection)
  std::vector<double> rhs_;          // -g
  std::vector<double> product_;      // H * applied
  std::vector<double> damped_;       // kDiagonal, kHybrid: H + mu D (values in H's pattern)
  std::vector<char> is_time_;        // per variable: belongs to a time block (kHybrid)
  std::vector<double> scale_;        // kJacobiScaled: s_i^2 = 1 / (1 + sqrt(H0_ii))^2
  std::vector<double> diagonal_;     // diag(H) reordered for the initial damping's quantile
  double carried_damping_ = 0.0;     // 0: none
  double last_step_gradient_ = 0.0;  // h.g of the last PredictedReduction
};

}  // namespace coopnav::planner
