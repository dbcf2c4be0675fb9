// coopnav eval --scenarios GLOB --planners LIST --seeds N --out DIR: a batch of lockstep runs
// (every scenario x planner x seed 1..N), with a progress bar on stderr. Writes
// DIR/<scenario>/<planner>/seed_<n>/metrics.json for every run, the pictures of the first seed
// (DIR/<scenario>/<planner>/seed_1/run.{svg,png}), and DIR/summary.csv + DIR/summary.md
// (tools/report). Runs are sequential in one process: OMPL's random generator is process-wide,
// so a batch is reproducible as a whole (same command, same numbers); a single run is
// reproduced exactly by `coopnav sim` with its seed.
#include <glob.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "tools/coopnav/common_options.h"
#include "tools/coopnav/sim_output.h"
#include "tools/coopnav/subcommand.h"
#include "tools/report/summary.h"
#include "tools/sim/lockstep.h"
#include "tools/sim/scenario.h"

namespace coopnav::tools {
namespace {

struct EvalArgs {
  std::vector<std::string> scenarios{"config/scenarios/*.yaml"};
  std::vector<std::string> planners{"cooperative,reactive,social-force"};
  int seeds = 5;
  std::string out = "out/eval";
  std::string config = "config/coopnavd.yaml";
};

std::vector<std::string> Expand(const std::vector<std::string>& patterns) {
  std::vector<std::string> files;
  for (const std::string& p : SplitList(patterns)) {
    glob_t g{};
    if (glob(p.c_str(), 0, nullptr, &g) == 0) {
      for (size_t i = 0; i < g.gl_pathc; ++i) files.emplace_back(g.gl_pathv[i]);
    }
    globfree(&g);
  }
  return files;
}

void Progress(size_t done, size_t total, const std::string& what, double elapsed_s) {
  constexpr int kWidth = 30;
  const int filled = total == 0 ? kWidth : static_cast<int>(kWidth * done / total);
  const double eta = done == 0 ? 0.0 : elapsed_s / static_cast<double>(done) * (total - done);
  std::fprintf(stderr, "\r[%s%s] %zu/%zu  %-40.40s  eta %4.0f s", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), done, total, what.c_str(), eta);
}

int RunEval(const EvalArgs& a) {
  const std::vector<std::string> files = Expand(a.scenarios);
  if (files.empty()) {
    std::fprintf(stderr, "coopnav eval: no scenario file matches\n");
    return 2;
  }
  std::vector<sim::Scenario> scenarios;
  for (const std::string& f : files) {
    sim::Scenario s;
    std::string error;
    if (!sim::LoadScenario(f, &s, &error)) {
      std::fprintf(stderr, "coopnav eval: %s\n", error.c_str());
      return 2;
    }
    scenarios.push_back(std::move(s));
  }
  std::vector<sim::PlannerKind> planners;
  for (const std::string& name : SplitList(a.planners)) {
    sim::PlannerKind k;
    if (!sim::ParsePlannerKind(name, &k)) {
      std::fprintf(stderr, "coopnav eval: unknown planner '%s'\n", name.c_str());
      return 2;
    }
    planners.push_back(k);
  }
  const size_t total = scenarios.size() * planners.size() * static_cast<size_t>(a.seeds);
  std::vector<report::Metrics> runs;
  runs.reserve(total);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  size_t done = 0;
  for (const sim::Scenario& s : scenarios) {
    for (sim::PlannerKind k : planners) {
      for (int seed = 1; seed <= a.seeds; ++seed) {
        const std::string what = s.name + " " + sim::ToString(k) + " seed " + std::to_string(seed);
        Progress(done, total, what, elapsed());
        sim::LockstepOptions o;
        o.config_path = a.config;
        o.planner = k;
        o.seed = static_cast<uint64_t>(seed);
        sim::RunResult result;
        std::string error;
        if (!sim::RunLockstep(s, o, &result, &error)) {
          std::fprintf(stderr, "\ncoopnav eval: %s: %s\n", what.c_str(), error.c_str());
          return 1;
        }
        const std::string dir =
            a.out + "/" + s.name + "/" + sim::ToString(k) + "/seed_" + std::to_string(seed);
        report::Metrics m;
        if (!WriteRunOutputs(result.log, dir, /*pictures=*/seed == 1, &m, &error)) {
          std::fprintf(stderr, "\ncoopnav eval: %s\n", error.c_str());
          return 1;
        }
        runs.push_back(m);
        ++done;
      }
    }
  }
  Progress(done, total, "done", elapsed());
  std::fprintf(stderr, "\n");
  std::string error;
  if (!report::WriteSummary(runs, a.out + "/summary.csv", a.out + "/summary.md", &error)) {
    std::fprintf(stderr, "coopnav eval: %s\n", error.c_str());
    return 1;
  }
  std::printf(
      "%zu runs in %.0f s; wrote %s/summary.csv, %s/summary.md and the pictures of seed 1 "
      "(%s/<scenario>/<planner>/seed_1/run.png)\n",
      runs.size(), elapsed(), a.out.c_str(), a.out.c_str(), a.out.c_str());
  return 0;
}

RunFn SetupEval(CLI::App* app) {
  auto a = std::make_shared<EvalArgs>();
  app->add_option("--scenarios", a->scenarios, "scenario files or globs (comma separated)")
      ->capture_default_str();
  app->add_option("--planners", a->planners,
                  "cooperative, reactive, social-force (comma separated)")
      ->capture_default_str();
  app->add_option("--seeds", a->seeds, "seeds 1..N per scenario and planner")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app->add_option("--out", a->out, "output directory")->capture_default_str();
  app->add_option("--config", a->config, "coopnavd configuration")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  return [a] { return RunEval(*a); };
}

}  // namespace

COOPNAV_SUBCOMMAND("eval", "Batch of lockstep simulations with a summary (CSV, Markdown, pictures)",
                   SetupEval);

}  // namespace coopnav::tools
