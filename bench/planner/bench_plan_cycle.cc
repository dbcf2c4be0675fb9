// Planning-cycle benchmarks on the standard problem P(h) (tests/planner/
// planner_scenarios.h: 2.2 m x 12 m corridor, walls as points, goal 10 m ahead, h humans
// walking towards the robot from 4-9 m, every human in a band):
//   BM_PlanCycle/h       one full CooperativePlanner::Plan from a fresh band (re-initialised
//                        every iteration: the local goal alternates by 1.2 m), 4 outer x 5
//                        inner LM iterations with resizing; the worst, structure-changing cycle.
//   BM_PlanCycleWarm/h   a steady-state warm-started cycle on the same snapshot.
//   BM_PlanSolve/h/e/d/s our LM on the fixed structure of P(h)'s first outer iteration, from
//                        the initial bands, exactly 20 iterations (no early stop), initial
//                        damping factor tau = 10^-e (4: the default), damping d = 0 identity,
//                        1 Marquardt's diag(H), 2 hybrid, 3 Jacobi-scaled (as Ceres); s the linear
//                        solver (-1: the default, the envelope LDLT; else a LinearSolverType).
//   BM_PlanSolveQuantile/h/q/r  BM_PlanSolve/h/4/0/-1 with the outlier-robust initial damping
//                        (SolverOptions::initial_damping_quantile q / 100, ratio r), more h.
//   BM_PlanCycleCeres/h  the same terms (wrapped as ceres::CostFunction), blocks, bounds and
//                        start, solved by Ceres 2.1 LM with SPARSE_NORMAL_CHOLESKY, exactly 20
//                        iterations, one thread: the independent reference.
// Counters: lm_iterations, final_cost (sum of weight * r^2, our convention; Ceres reports half
// of that), ms_per_iteration, linear_share (factorisation + solve / solve time).
#include <benchmark/benchmark.h>
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <vector>

#include "planner/cooperative_planner.h"
#include "planner/cooperative_terms.h"
#include "planner/solver/levenberg_marquardt.h"
#include "tests/planner/planner_scenarios.h"

namespace coopnav::planner::bench {
namespace {

const SteadyClock kClock;
constexpr int kIterations = 20;  // 4 outer x 5 inner

PlannerOptions BenchOptions(int humans) {
  PlannerOptions o;
  o.cycle.max_humans_in_band = std::clamp(humans, 0, CycleOptions::kMaxHumansInBand);
  o.cycle.human_band_radius_m = 1000.0;  // P(h): all h people (4-9 m away) in bands
  o.cycle.budget = Duration::Max();
  // P(h) is defined at 4 outer x 5 inner (issue 3, the paper's count); the shipped 20 inner
  // iterations are BM_PlanCycleShipped.
  o.cycle.outer_iterations = 4;
  o.cycle.inner_iterations = kIterations / 4;
  return o;
}

void PlanCycle(benchmark::State& state, const PlannerOptions& options) {
  const int h = static_cast<int>(state.range(0));
  scenarios::Scene a = scenarios::StandardProblem(h);
  scenarios::Scene b = scenarios::StandardProblem(h);
  b.robot.x = 1.2;  // the local goal moves 1.2 m: re-initialisation
  for (auto& w : b.walkers) w.position.x += 1.2;
  CooperativePlanner planner(scenarios::DiffDriveRobot(), options, &kClock);
  const PlannerInput in_a = a.Input();
  const PlannerInput in_b = b.Input();
  long iterations = 0;
  long builds = 0;
  long cycles = 0;
  double cost = 0.0;
  bool flip = false;
  for (int k = 0; k < 3; ++k) planner.Plan((flip = !flip) ? in_a : in_b);
  for (auto _ : state) {
    const PlannerOutput out = planner.Plan((flip = !flip) ? in_a : in_b);
    if (!IsUsable(out.status)) {
      state.SkipWithError("cycle not usable");
      return;
    }
    iterations += out.lm_iterations;
    builds += out.solver_structure_builds;
    cost += out.final_cost;
    ++cycles;
  }
  state.counters["lm_iterations"] = static_cast<double>(iterations) / std::max(cycles, 1L);
  state.counters["structure_builds"] = static_cast<double>(builds) / std::max(cycles, 1L);
  state.counters["final_cost"] = cost / std::max(cycles, 1L);
  state.counters["poses"] = planner.bands().num_poses();
}
void BM_PlanCycle(benchmark::State& state) {
  PlanCycle(state, BenchOptions(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_PlanCycle)->DenseRange(0, 2)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond);

// The same cycle with the shipped iteration count (config/coopnavd.yaml: 4 outer x 20 inner,
// each inner solve stopping early once converged).
void BM_PlanCycleShipped(benchmark::State& state) {
  PlannerOptions o = BenchOptions(static_cast<int>(state.range(0)));
  o.cycle.inner_iterations = CycleOptions{}.inner_iterations;
  PlanCycle(state, o);
}
BENCHMARK(BM_PlanCycleShipped)->DenseRange(0, 2)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond);

// BM_PlanCycleVariant/h/d/k: BM_PlanCycle with damping d (0 identity, 1 diagonal, 2 hybrid, 3
// Ceres's Jacobi-scaled) and keep_damping k (0, 1): the damping choices measured in
// docs/planner_solver.md.
void BM_PlanCycleVariant(benchmark::State& state) {
  PlannerOptions options = BenchOptions(static_cast<int>(state.range(0)));
  options.cycle.solver.damping = static_cast<DampingType>(state.range(1));
  options.cycle.solver.keep_damping = state.range(2) != 0;
  PlanCycle(state, options);
}
BENCHMARK(BM_PlanCycleVariant)
    ->ArgsProduct({{2, 4, 8, 16}, {0, 1, 2, 3}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// BM_PlanCycleDamping/h/d/k/a/l: BM_PlanCycleVariant/h/d/k with min_gain_ratio 10^-3 (a = 1,
// Ceres's min_relative_decrease) or 0 (a = 0, the default), at most l line-search trials.
void BM_PlanCycleDamping(benchmark::State& state) {
  PlannerOptions options = BenchOptions(static_cast<int>(state.range(0)));
  options.cycle.solver.damping = static_cast<DampingType>(state.range(1));
  options.cycle.solver.keep_damping = state.range(2) != 0;
  options.cycle.solver.min_gain_ratio = state.range(3) != 0 ? 1e-3 : 0.0;
  options.cycle.solver.line_search_steps = static_cast<int>(state.range(4));
  PlanCycle(state, options);
}
BENCHMARK(BM_PlanCycleDamping)
    ->ArgsProduct({{2, 4, 8, 16, 32}, {0, 1, 3}, {0, 1}, {0}, {0, 4}})
    ->Unit(benchmark::kMillisecond);

// BM_PlanCycleSolver/h/s/o: BM_PlanCycle with linear solver s (LinearSolverType) and variable
// ordering o (VariableOrdering).
void BM_PlanCycleSolver(benchmark::State& state) {
  PlannerOptions options = BenchOptions(static_cast<int>(state.range(0)));
  options.cycle.solver.linear_solver = static_cast<LinearSolverType>(state.range(1));
  options.cycle.solver.ordering = static_cast<VariableOrdering>(state.range(2));
  PlanCycle(state, options);
}
BENCHMARK(BM_PlanCycleSolver)
    ->ArgsProduct({{2, 8, 16}, {0}, {2}})
    ->ArgsProduct({{2, 8, 16}, {3}, {1}})
    ->Unit(benchmark::kMillisecond);

// BM_PlanCycleShape/h/o: BM_PlanCycle with o outer x (20 / o) inner iterations (o = 1: one
// solve of the first structure, no resizing): where the outer loop's cost comes from.
void BM_PlanCycleShape(benchmark::State& state) {
  PlannerOptions options = BenchOptions(static_cast<int>(state.range(0)));
  options.cycle.outer_iterations = static_cast<int>(state.range(1));
  options.cycle.inner_iterations = kIterations / static_cast<int>(state.range(1));
  PlanCycle(state, options);
}
BENCHMARK(BM_PlanCycleShape)
    ->ArgsProduct({{2, 4, 8, 16}, {1, 2, 4}})
    ->Unit(benchmark::kMillisecond);

// BM_PlanCycleCache/h/c: BM_PlanCycle with a structure cache of c slots (1: only an
// identical consecutive rebuild is reused; every length change is a full Build + Analyze).
void BM_PlanCycleCache(benchmark::State& state) {
  PlannerOptions options = BenchOptions(static_cast<int>(state.range(0)));
  options.cycle.solver.structure_cache_size = static_cast<int>(state.range(1));
  PlanCycle(state, options);
}
BENCHMARK(BM_PlanCycleCache)
    ->ArgsProduct({{2, 8, 16}, {1, 4}})
    ->Unit(benchmark::kMillisecond);

void BM_PlanCycleWarm(benchmark::State& state) {
  const int h = static_cast<int>(state.range(0));
  scenarios::Scene s = scenarios::StandardProblem(h);
  CooperativePlanner planner(scenarios::DiffDriveRobot(), BenchOptions(h), &kClock);
  Time stamp = Time::FromSeconds(100.0);
  PlannerInput in = s.Input(stamp);
  for (int k = 0; k < 5; ++k) planner.Plan(in);
  long iterations = 0;
  long cycles = 0;
  for (auto _ : state) {
    stamp = stamp + Duration::FromMilliseconds(1.0);
    in.stamp = stamp;
    const PlannerOutput out = planner.Plan(in);
    iterations += out.lm_iterations;
    ++cycles;
  }
  state.counters["lm_iterations"] = static_cast<double>(iterations) / std::max(cycles, 1L);
  state.counters["poses"] = planner.bands().num_poses();
  state.counters["duration_s"] = planner.bands().duration_s();
}
BENCHMARK(BM_PlanCycleWarm)->DenseRange(0, 2)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond);

// P(h)'s problem as the first outer iteration of a fresh cycle sees it: bands initialised,
// blocks as CyclePlanner::RebuildProblem adds them, every term of CooperativeTerms.
struct FixedProblem {
  explicit FixedProblem(int h) : FixedProblem(h, BenchOptions(h)) {}
  FixedProblem(int h, const PlannerOptions& options)
      : scene(scenarios::StandardProblem(h)),
        input(scene.Input()),
        planner(scenarios::DiffDriveRobot(), options, &kClock),
        bands(planner.options().cycle.max_humans_in_band + 1, planner.options().cycle.max_poses),
        initial(bands.max_agents(), bands.max_poses()) {
    planner.Plan(input);  // the local goal and path, the robot profile's options
    const PlannerOptions& o = planner.options();
    CooperativeTermsOptions to;
    to.obstacles_per_pose = o.obstacles_per_pose;
    to.moving_obstacles_per_pose = o.moving_obstacles_per_pose;
    to.human_pair_relevance_m = o.human_pair_relevance_m;
    to.human_pair_hysteresis_m = o.human_pair_hysteresis_m;
    to.human_pair_curvature = o.human_pair_curvature;
    to.human_band_scale = o.effort_ratio;  // robot_takes_load
    terms = std::make_unique<CooperativeTerms>(o.terms, to, bands.max_agents(), bands.max_poses());
    local_path.assign(planner.local_path().begin(), planner.local_path().end());
    bands.InitializeRobot(input.robot_pose_in_map, planner.local_goal(), o.cycle.cruise_speed_mps,
                          o.cycle.dt_ref_s, o.cycle.min_poses);
    const int k = std::min(h, o.cycle.max_humans_in_band);
    bands.SetNumHumans(k);
    for (int a = 1; a <= k; ++a) {
      const PlannerHuman& human = scene.humans[a - 1];
      bands.InitializeHuman(a, human.pose_in_map, human.predicted_path, o.cycle.human_horizon_s);
      ids.push_back(static_cast<int64_t>(human.id));
    }
    const int n = bands.num_poses();
    pose_blocks.assign(static_cast<size_t>(bands.max_agents()) * bands.max_poses(), -1);
    for (int i = 0; i + 1 < n; ++i) {
      dt_blocks.push_back(problem.AddTimeBlock(bands.dt(i), {-1, i}, o.cycle.min_dt_s));
    }
    for (int a = 0; a < bands.num_agents(); ++a) {
      for (int i = 0; i < n; ++i) {
        pose_blocks[static_cast<size_t>(a) * bands.max_poses() + i] =
            problem.AddPoseBlock(bands.pose(a, i), {a, i});
      }
      problem.SetFixed(pose_blocks[static_cast<size_t>(a) * bands.max_poses()], true);
    }
    problem.SetFixed(pose_blocks[n - 1], true);
    BandGraph graph(bands, ids, pose_blocks, dt_blocks, WeightScaleFor(o.cycle.effort_sharing));
    CooperativeCycleData data;
    data.robot_velocity_in_base = input.robot_velocity_in_base;
    data.goal_speed_mps = o.cycle.cruise_speed_mps;
    data.local_path_in_map = local_path;
    data.obstacles_in_map = input.obstacles_in_map;
    data.humans = scene.humans;
    terms->SetCycleData(data);
    terms->AddTerms(graph, problem);
    terms->Update(CycleInput{}, graph);
    initial = bands;
  }
  void Restore() { bands = initial; }  // same capacity: the blocks' pointers stay valid

  scenarios::Scene scene;
  PlannerInput input;
  CooperativePlanner planner;
  BandSet bands;
  BandSet initial;
  std::unique_ptr<CooperativeTerms> terms;
  std::vector<Vec2> local_path;
  std::vector<int64_t> ids;
  std::vector<Problem::BlockId> pose_blocks;
  std::vector<Problem::BlockId> dt_blocks;
  Problem problem;
};

SolverOptions FixedSolveOptions() {
  SolverOptions options = PlannerOptions{}.cycle.solver;
  options.max_iterations = kIterations;
  options.gradient_tolerance = 0.0;
  options.step_tolerance = 0.0;
  options.relative_cost_tolerance = 0.0;
  return options;
}

void PlanSolve(benchmark::State& state, FixedProblem& fp, const SolverOptions& options);

// BM_PlanSolveGain/h/e/d/a/l: BM_PlanSolve/h/e/d/-1 with min_gain_ratio 10^-3 (a = 1) or 0,
// and at most l line-search trials per step (0: none).
void BM_PlanSolveGain(benchmark::State& state) {
  FixedProblem fp(static_cast<int>(state.range(0)));
  SolverOptions options = FixedSolveOptions();
  options.initial_damping_factor = std::pow(10.0, -static_cast<double>(state.range(1)));
  options.damping = static_cast<DampingType>(state.range(2));
  options.min_gain_ratio = state.range(3) != 0 ? 1e-3 : 0.0;
  options.line_search_steps = static_cast<int>(state.range(4));
  PlanSolve(state, fp, options);
}
BENCHMARK(BM_PlanSolveGain)
    ->ArgsProduct({{1, 2, 4, 8, 16, 32}, {4, 8}, {0, 1, 3}, {0, 1}, {0, 4}})
    ->Unit(benchmark::kMillisecond);

// BM_PlanSolveQuantile/h/q/r/l: BM_PlanSolve/h/4/0/-1 with initial_damping_quantile q / 100
// (100: max diag(H), the default), initial_damping_outlier_ratio r and at most l line-search
// trials per step (0: none), on more crowd sizes
// than BM_PlanSolve (3-28 people: P(h) for other h is another start, a check that a damping
// choice does not fit five instances only; BM_PlanCycleCeres has the same h).
void BM_PlanSolveQuantile(benchmark::State& state) {
  FixedProblem fp(static_cast<int>(state.range(0)));
  SolverOptions options = FixedSolveOptions();
  options.initial_damping_quantile = static_cast<double>(state.range(1)) / 100.0;
  options.initial_damping_outlier_ratio = static_cast<double>(state.range(2));
  options.line_search_steps = static_cast<int>(state.range(3));
  PlanSolve(state, fp, options);
}
BENCHMARK(BM_PlanSolveQuantile)
    ->ArgsProduct({{2, 3, 4, 6, 8, 10, 12, 16, 20, 24, 28, 32}, {100, 99, 95}, {10}, {0, 4}})
    ->ArgsProduct({{2, 3, 4, 6, 8, 10, 12, 16, 20, 24, 28, 32}, {95}, {1}, {0}})
    ->Unit(benchmark::kMillisecond);

void BM_PlanSolve(benchmark::State& state) {
  FixedProblem fp(static_cast<int>(state.range(0)));
  SolverOptions options = FixedSolveOptions();
  // Second argument: -log10 of the initial damping factor tau (4 = the solver's default).
  options.initial_damping_factor = std::pow(10.0, -static_cast<double>(state.range(1)));
  // Third argument: 0 identity damping (mu0 = tau max diag H), 1 Marquardt's diag(H), 2 hybrid.
  options.damping = static_cast<DampingType>(state.range(2));
  // Fourth argument: the linear solver (LinearSolverType), -1 the default (envelope LDLT).
  if (state.range(3) >= 0) options.linear_solver = static_cast<LinearSolverType>(state.range(3));
  PlanSolve(state, fp, options);
}

// BM_PlanSolvePairs/h/r/o: BM_PlanSolve/h/4/0/-1 with human_pair_relevance_m = r / 10 (r = 0:
// only pairs whose bands already touch; 10, the default) and the ordering o (1 time-major,
// 2 block AMD): what the human-human pairs cost the factorisation with each order (counters
// human_pairs, l_nnz).
void BM_PlanSolvePairs(benchmark::State& state) {
  const int h = static_cast<int>(state.range(0));
  PlannerOptions planner_options = BenchOptions(h);
  planner_options.human_pair_relevance_m = static_cast<double>(state.range(1)) / 10.0;
  FixedProblem fp(h, planner_options);
  SolverOptions options = FixedSolveOptions();
  options.ordering = static_cast<VariableOrdering>(state.range(2));
  if (options.ordering != VariableOrdering::kTimeMajor) {
    options.linear_solver = LinearSolverType::kEigenSimplicialLdlt;  // the envelope needs a band
  }
  PlanSolve(state, fp, options);
}
BENCHMARK(BM_PlanSolvePairs)
    ->ArgsProduct({{8, 16, 32}, {0, 5, 10}, {1, 2}})
    ->Unit(benchmark::kMillisecond);

// BM_PlanSolveOrdering/h/o/s: BM_PlanSolve/h/4/0 with the variable ordering o
// (VariableOrdering: 1 time-major, 2 block AMD, 3 METIS, 4 CHOLMOD nested dissection, 5 CAMD
// with the intervals last) and the linear solver s (LinearSolverType).
void BM_PlanSolveOrdering(benchmark::State& state) {
  FixedProblem fp(static_cast<int>(state.range(0)));
  SolverOptions options = FixedSolveOptions();
  options.ordering = static_cast<VariableOrdering>(state.range(1));
  options.linear_solver = static_cast<LinearSolverType>(state.range(2));
  PlanSolve(state, fp, options);
}
BENCHMARK(BM_PlanSolveOrdering)
    ->ArgsProduct({{2, 8, 16, 32}, {1, 2, 3, 4, 5}, {0, 2, 3}})
    ->Unit(benchmark::kMillisecond);

void PlanSolve(benchmark::State& state, FixedProblem& fp, const SolverOptions& options) {
  LevenbergMarquardt lm(options);
  SolverSummary summary;
  double linear = 0.0;
  double total = 0.0;
  long iterations = 0;
  for (auto _ : state) {
    fp.Restore();
    lm.ResetDamping();  // every repetition from the same start, as Ceres
    summary = lm.Solve(fp.problem, kClock, Duration::Max());
    linear += summary.linear_solver_time.Seconds();
    total += summary.elapsed.Seconds();
    iterations += summary.iterations;
  }
  state.counters["lm_iterations"] = summary.iterations;
  state.counters["accepted_steps"] = summary.accepted_steps;
  state.counters["line_search_trials"] = summary.line_search_trials;
  state.counters["final_cost"] = summary.final_cost;
  state.counters["initial_cost"] = summary.initial_cost;
  state.counters["ms_per_iteration"] = 1e3 * total / std::max(iterations, 1L);
  state.counters["linear_share"] = total > 0.0 ? linear / total : 0.0;
  state.counters["poses"] = fp.bands.num_poses();
  state.counters["h_nnz"] = lm.normal_equations().pattern().nnz();
  state.counters["human_pairs"] = fp.terms->num_human_pairs();
  state.counters["l_nnz"] = lm.linear_solver().factor_nonzeros();
  state.counters["people_first"] =
      lm.normal_equations().resolved_ordering() == VariableOrdering::kPeopleFirst ? 1.0 : 0.0;
  state.counters["work_time_major"] = lm.normal_equations().time_major_work();
  state.counters["work_people_first"] = lm.normal_equations().people_first_work();
}

// A term of ours as a ceres::CostFunction. Ceres does not accept the same parameter block twice
// in one residual (the six-block social terms read the shared dt_i for both agents), so the
// wrapper takes each distinct block once and sums the Jacobians of repeated ones.
class TermCost final : public ceres::CostFunction {
 public:
  TermCost(const Term* term, double weight, std::span<const Problem::BlockId> blocks,
           const Problem& problem, std::vector<double*>* parameters)
      : term_(term), sqrt_weight_(std::sqrt(weight)), num_blocks_(term->num_blocks()) {
    set_num_residuals(term->residual_dim());
    for (int k = 0; k < num_blocks_; ++k) {
      int u = 0;
      while (u < static_cast<int>(unique_.size()) && unique_[u] != blocks[k]) ++u;
      if (u == static_cast<int>(unique_.size())) {
        unique_.push_back(blocks[k]);
        mutable_parameter_block_sizes()->push_back(problem.block(blocks[k]).size);
        parameters->push_back(problem.block(blocks[k]).values);
      }
      map_[k] = u;
      sizes_[k] = problem.block(blocks[k]).size;
    }
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* params[Problem::kMaxBlocksPerTerm];
    double* jac[Problem::kMaxBlocksPerTerm];
    double scratch[Problem::kMaxBlocksPerTerm * 9];
    const int nr = num_residuals();
    for (int k = 0; k < num_blocks_; ++k) {
      params[k] = parameters[map_[k]];
      jac[k] = jacobians != nullptr && jacobians[map_[k]] != nullptr ? scratch + 9 * k : nullptr;
    }
    if (!term_->Evaluate(params, residuals, jacobians != nullptr ? jac : nullptr)) return false;
    for (int i = 0; i < nr; ++i) residuals[i] *= sqrt_weight_;
    if (jacobians == nullptr) return true;
    for (size_t u = 0; u < unique_.size(); ++u) {
      if (jacobians[u] == nullptr) continue;
      std::fill(jacobians[u], jacobians[u] + nr * parameter_block_sizes()[u], 0.0);
    }
    for (int k = 0; k < num_blocks_; ++k) {
      if (jac[k] == nullptr) continue;
      double* out = jacobians[map_[k]];
      for (int e = 0; e < nr * sizes_[k]; ++e) out[e] += sqrt_weight_ * jac[k][e];
    }
    return true;
  }

 private:
  const Term* term_;
  double sqrt_weight_;
  int num_blocks_;
  std::vector<Problem::BlockId> unique_;
  int map_[Problem::kMaxBlocksPerTerm] = {};
  int sizes_[Problem::kMaxBlocksPerTerm] = {};
};

void BM_PlanCycleCeres(benchmark::State& state) {
  FixedProblem fp(static_cast<int>(state.range(0)));
  ceres::Problem problem;
  const Problem& ours = fp.problem;
  for (int b = 0; b < ours.num_blocks(); ++b) {
    const Problem::Block& block = ours.block(b);
    problem.AddParameterBlock(block.values, block.size);
  }
  for (Problem::TermId t = 0; t < ours.num_terms(); ++t) {
    const double w = ours.weight(t);
    if (w == 0.0) continue;  // contributes nothing (our assembly skips it as well)
    std::vector<double*> parameters;
    auto* cost = new TermCost(ours.term(t).term, w, ours.term_blocks(t), ours, &parameters);
    problem.AddResidualBlock(cost, nullptr, parameters);
  }
  for (int b = 0; b < ours.num_blocks(); ++b) {
    const Problem::Block& block = ours.block(b);
    if (!problem.HasParameterBlock(block.values)) continue;
    if (block.fixed) {
      problem.SetParameterBlockConstant(block.values);
    } else if (block.size == 1 && std::isfinite(block.min_value)) {
      problem.SetParameterLowerBound(block.values, 0, block.min_value);
    }
  }
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.num_threads = 1;
  options.max_num_iterations = kIterations;
  options.function_tolerance = 0.0;
  options.gradient_tolerance = 0.0;
  options.parameter_tolerance = 0.0;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  double linear = 0.0;
  double total = 0.0;
  long iterations = 0;
  for (auto _ : state) {
    fp.Restore();
    ceres::Solve(options, &problem, &summary);
    linear += summary.linear_solver_time_in_seconds;
    total += summary.total_time_in_seconds;
    iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
  }
  state.counters["lm_iterations"] = summary.num_successful_steps + summary.num_unsuccessful_steps;
  state.counters["accepted_steps"] = summary.num_successful_steps;
  state.counters["final_cost"] = 2.0 * summary.final_cost;  // Ceres: 1/2 sum r^2
  state.counters["initial_cost"] = 2.0 * summary.initial_cost;
  state.counters["ms_per_iteration"] = 1e3 * total / std::max(iterations, 1L);
  state.counters["linear_share"] = total > 0.0 ? linear / total : 0.0;
}

BENCHMARK(BM_PlanSolve)
    ->ArgsProduct({{0, 1, 2, 4, 8, 16, 32}, {4, 8}, {0, 1, 2, 3}, {-1}})
    ->ArgsProduct({{8, 16, 32}, {4}, {0}, {1, 2}})
    ->Unit(benchmark::kMillisecond);
// The linear-system variants of BM_PlanCycleCurvature / BM_PlanSolveCurvature (mode m):
//   0 the default before 2026-12-17 (human-human curvature full, time-major, envelope LDLT)
//   1 human-human curvature within each person, people-first order, envelope LDLT
//   2 ... people-first order, CHOLMOD supernodal
//   3 ... block AMD, CHOLMOD simplicial
//   4 ... block AMD, Eigen's simplicial LDLT
//   5 full curvature, people-first order, envelope LDLT (the order alone)
//   6 the order chosen by estimated envelope work (time-major or people-first), the
//     human-human curvature within each person where the order is people-first (exact on
//     time-major), envelope LDLT: the shipped default
void ApplyCurvatureMode(int mode, PlannerOptions* planner, SolverOptions* solver) {
  using C = Problem::Curvature;
  struct Variant {
    C curvature;
    VariableOrdering ordering;
    LinearSolverType linear_solver;
  };
  static constexpr Variant kVariants[] = {
      {C::kFull, VariableOrdering::kTimeMajor, LinearSolverType::kEnvelopeLdlt},
      {C::kWithinAgent, VariableOrdering::kPeopleFirst, LinearSolverType::kEnvelopeLdlt},
      {C::kWithinAgent, VariableOrdering::kPeopleFirst, LinearSolverType::kCholmodSupernodal},
      {C::kWithinAgent, VariableOrdering::kAmd, LinearSolverType::kCholmodSimplicial},
      {C::kWithinAgent, VariableOrdering::kAmd, LinearSolverType::kEigenSimplicialLdlt},
      {C::kFull, VariableOrdering::kPeopleFirst, LinearSolverType::kEnvelopeLdlt},
      {C::kWithinAgentWhenSeparated, VariableOrdering::kAuto, LinearSolverType::kEnvelopeLdlt},
  };
  const Variant& v = kVariants[mode];
  planner->human_pair_curvature = v.curvature;
  solver->ordering = v.ordering;
  solver->linear_solver = v.linear_solver;
}

// BM_PlanCycleCurvature/h/m: BM_PlanCycle/h with the linear-system variant m (above).
void BM_PlanCycleCurvature(benchmark::State& state) {
  PlannerOptions options = BenchOptions(static_cast<int>(state.range(0)));
  ApplyCurvatureMode(static_cast<int>(state.range(1)), &options, &options.cycle.solver);
  PlanCycle(state, options);
}
BENCHMARK(BM_PlanCycleCurvature)
    ->ArgsProduct({{2, 8, 16, 32}, {0, 1, 2, 3, 4, 5, 6}})
    ->Unit(benchmark::kMillisecond);

// BM_PlanSolveCurvature/h/m: BM_PlanSolve/h/4/0/-1 (20 fixed iterations) with the variant m.
void BM_PlanSolveCurvature(benchmark::State& state) {
  const int h = static_cast<int>(state.range(0));
  PlannerOptions planner_options = BenchOptions(h);
  SolverOptions options = FixedSolveOptions();
  ApplyCurvatureMode(static_cast<int>(state.range(1)), &planner_options, &options);
  FixedProblem fp(h, planner_options);
  PlanSolve(state, fp, options);
}
BENCHMARK(BM_PlanSolveCurvature)
    ->ArgsProduct({{2, 8, 16, 32}, {0, 1, 2, 3, 4, 5, 6}})
    ->Unit(benchmark::kMillisecond);
// The standard sizes, then the other crowd sizes of BM_PlanSolveQuantile.
BENCHMARK(BM_PlanCycleCeres)
    ->DenseRange(0, 2)
    ->Arg(4)
    ->Arg(8)
    ->Arg(16)
    ->Arg(32)
    ->Arg(3)
    ->Arg(6)
    ->Arg(10)
    ->Arg(12)
    ->Arg(20)
    ->Arg(24)
    ->Arg(28)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace coopnav::planner::bench
