#include "planner/solver/levenberg_marquardt.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry.h"

namespace coopnav::planner {

const char* ToString(SolverStatus status) {
  switch (status) {
    case SolverStatus::kConverged:
      return "converged";
    case SolverStatus::kMaxIterations:
      return "max_iterations";
    case SolverStatus::kTimeout:
      return "timeout";
    case SolverStatus::kNumericalFailure:
      return "numerical_failure";
  }
  return "unknown";
}

namespace {

// A term's residual dimension, block count and curvature kind in one int.
int TermShape(const Problem& problem, Problem::TermId t) {
  const Problem::TermEntry& entry = problem.term(t);
  return entry.term->residual_dim() * 64 + entry.num_blocks +
         (static_cast<int>(entry.curvature) << 20);
}

// The structure as a flat list: everything NormalEquations::Build and the symbolic analysis
// depend on (block sizes, fixed flags and keys in block order; each term's shape (TermShape)
// and block ids in term order; the ordering). Values, weights, bounds and the term objects
// themselves are read at assembly time and may differ.
void WriteSignature(const Problem& problem, VariableOrdering ordering, std::vector<int>* out) {
  out->clear();
  out->push_back(static_cast<int>(ordering));
  out->push_back(problem.num_blocks());
  out->push_back(problem.num_terms());
  for (int b = 0; b < problem.num_blocks(); ++b) {
    const Problem::Block& block = problem.block(b);
    out->push_back(block.size + (block.fixed ? 16 : 0));
    out->push_back(block.key.agent);
    out->push_back(block.key.time);
  }
  for (Problem::TermId t = 0; t < problem.num_terms(); ++t) {
    const auto ids = problem.term_blocks(t);
    out->push_back(TermShape(problem, t));
    out->insert(out->end(), ids.begin(), ids.end());
  }
}

// WriteSignature's list compared in place (no allocation).
bool SignatureMatches(const std::vector<int>& signature, const Problem& problem,
                      VariableOrdering ordering) {
  size_t k = 0;
  auto next = [&](int v) { return k < signature.size() && signature[k++] == v; };
  if (!next(static_cast<int>(ordering)) || !next(problem.num_blocks()) ||
      !next(problem.num_terms())) {
    return false;
  }
  for (int b = 0; b < problem.num_blocks(); ++b) {
    const Problem::Block& block = problem.block(b);
    if (!next(block.size + (block.fixed ? 16 : 0)) || !next(block.key.agent) ||
        !next(block.key.time)) {
      return false;
    }
  }
  for (Problem::TermId t = 0; t < problem.num_terms(); ++t) {
    const auto ids = problem.term_blocks(t);
    if (!next(TermShape(problem, t))) {
      return false;
    }
    for (int id : ids) {
      if (!next(id)) return false;
    }
  }
  return k == signature.size();
}

}  // namespace

LevenbergMarquardt::LevenbergMarquardt(const SolverOptions& options) : options_(options) {
  slots_.resize(static_cast<size_t>(std::max(options_.structure_cache_size, 1)));
  for (StructureSlot& slot : slots_) {
    slot.linear_solver = MakeLinearSolver(options.linear_solver, options.use_cholmod_amd);
  }
  equations_ = &slots_[0].equations;
  linear_solver_ = slots_[0].linear_solver.get();
}

LevenbergMarquardt::~LevenbergMarquardt() = default;

bool LevenbergMarquardt::SelectStructure(const Problem& problem, SolverSummary* summary) {
  StructureSlot* victim = &slots_[0];
  for (StructureSlot& slot : slots_) {
    if (!slot.signature.empty() && SignatureMatches(slot.signature, problem, options_.ordering)) {
      slot.last_used = ++use_counter_;
      slot.equations.Rebind(problem);
      equations_ = &slot.equations;
      linear_solver_ = slot.linear_solver.get();
      summary->structure_reused = true;
      return Rebuild(problem);
    }
    if (slot.last_used < victim->last_used) victim = &slot;
  }
  summary->structure_rebuilt = true;
  victim->last_used = ++use_counter_;
  WriteSignature(problem, options_.ordering, &victim->signature);
  victim->equations.Build(problem, options_.ordering);
  equations_ = &victim->equations;
  linear_solver_ = victim->linear_solver.get();
  if (!Rebuild(problem)) return false;
  return linear_solver_->Analyze(equations_->pattern());
}

// The per-solve buffers for the current slot (no allocation once they had this size).
bool LevenbergMarquardt::Rebuild(const Problem& problem) {
  free_blocks_.clear();
  for (int b = 0; b < problem.num_blocks(); ++b) {
    if (!problem.block(b).fixed) free_blocks_.push_back(b);
  }
  const size_t n = static_cast<size_t>(equations_->num_variables());
  x_.assign(n, 0.0);
  step_.assign(n, 0.0);
  applied_.assign(n, 0.0);
  rhs_.assign(n, 0.0);
  product_.assign(n, 0.0);
  damped_.assign(static_cast<size_t>(equations_->pattern().nnz()), 0.0);
  is_time_.assign(n, 0);
  scale_.assign(n, 1.0);
  diagonal_.assign(n, 0.0);
  for (int b : free_blocks_) {
    if (problem.block(b).size == kTimeBlockSize) is_time_[equations_->offset(b)] = 1;
  }
  return true;
}

void LevenbergMarquardt::Gather(const Problem& problem, double* x) const {
  for (int b : free_blocks_) {
    const Problem::Block& block = problem.block(b);
    std::copy(block.values, block.values + block.size, x + equations_->offset(b));
  }
}

void LevenbergMarquardt::ScatterStep(Problem& problem, double alpha) const {
  for (int b : free_blocks_) {
    const Problem::Block& block = problem.block(b);
    const int offset = equations_->offset(b);
    for (int k = 0; k < block.size; ++k) {
      double v = x_[offset + k] + alpha * step_[offset + k];
      if (block.size == kTimeBlockSize) v = std::max(v, block.min_value);
      block.values[k] = v;
    }
  }
}

void LevenbergMarquardt::Restore(Problem& problem) const {
  for (int b : free_blocks_) {
    const Problem::Block& block = problem.block(b);
    std::copy(x_.data() + equations_->offset(b), x_.data() + equations_->offset(b) + block.size,
              block.values);
  }
}

double LevenbergMarquardt::PredictedReduction() {
  // product = H * applied with H stored as its upper triangle.
  const SymmetricPattern pattern = equations_->pattern();
  const double* values = equations_->hessian_values();
  std::fill(product_.begin(), product_.end(), 0.0);
  for (int c = 0; c < pattern.n; ++c) {
    double column_sum = 0.0;
    for (int k = pattern.col_ptr[c]; k < pattern.col_ptr[c + 1]; ++k) {
      const int r = pattern.row_idx[k];
      column_sum += values[k] * applied_[r];
      if (r != c) product_[r] += values[k] * applied_[c];
    }
    product_[c] += column_sum;
  }
  const double* g = equations_->gradient();
  double hg = 0.0;
  double hHh = 0.0;
  for (int i = 0; i < pattern.n; ++i) {
    hg += applied_[i] * g[i];
    hHh += applied_[i] * product_[i];
  }
  last_step_gradient_ = hg;
  return -hg - 0.5 * hHh;
}

double LevenbergMarquardt::InitialDampingScale(double max_diagonal) {
  const int n = equations_->num_variables();
  if (options_.initial_damping_quantile >= 1.0 || n == 0) return max_diagonal;
  for (int i = 0; i < n; ++i) {
    diagonal_[i] = equations_->hessian_values()[equations_->diagonal_index(i)];
  }
  const int k = std::min(n - 1, static_cast<int>(options_.initial_damping_quantile * n));
  // In place (introselect): no allocation, O(n).
  std::nth_element(diagonal_.begin(), diagonal_.begin() + k, diagonal_.end());
  const double robust = options_.initial_damping_outlier_ratio * diagonal_[k];
  // A quantile of zeros (variables no term curves yet) would give mu0 = 0, and then a
  // rejection could never raise it (mu *= nu): keep the maximum then.
  return robust > 0.0 && robust < max_diagonal ? robust : max_diagonal;
}

bool LevenbergMarquardt::LineSearch(Problem& problem, double cost, double slope, double full_cost,
                                    int* trials) const {
  // phi(alpha) = cost(x + alpha h) (projected), phi(0) = cost, phi'(0) = slope < 0.
  const double c1 = options_.line_search_sufficient_decrease;
  double alpha = 1.0;
  double alpha_cost = full_cost;
  for (int trial = 0; trial < options_.line_search_steps; ++trial) {
    // Minimiser of the quadratic through phi(0), phi'(0) and phi(alpha); phi(alpha) may be
    // infinite (an unevaluable point): then the largest contraction.
    double next = 1e-3 * alpha;
    if (std::isfinite(alpha_cost)) {
      const double curvature = alpha_cost - cost - slope * alpha;
      if (curvature > 0.0) next = -slope * alpha * alpha / (2.0 * curvature);
    }
    alpha = std::clamp(next, 1e-3 * alpha, 0.6 * alpha);
    ScatterStep(problem, alpha);
    ++*trials;
    if (!problem.EvaluateCost(&alpha_cost)) alpha_cost = std::numeric_limits<double>::infinity();
    if (alpha_cost <= cost + c1 * alpha * slope) return true;
  }
  return false;
}

SolverSummary LevenbergMarquardt::Solve(Problem& problem, const Clock& clock, Duration budget) {
  SolverSummary summary;
  const Time start = clock.Now();
  // Saturating: a huge budget (Duration::Max() minus something) must not wrap around.
  const int64_t max_ns = std::numeric_limits<int64_t>::max();
  const Time deadline = budget.ns >= max_ns - start.ns ? Time{max_ns} : start + budget;
  double mu = 0.0;
  auto finish = [&](SolverStatus status, ConvergenceReason reason) {
    if (options_.keep_damping && mu > 0.0 && mu <= options_.max_damping) carried_damping_ = mu;
    summary.status = status;
    summary.reason = reason;
    summary.elapsed = clock.Now() - start;
    return summary;
  };

  if (!equations_->IsBuiltFor(problem, options_.ordering)) {
    if (!SelectStructure(problem, &summary)) {
      return finish(SolverStatus::kNumericalFailure, ConvergenceReason::kNone);
    }
  }
  const int n = equations_->num_variables();

  double cost = 0.0;
  if (!equations_->Assemble(problem, &cost)) {
    return finish(SolverStatus::kNumericalFailure, ConvergenceReason::kNone);
  }
  summary.initial_cost = cost;
  summary.final_cost = cost;
  Gather(problem, x_.data());

  auto gradient_small = [&]() {
    const double* g = equations_->gradient();
    double norm = 0.0;
    for (int i = 0; i < n; ++i) norm = std::max(norm, std::abs(g[i]));
    return norm <= options_.gradient_tolerance;
  };
  if (n == 0 || cost == 0.0 || gradient_small()) {
    return finish(SolverStatus::kConverged, ConvergenceReason::kGradient);
  }

  const bool diagonal_damping = options_.damping != DampingType::kIdentity;
  const bool hybrid_damping = options_.damping == DampingType::kHybrid;
  double max_diagonal = 0.0;
  for (int i = 0; i < n; ++i) {
    max_diagonal =
        std::max(max_diagonal, equations_->hessian_values()[equations_->diagonal_index(i)]);
  }
  if (max_diagonal <= 0.0) max_diagonal = 1.0;
  const bool jacobi_scaled = options_.damping == DampingType::kJacobiScaled;
  if (jacobi_scaled) {
    for (int i = 0; i < n; ++i) {
      const double s = 1.0 + std::sqrt(std::max(
                                 equations_->hessian_values()[equations_->diagonal_index(i)], 0.0));
      scale_[i] = 1.0 / (s * s);
    }
  }
  if (diagonal_damping) {
    mu = options_.initial_damping_factor;
  } else {
    mu = options_.initial_damping_factor * InitialDampingScale(max_diagonal);
  }
  // Re-seeded: the previous solve's damping when it is lower (it learned that the problem
  // takes larger steps), never more than a fresh start would use (a damping driven up by
  // rejections on a collision-laden start would otherwise freeze the next solve).
  if (options_.keep_damping && carried_damping_ > 0.0) mu = std::min(mu, carried_damping_);
  double nu = 2.0;

  auto reject = [&]() {
    mu *= nu;
    nu *= 2.0;
    return mu <= options_.max_damping && std::isfinite(mu);
  };

  // A step is not started when the previous one, repeated, would end past the deadline: the
  // solve stays within its budget instead of overrunning it by up to one step.
  Duration last_step = Duration::Zero();
  while (summary.iterations < options_.max_iterations) {
    const Time step_start = clock.Now();
    if (step_start >= deadline || deadline - step_start < last_step) {
      return finish(SolverStatus::kTimeout, ConvergenceReason::kNone);
    }
    ++summary.iterations;
    // Measured at the next loop head (every path through the body either continues or returns).
    struct StepTimer {
      const Clock& clock;
      Time start;
      Duration& out;
      ~StepTimer() { out = clock.Now() - start; }
    } step_timer{clock, step_start, last_step};

    // Solve (H + mu D) h = -g (D = I or the clamped diagonal of H).
    const double* g = equations_->gradient();
    for (int i = 0; i < n; ++i) rhs_[i] = -g[i];
    const Time linear_start = clock.Now();
    bool solved = true;
    if (!options_.reuse_symbolic_factorisation) {
      solved = linear_solver_->Analyze(equations_->pattern());
    }
    if (diagonal_damping) {
      // H + mu D, D = clamped diag(H): each variable damped relative to its own curvature.
      const double* values = equations_->hessian_values();
      std::copy(values, values + damped_.size(), damped_.begin());
      for (int i = 0; i < n; ++i) {
        const int k = equations_->diagonal_index(i);
        if (jacobi_scaled) {
          damped_[k] +=
              mu * std::clamp(scale_[i] * values[k], options_.min_diagonal, options_.max_diagonal) /
              scale_[i];
          continue;
        }
        const double d = hybrid_damping && is_time_[i] != 0 ? max_diagonal : values[k];
        damped_[k] += mu * std::clamp(d, options_.min_diagonal, options_.max_diagonal);
      }
      solved = solved && linear_solver_->Factorize(damped_.data(), 0.0);
    } else {
      solved = solved && linear_solver_->Factorize(equations_->hessian_values(), mu);
    }
    solved = solved && linear_solver_->Solve(rhs_.data(), step_.data());
    summary.linear_solver_time = summary.linear_solver_time + (clock.Now() - linear_start);
    if (!solved) {
      if (!reject()) return finish(SolverStatus::kNumericalFailure, ConvergenceReason::kNone);
      continue;
    }

    double step_norm = 0.0;
    double x_norm = 0.0;
    for (int i = 0; i < n; ++i) {
      step_norm += step_[i] * step_[i];
      x_norm += x_[i] * x_[i];
    }
    step_norm = std::sqrt(step_norm);
    x_norm = std::sqrt(x_norm);
    if (step_norm <= options_.step_tolerance * (x_norm + options_.step_tolerance)) {
      return finish(SolverStatus::kConverged, ConvergenceReason::kStep);
    }

    ScatterStep(problem);
    for (int b : free_blocks_) {
      const Problem::Block& block = problem.block(b);
      const int offset = equations_->offset(b);
      for (int k = 0; k < block.size; ++k) {
        applied_[offset + k] = block.values[k] - x_[offset + k];
      }
    }
    // Costs are sum w r^2 = 2 F; the model reduction is in F. The candidate is linearised
    // straight away into the second buffer set: kept if accepted, dropped otherwise.
    const double predicted = 2.0 * PredictedReduction();
    double new_cost = 0.0;
    bool evaluated = equations_->AssembleCandidate(problem, &new_cost);
    if (options_.line_search_steps > 0 && predicted > 0.0) {
      // Armijo on the full step; the slope of cost = 2F along the applied step is 2 g.h.
      const double slope = 2.0 * last_step_gradient_;
      const double full_cost = evaluated ? new_cost : std::numeric_limits<double>::infinity();
      if (slope < 0.0 && !(full_cost <= cost + options_.line_search_sufficient_decrease * slope)) {
        // The shortened point is evaluated once more with its Jacobians (AssembleCandidate).
        evaluated = LineSearch(problem, cost, slope, full_cost, &summary.line_search_trials) &&
                    equations_->AssembleCandidate(problem, &new_cost);
      }
    }
    const double rho = evaluated && predicted > 0.0 ? (cost - new_cost) / predicted : -1.0;
    if (!(rho > options_.min_gain_ratio)) {
      Restore(problem);
      if (!reject()) return finish(SolverStatus::kNumericalFailure, ConvergenceReason::kNone);
      continue;
    }

    // Accepted. Headings are normalised after the linearisation; the terms are 2 pi periodic
    // in theta, so H and g do not change.
    equations_->AcceptCandidate();
    for (int b : free_blocks_) {
      const Problem::Block& block = problem.block(b);
      if (block.size == kPoseBlockSize) block.values[2] = NormalizeAngle(block.values[2]);
    }
    const double old_cost = cost;
    cost = new_cost;
    Gather(problem, x_.data());
    ++summary.accepted_steps;
    summary.final_cost = cost;
    const double t = 2.0 * rho - 1.0;
    mu *= std::max(1.0 / 3.0, 1.0 - t * t * t);
    nu = 2.0;
    if (old_cost - cost <= options_.relative_cost_tolerance * old_cost) {
      return finish(SolverStatus::kConverged, ConvergenceReason::kCostChange);
    }
    if (cost == 0.0 || gradient_small()) {
      return finish(SolverStatus::kConverged, ConvergenceReason::kGradient);
    }
  }
  return finish(SolverStatus::kMaxIterations, ConvergenceReason::kNone);
}

}  // namespace coopnav::planner
