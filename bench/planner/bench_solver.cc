// Solver benchmarks on the TEB-shaped problem (teb_shaped_problem.h):
//   BM_LinearSolve/solver/ordering/reuse/humans: one factorisation + solve of the damped normal
//     equations (reuse = 0 redoes the symbolic analysis every time, as a rebuild-per-iteration
//     solver does). ordering 3 = agent-major input with CHOLMOD's own AMD (CHOLMOD only).
//   BM_SolveStandIn/solver/ordering/humans/hposes: a full 5-iteration LM solve from the same
//     start; counters report the time per LM iteration and the linear solver's share.
//   BM_StructureRebuild/humans/hposes: pattern + block AMD + symbolic analysis after a
//     structure change (default solver).
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "bench/planner/teb_shaped_problem.h"
#include "planner/solver/levenberg_marquardt.h"
#include "planner/solver/linear_solver.h"
#include "planner/solver/normal_equations.h"

namespace coopnav::planner::bench {
namespace {

constexpr int kPoses = 60;

void BM_LinearSolve(benchmark::State& state) {
  const auto type = static_cast<LinearSolverType>(state.range(0));
  const int ordering_arg = static_cast<int>(state.range(1));
  const bool reuse = state.range(2) != 0;
  const int humans = static_cast<int>(state.range(3));
  const bool human_human = state.range(4) != 0;
  const int human_poses = static_cast<int>(state.range(5));
  const bool cholmod_amd = ordering_arg == 3;
  const auto ordering =
      cholmod_amd ? VariableOrdering::kAgentMajor : static_cast<VariableOrdering>(ordering_arg);

  TebShapedProblem teb(humans, kPoses, human_human, human_poses);
  NormalEquations equations;
  equations.Build(teb.problem, ordering);
  double cost = 0.0;
  if (!equations.Assemble(teb.problem, &cost)) {
    state.SkipWithError("assembly failed");
    return;
  }
  auto solver = MakeLinearSolver(type, cholmod_amd);
  if (!solver->Analyze(equations.pattern())) {
    state.SkipWithError("analysis failed");
    return;
  }
  const int n = equations.num_variables();
  std::vector<double> rhs(equations.gradient(), equations.gradient() + n);
  std::vector<double> x(n);
  const double mu = 1e-3;
  for (auto _ : state) {
    if (!reuse) solver->Analyze(equations.pattern());
    const bool ok =
        solver->Factorize(equations.hessian_values(), mu) && solver->Solve(rhs.data(), x.data());
    if (!ok) {
      state.SkipWithError("factorisation failed");
      break;
    }
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["n"] = n;
  state.counters["nnz_H"] = equations.pattern().nnz();
  state.counters["nnz_L"] = solver->factor_nonzeros();
  state.SetLabel(std::string(ToString(type)) + "/" +
                 (cholmod_amd ? "cholmod_amd" : ToString(ordering)) +
                 (reuse ? "/reuse" : "/analyse_each"));
}

void LinearSolveArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"solver", "ordering", "reuse", "humans", "hh", "hposes"});
  for (int humans : {0, 2, 8, 16}) {
    for (int solver = 0; solver < 3; ++solver) {
      for (int ordering = 0; ordering < 4; ++ordering) {
        if (ordering == 3 && solver == 0) continue;  // Eigen: no own ordering (see linear_solver.h)
        // Agent-major fill is dense beyond a couple of humans (1.3 M factor entries at h = 8,
        // ~1 s per factorisation): measured up to h = 8, not beyond.
        if (ordering == 0 && humans > 8) continue;
        for (int reuse : {1, 0}) b->Args({solver, ordering, reuse, humans, 1, kPoses});
      }
    }
  }
  // Without human-human pairs (distance-gated in practice): symbolic reuse, all solvers.
  for (int humans : {2, 8, 16}) {
    for (int solver = 0; solver < 3; ++solver) {
      for (int ordering = 1; ordering < 3; ++ordering)
        b->Args({solver, ordering, 1, humans, 0, kPoses});
    }
  }
  // The standard problem: human bands over a 5 s prediction (17 poses at 0.3 s).
  for (int humans : {2, 8, 16, 32}) {
    for (int solver = 0; solver < 3; ++solver) {
      for (int ordering = 1; ordering < 3; ++ordering)
        b->Args({solver, ordering, 1, humans, 1, 17});
    }
  }
  b->Unit(benchmark::kMicrosecond);
}
BENCHMARK(BM_LinearSolve)->Apply(LinearSolveArgs);

void BM_SolveStandIn(benchmark::State& state) {
  SolverOptions options;
  options.linear_solver = static_cast<LinearSolverType>(state.range(0));
  options.ordering = static_cast<VariableOrdering>(state.range(1));
  options.max_iterations = 5;
  options.relative_cost_tolerance = 0.0;  // run the full 5 iterations
  options.step_tolerance = 0.0;
  options.gradient_tolerance = 0.0;
  const int humans = static_cast<int>(state.range(2));
  const int human_poses = static_cast<int>(state.range(3));
  TebShapedProblem teb(humans, kPoses, true, human_poses);
  LevenbergMarquardt lm(options);
  const SteadyClock clock;
  lm.Solve(teb.problem, clock, Duration::Max());  // builds pattern + symbolic analysis
  double iterations = 0.0;
  double linear_ns = 0.0;
  double total_ns = 0.0;
  double final_cost = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    teb.Reset();
    state.ResumeTiming();
    const SolverSummary summary = lm.Solve(teb.problem, clock, Duration::Max());
    iterations += summary.iterations;
    linear_ns += static_cast<double>(summary.linear_solver_time.ns);
    total_ns += static_cast<double>(summary.elapsed.ns);
    final_cost = summary.final_cost;
  }
  state.counters["us_per_lm_iteration"] = total_ns / std::max(iterations, 1.0) * 1e-3;
  state.counters["linear_share"] = linear_ns / std::max(total_ns, 1.0);
  state.counters["final_cost"] = final_cost;
  state.counters["n"] = lm.normal_equations().num_variables();
}

void SolveArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"solver", "ordering", "humans", "hposes"});
  for (int humans : {0, 2, 8, 16}) {
    for (int solver = 0; solver < 3; ++solver) {
      for (int ordering = 0; ordering < 3; ++ordering) {
        if (ordering == 0 && humans > 2) continue;  // dense fill, see LinearSolveArgs
        b->Args({solver, ordering, humans, kPoses});
      }
    }
  }
  for (int humans : {2, 8, 16, 32}) b->Args({0, 2, humans, 17});  // default solver, 5 s humans
  b->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_SolveStandIn)->Apply(SolveArgs);

// The price of a structure change (band resized or pruned, a human added or dropped): rebuild
// the graph, the pattern, the block AMD order and the symbolic factorisation.
void BM_StructureRebuild(benchmark::State& state) {
  const int humans = static_cast<int>(state.range(0));
  const int human_poses = static_cast<int>(state.range(1));
  TebShapedProblem teb(humans, kPoses, true, human_poses);
  NormalEquations equations;
  auto solver = MakeLinearSolver(LinearSolverType::kEigenSimplicialLdlt);
  for (auto _ : state) {
    equations.Build(teb.problem, VariableOrdering::kAmd);
    if (!solver->Analyze(equations.pattern())) {
      state.SkipWithError("analysis failed");
      break;
    }
    benchmark::DoNotOptimize(equations.pattern().col_ptr);
  }
  state.counters["n"] = equations.num_variables();
}
BENCHMARK(BM_StructureRebuild)
    ->ArgNames({"humans", "hposes"})
    ->Args({0, kPoses})
    ->Args({2, 17})
    ->Args({8, 17})
    ->Args({16, 17})
    ->Args({8, kPoses})
    ->Unit(benchmark::kMicrosecond);

// Google Benchmark's CSV reporter (1.7) writes its header from the first ReportRuns call and
// aborts when a later run has a counter that header lacks; this binary's families report
// different counters (BM_PlanCycle's are not BM_PlanSolve's), so any filter matching two of
// them aborted. Buffered, all runs reach it in one call at the end: one header with every
// counter, an empty field where a run lacks one. (CSVReporter is deprecated in 1.7 in favour
// of JSON, which has no such check; CSV is what the tables are pasted from.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
class BufferedCsvReporter final : public benchmark::CSVReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    runs_.insert(runs_.end(), runs.begin(), runs.end());
  }
  void Finalize() override {
    if (!runs_.empty()) benchmark::CSVReporter::ReportRuns(runs_);
    runs_.clear();
    benchmark::CSVReporter::Finalize();
  }

 private:
  std::vector<Run> runs_;
};
#pragma GCC diagnostic pop

}  // namespace
}  // namespace coopnav::planner::bench

// BENCHMARK_MAIN, except that --benchmark_format=csv uses BufferedCsvReporter (the file
// reporter of --benchmark_out_format=csv is still the library's).
int main(int argc, char** argv) {
  bool csv = false;
  for (int i = 1; i < argc; ++i) csv = csv || std::strcmp(argv[i], "--benchmark_format=csv") == 0;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (csv) {
    coopnav::planner::bench::BufferedCsvReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
  } else {
    benchmark::RunSpecifiedBenchmarks();
  }
  benchmark::Shutdown();
  return 0;
}
