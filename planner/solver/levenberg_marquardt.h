// Levenberg-Marquardt over a Problem, for the real-time planning cycle.
//
// Damping: (H + mu I) h = -g with Nielsen's update (H. B. Nielsen, "Damping parameter in
// Marquardt's method", 1999; Madsen, Nielsen & Tingleff, "Methods for non-linear least squares
// problems", 2004): mu0 = tau * max diag(H); on an accepted step mu *= max(1/3, 1 - (2 rho - 1)^3)
// and nu = 2; on a rejected step mu *= nu, nu *= 2. A step is accepted when the gain ratio
// rho = actual / predicted cost reduction is positive. The identity damping (not Marquardt's
// diag(H) scaling) keeps the system positive definite even when H is singular (a variable no
// term constrains), so singular problems still get a minimum-norm-like step instead of a failure.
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

struct SolverOptions {
  int max_iterations = 5;                 // attempted steps per Solve (the paper's inner loop)
  double gradient_tolerance = 1e-10;      // on ||J^T W r||_inf
  double step_tolerance = 1e-9;           // relative to ||x||
  double relative_cost_tolerance = 1e-9;  // on (cost_old - cost_new) / cost_old
  double initial_damping_factor = 1e-4;   // tau in mu0 = tau * max diag(H)
  double max_damping = 1e32;              // beyond this the problem is numerically hopeless
  LinearSolverType linear_solver = LinearSolverType::kEigenSimplicialLdlt;
  // Defaults chosen by measurement (docs/planner_solver.md): Eigen LDLT on the block-AMD order.
  VariableOrdering ordering = VariableOrdering::kAmd;
  // Off only for the benchmark: redo the symbolic analysis before every factorisation.
  bool reuse_symbolic_factorisation = true;
  bool use_cholmod_amd = false;  // see MakeLinearSolver
};

struct SolverSummary {
  SolverStatus status = SolverStatus::kNumericalFailure;
  ConvergenceReason reason = ConvergenceReason::kNone;
  int iterations = 0;  // attempted steps
  int accepted_steps = 0;
  double initial_cost = 0.0;  // sum of weight * ||r||^2
  double final_cost = 0.0;
  bool structure_rebuilt = false;  // this call recomputed pattern and symbolic factorisation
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

  const SolverOptions& options() const { return options_; }
  const NormalEquations& normal_equations() const { return equations_; }

 private:
  bool Rebuild(const Problem& problem);
  void Gather(const Problem& problem, double* x) const;
  // Writes x + h into the blocks (projected on the time blocks' lower bounds).
  void ScatterStep(Problem& problem) const;
  void Restore(Problem& problem) const;
  // -(h.g) - h^T H h / 2 for the applied step: the model's cost reduction (in F = cost / 2).
  double PredictedReduction();

  SolverOptions options_;
  std::unique_ptr<LinearSolver> linear_solver_;
  NormalEquations equations_;
  std::vector<int> free_blocks_;  // in problem order, with their offsets in equations_
  std::vector<double> x_;         // values at the current (accepted) point
  std::vector<double> step_;      // solution of the damped system
  std::vector<double> applied_;   // step actually applied (after projection)
  std::vector<double> rhs_;       // -g
  std::vector<double> product_;   // H * applied
};

}  // namespace coopnav::planner
