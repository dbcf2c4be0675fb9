// coopnav sim --scenario FILE --planner P --seed N --out DIR: one simulated run of a scenario
// (config/scenarios/, docs/scenarios.md). Lockstep by default (the daemon's Navigator stepped in
// process on simulated time, deterministic); --realtime runs it in real time over DDS against a
// separate coopnavd. Writes DIR/metrics.json, DIR/run.svg and DIR/run.png (tools/report) and
// prints the metrics.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "tools/coopnav/sim_output.h"
#include "tools/coopnav/sim_recorder.h"
#include "tools/coopnav/subcommand.h"
#include "tools/sim/dds_run.h"
#include "tools/sim/lockstep.h"
#include "tools/sim/scenario.h"

namespace coopnav::tools {
namespace {

struct SimArgs {
  std::string scenario;
  std::string planner = "cooperative";
  uint64_t seed = 1;
  std::string out = "out/sim";
  std::string config = "config/coopnavd.yaml";
  bool realtime = false;
  int domain = -1;
  bool quiet = false;
  bool verbose = false;
  std::string record;
};

int RunSim(const SimArgs& a) {
  sim::Scenario scenario;
  std::string error;
  if (!sim::LoadScenario(a.scenario, &scenario, &error)) {
    std::fprintf(stderr, "coopnav sim: %s\n", error.c_str());
    return 2;
  }
  sim::PlannerKind kind;
  if (!sim::ParsePlannerKind(a.planner, &kind)) {
    std::fprintf(stderr, "coopnav sim: unknown planner '%s'\n", a.planner.c_str());
    return 2;
  }
  if (a.realtime && kind != sim::PlannerKind::kCooperative) {
    std::fprintf(stderr,
                 "coopnav sim: --realtime drives a separate coopnavd (its configuration decides "
                 "the planner); use --planner cooperative\n");
    return 2;
  }
  auto progress = [&](double t) {
    if (!a.quiet) {
      std::fprintf(stderr, "\r%s %s seed %llu: %.0f / %.0f s simulated", scenario.name.c_str(),
                   a.planner.c_str(), static_cast<unsigned long long>(a.seed), t,
                   scenario.time_limit_s);
    }
  };
  SimRecorder recorder;
  if (!a.record.empty() && !recorder.Open(a.record, &error)) {
    std::fprintf(stderr, "coopnav sim: %s\n", error.c_str());
    return 1;
  }
  if (!a.record.empty() && kind == sim::PlannerKind::kSocialForce) {
    std::fprintf(stderr, "coopnav sim: --record needs a navigator (not --planner social-force)\n");
    return 2;
  }
  sim::MessageSink* sink = a.record.empty() ? nullptr : &recorder;
  sim::RunResult result;
  bool ok = false;
  if (a.realtime) {
    sim::RealtimeOptions o;
    o.config_path = a.config;
    o.domain_id = a.domain;
    o.seed = a.seed;
    o.on_second = progress;
    o.sink = sink;
    if (!a.quiet) std::fprintf(stderr, "waiting for coopnavd on DDS ...\n");
    ok = sim::RunRealtime(scenario, o, &result, &error);
  } else {
    sim::LockstepOptions o;
    o.config_path = a.config;
    o.planner = kind;
    o.seed = a.seed;
    o.on_second = progress;
    o.sink = sink;
    if (a.verbose) {
      o.on_status = [](double t, const PlannerStatusMsg& st) {
        std::fprintf(stderr, "\n%6.2f s: state %d cycle status %d (%.1f ms, %u it): %s", t,
                     static_cast<int>(st.state), st.cycle_status, st.cycle_time_ms, st.iterations,
                     st.reason.c_str());
      };
    }
    ok = sim::RunLockstep(scenario, o, &result, &error);
  }
  if (!a.quiet) std::fprintf(stderr, "\n");
  if (!ok) {
    std::fprintf(stderr, "coopnav sim: %s\n", error.c_str());
    return 1;
  }
  if (!a.record.empty()) {
    if (!recorder.Close(&error)) {
      std::fprintf(stderr, "coopnav sim: %s: %s\n", a.record.c_str(), error.c_str());
      return 1;
    }
    std::printf("recorded %llu messages to %s\n",
                static_cast<unsigned long long>(recorder.messages()), a.record.c_str());
  }
  report::Metrics metrics;
  if (!WriteRunOutputs(result.log, a.out, /*pictures=*/true, &metrics, &error)) {
    std::fprintf(stderr, "coopnav sim: %s\n", error.c_str());
    return 1;
  }
  std::printf("%s", FormatRunTable(metrics, result).c_str());
  std::printf("wrote %s/metrics.json, %s/run.svg and %s/run.png\n", a.out.c_str(), a.out.c_str(),
              a.out.c_str());
  return 0;
}

RunFn SetupSim(CLI::App* app) {
  auto a = std::make_shared<SimArgs>();
  app->add_option("--scenario", a->scenario, "scenario file (config/scenarios/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("--planner", a->planner, "who drives the robot")
      ->check(CLI::IsMember({"cooperative", "reactive", "social-force"}))
      ->capture_default_str();
  app->add_option("--seed", a->seed, "randomisation seed of the scenario")->capture_default_str();
  app->add_option("--out", a->out, "output directory (metrics.json, run.svg, run.png)")
      ->capture_default_str();
  app->add_option("--config", a->config, "coopnavd configuration (the planner's, unchanged)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  app->add_flag("--realtime", a->realtime,
                "real time over DDS: publish the robot's topics and follow a separate coopnavd's "
                "cmd_vel");
  app->add_option("--domain", a->domain, "--realtime: DDS domain (default: the configuration's)")
      ->check(CLI::Range(0, 232));
  app->add_option("--record", a->record,
                  "also write the run's topics (sensors, goal, map, cmd_vel, local plan) to MCAP");
  app->add_flag("--quiet", a->quiet, "no progress on stderr");
  app->add_flag("--verbose", a->verbose, "lockstep: print the navigator's status messages");
  return [a] { return RunSim(*a); };
}

}  // namespace

COOPNAV_SUBCOMMAND("sim",
                   "Simulate a scenario (lockstep or over DDS) and write metrics and pictures",
                   SetupSim);

}  // namespace coopnav::tools
