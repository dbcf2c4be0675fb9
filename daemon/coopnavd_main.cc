// coopnavd: the cooperative navigation daemon.
//
// Threads, one job each:
//   main      configuration, DDS entities, READY, then waits for signals (sigtimedwait);
//   DDS       one WaitSet thread per reader (transport/), handing samples to mailboxes;
//   loop      the fixed-rate planning loop: drains the mailboxes, runs Navigator::Tick,
//             publishes the command, plans and status, pings the systemd watchdog;
//   global    the global planner worker (daemon/global_worker.h), never waited on.
#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <thread>

#include "common/mailbox.h"
#include "common/options.h"
#include "daemon/config_loader.h"
#include "daemon/fixed_rate_loop.h"
#include "daemon/loop_timing.h"
#include "daemon/malloc_policy.h"
#include "daemon/navigator.h"
#include "daemon/replay.h"
#include "daemon/runtime_parameters.h"
#include "daemon/signals.h"
#include "daemon/systemd_notify.h"
#include "daemon/watchdog_schedule.h"
#include "daemon/working_sleeper.h"
#include "global/ompl_log.h"
#include "transport/participant.h"
#include "transport/typed.h"

namespace coopnav::daemon {
namespace {

constexpr int kExitConfig = 2;
constexpr int kExitDds = 3;
// How often the waiting loop looks for new inputs: scans and tracks come at 10-40 Hz, so a
// few milliseconds keep the map current for the snapshot without busy-waiting.
constexpr Duration kInputPollPeriod = Duration::FromMilliseconds(5);
// Memory is only trimmed when the next tick is at least this far away (a trim took 1-2 ms).
constexpr Duration kTrimMinSlack = Duration::FromMilliseconds(20);

void SetUpRealtime(const LoopOptions& loop) {
  if (loop.cpu_affinity >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(loop.cpu_affinity, &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (rc != 0) {
      spdlog::warn("loop: cannot pin to CPU {}: {}; running unpinned", loop.cpu_affinity, std::strerror(rc));
    } else {
      spdlog::info("loop: pinned to CPU {}", loop.cpu_affinity);
    }
  }
  if (loop.realtime_priority > 0) {
    sched_param param{};
    param.sched_priority = loop.realtime_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc != 0) {
      spdlog::warn("loop: SCHED_FIFO priority {} not permitted ({}); running with normal "
                   "scheduling (grant CAP_SYS_NICE or LimitRTPRIO= in the unit; "
                   "loop.realtime_priority: 0 asks for none)",
                   loop.realtime_priority, std::strerror(rc));
    } else {
      spdlog::info("loop: SCHED_FIFO priority {}", loop.realtime_priority);
    }
  }
}

struct Endpoints {
  Endpoints(const transport::Participant& p, const TopicNames& t, const Clock* clock)
      : odom(p, t.odom, Opts(transport::TopicKind::kSensor, transport::Delivery::kLatest, clock)),
        scan(p, t.scan, Opts(transport::TopicKind::kSensor, transport::Delivery::kQueue, clock, 16)),
        tracks(p, t.human_tracks,
               Opts(transport::TopicKind::kSensor, transport::Delivery::kQueue, clock, 64)),
        human_paths(p, t.human_paths,
                    Opts(transport::TopicKind::kSensor, transport::Delivery::kQueue, clock, 8)),
        map(p, t.map, Opts(transport::TopicKind::kLatched, transport::Delivery::kLatest, clock)),
        goal(p, t.goal_pose, Opts(transport::TopicKind::kEvent, transport::Delivery::kQueue, clock, 8)),
        cancel(p, t.cancel, Opts(transport::TopicKind::kEvent, transport::Delivery::kQueue, clock, 8)),
        local_plan(p, t.local_plan, transport::TopicKind::kEvent),
        global_plan(p, t.global_plan, transport::TopicKind::kEvent),
        status(p, t.status, transport::TopicKind::kLatched) {
    if (t.cmd_vel_stamped) {
      cmd_stamped = std::make_unique<transport::Writer<TwistStampedMsg>>(p, t.cmd_vel,
                                                                        transport::TopicKind::kCommand);
    } else {
      cmd = std::make_unique<transport::Writer<TwistMsg>>(p, t.cmd_vel, transport::TopicKind::kCommand);
    }
  }

  static transport::ReaderOptions Opts(transport::TopicKind kind, transport::Delivery d,
                                       const Clock* clock, size_t capacity = 8) {
    transport::ReaderOptions o;
    o.kind = kind;
    o.delivery = d;
    o.queue_capacity = capacity;
    o.clock = clock;
    return o;
  }

  std::string Error() const {
    for (const std::string* e :
         {&odom.error(), &scan.error(), &tracks.error(), &human_paths.error(), &map.error(),
          &goal.error(), &cancel.error(), &local_plan.error(), &global_plan.error(),
          &status.error()}) {
      if (!e->empty()) return *e;
    }
    if (cmd && !cmd->ok()) return cmd->error();
    if (cmd_stamped && !cmd_stamped->ok()) return cmd_stamped->error();
    return "";
  }

  void PublishCommand(const Twist2D& v, Time stamp) {
    if (cmd) {
      cmd->Write(TwistMsg{v});
    } else {
      cmd_stamped->Write(TwistStampedMsg{Header{stamp, "base_link"}, v});
    }
  }

  transport::Reader<OdometryMsg> odom;
  transport::Reader<LaserScanMsg> scan;
  transport::Reader<TrackedHumansMsg> tracks;
  transport::Reader<CooperativePlanMsg> human_paths;
  transport::Reader<OccupancyGridMsg> map;
  transport::Reader<PoseStampedMsg> goal;
  transport::Reader<PoseStampedMsg> cancel;
  std::unique_ptr<transport::Writer<TwistMsg>> cmd;
  std::unique_ptr<transport::Writer<TwistStampedMsg>> cmd_stamped;
  transport::Writer<CooperativePlanMsg> local_plan;
  transport::Writer<PathMsg> global_plan;
  transport::Writer<PlannerStatusMsg> status;
};

// The planning loop thread's body.
void RunLoop(const NavigatorOptions& options, Endpoints& io, Navigator& nav, const Clock& stamps,
             const LatestValueMailbox<RuntimeParameters>& runtime, SystemdNotifier& notifier,
             std::atomic<bool>& stop, LoopTimingRecorder* timing) {
  SetUpRealtime(options.daemon.loop);
  SteadyClock steady;
  RealSleeper real_sleeper;
  uint64_t odom_seen = 0, map_seen = 0;
  transport::Received<OdometryMsg> odom;
  transport::Received<OccupancyGridMsg> map;
  // Perception work (scan insertion into the OctoMap, track filtering) is done as the inputs
  // arrive, while the loop waits for its next tick and right after each cycle's publication,
  // so that it is not between a cycle's input snapshot and its command. Odometry first: a scan
  // is placed with the pose at its stamp.
  auto feed_perception = [&] {
    if (io.odom.latest().CopyIfNewer(&odom_seen, &odom)) nav.OnOdometry(odom.msg, odom.arrival);
    while (auto s = io.scan.queue().TryPop()) nav.OnScan(s->msg, s->arrival);
    while (auto t = io.tracks.queue().TryPop()) nav.OnTrackedHumans(t->msg, t->arrival);
  };
  WorkingSleeper sleeper(&steady, &real_sleeper, kInputPollPeriod, feed_perception);
  FixedRateLoop loop(&steady, &sleeper, Duration::FromSeconds(1.0 / options.daemon.loop.rate_hz));
  uint64_t runtime_seen = 0;
  RuntimeParameters params;
  WatchdogSchedule watchdog(notifier.watchdog_ping_interval());  // on the steady clock
  uint64_t reported_overruns = 0;
  Time last_overrun_log;
  NavState last_state = NavState::kIdle;
  const Duration trim_period = Duration::FromSeconds(options.daemon.loop.memory_trim_period_s);
  Time next_trim = steady.Now() + trim_period;
  Duration longest_trim;
  while (!stop.load(std::memory_order_acquire)) {
    const FixedRateLoop::Tick tick = loop.WaitForNextTick();
    // The cycle's stamp is taken when its inputs are: the command's stamp says how old the data
    // it was computed from is (bench_daemon_process measures stamp -> arrival).
    const Time now = stamps.Now();
    CycleTiming* t = timing != nullptr ? timing->Begin() : nullptr;
    int64_t involuntary0 = 0, voluntary0 = 0;
    if (t != nullptr) {
      t->stamp_ns = now.ns;
      t->scheduled_ns = tick.scheduled.ns;
      t->woke_ns = sleeper.last_wake().ns;
      t->started_ns = tick.started.ns;
      t->stamped_ns = steady.Now().ns;
      LoopTimingRecorder::ContextSwitches(&involuntary0, &voluntary0);
    }
    // Run-time parameters change only here, between two cycles.
    if (runtime.CopyIfNewer(&runtime_seen, &params)) nav.ApplyRuntime(params);
    // One consistent snapshot of the inputs; no lock is held while planning. Scans are left
    // to feed_perception after the publication: one that arrived since the last poll (at most
    // kInputPollPeriod ago) is used from the next cycle on. Tracks are cheap to filter and
    // drained here, so the cycle knows every person heard of.
    if (io.map.latest().CopyIfNewer(&map_seen, &map)) nav.OnMap(map.msg);
    if (io.odom.latest().CopyIfNewer(&odom_seen, &odom)) nav.OnOdometry(odom.msg, odom.arrival);
    while (auto t = io.tracks.queue().TryPop()) nav.OnTrackedHumans(t->msg, t->arrival);
    while (auto h = io.human_paths.queue().TryPop()) nav.OnHumanPaths(h->msg, h->arrival);
    while (io.cancel.queue().TryPop()) nav.OnCancel();
    while (auto g = io.goal.queue().TryPop()) nav.OnGoal(g->msg);

    if (t != nullptr) t->snapshot_ns = steady.Now().ns;
    const TickOutput& out = nav.TickCommand(now);
    if (t != nullptr) t->command_ns = steady.Now().ns;
    io.PublishCommand(out.command, now);  // first: the robot waits for nothing else
    if (t != nullptr) {
      t->published_ns = steady.Now().ns;
      int64_t involuntary1 = 0, voluntary1 = 0;
      LoopTimingRecorder::ContextSwitches(&involuntary1, &voluntary1);
      t->involuntary_switches = static_cast<int32_t>(involuntary1 - involuntary0);
      t->voluntary_switches = static_cast<int32_t>(voluntary1 - voluntary0);
      t->before_plan_ns = out.before_plan.ns;
      t->plan_ns = out.plan_elapsed.ns;
      t->after_plan_ns = out.after_plan.ns;
    }
    nav.CompleteTick();
    if (out.publish_local_plan) io.local_plan.Write(out.local_plan);
    if (out.publish_global_plan) io.global_plan.Write(out.global_plan);
    if (out.publish_status) {
      PlannerStatusMsg status = out.status;
      status.overrun_count = loop.overruns();
      io.status.Write(status);
      if (status.state != last_state) {
        spdlog::info("state {} -> {}: {}", static_cast<int>(last_state), static_cast<int>(status.state),
                     status.reason);
        last_state = status.state;
      }
    }
    // Overruns are logged at most every 10 s (steady clock: a step of the stamp clock neither
    // silences nor floods it), with the count since the last message.
    if (loop.overruns() > reported_overruns &&
        (last_overrun_log.IsZero() || (tick.started - last_overrun_log).Seconds() > 10.0)) {
      spdlog::warn("loop: {} overrun(s) of the {:.0f} ms period", loop.overruns() - reported_overruns,
                   loop.period().Milliseconds());
      reported_overruns = loop.overruns();
      last_overrun_log = tick.started;
    }
    // What arrived during the cycle; also when it overran and the loop does not sleep.
    feed_perception();
    // Free pages inside the allocator's arenas go back to the system every memory_trim_period_s
    // (daemon/malloc_policy.h), here in the loop's own slack after the publication rather than
    // on another thread: malloc_trim holds each arena's lock while it walks it, and a
    // normal-priority thread preempted there (it took 15 ms on the loaded machine) would stall
    // this real-time thread at its next allocation.
    if (trim_period.ns > 0 && tick.started >= next_trim &&
        tick.scheduled + loop.period() - steady.Now() > kTrimMinSlack) {
      next_trim = tick.started + trim_period;
      const Time start = steady.Now();
      ReleaseFreeMemory();
      const Duration took = steady.Now() - start;
      if (took > longest_trim) {  // a new longest only: a handful of lines per run
        longest_trim = took;
        spdlog::info("malloc: returning free arena pages took {:.2f} ms (longest so far)",
                     took.Milliseconds());
      }
    }
    if (watchdog.Due(tick.started)) notifier.Watchdog();
    if (t != nullptr) {
      t->done_ns = steady.Now().ns;
      t->overruns = static_cast<int32_t>(loop.overruns());
    }
  }
  io.PublishCommand(CommandLimiter::Stop(), stamps.Now());
}

// --malloc-stats-s: glibc's heap as the allocator sees it (investigating RSS steps, see
// docs/reliability.md): bytes in use and free in the main arena (sbrk) and in the other arenas
// (mmapped heaps, up to 8 x cores arenas, one per thread that allocates while others hold
// theirs), chunks served by mmap directly, and how many arenas exist (from malloc_info's XML).
// Main thread only; nothing in the loop (mallinfo2 and malloc_info take each arena's lock for a
// moment, so a loop allocation may wait that long every S s while the option is on).
void LogMallocStats() {
  const struct mallinfo2 mi = mallinfo2();
  char* xml = nullptr;
  size_t xml_size = 0;
  int arenas = 0;
  size_t arena_bytes_total = 0;
  if (FILE* f = open_memstream(&xml, &xml_size)) {
    malloc_info(0, f);
    std::fclose(f);
    for (const char* p = xml; (p = std::strstr(p, "<heap nr=")) != nullptr; ++p) ++arenas;
    // The last <system type="current" size="N"/> is the total over every arena.
    static constexpr char kCurrent[] = "<system type=\"current\" size=\"";
    const char* last = nullptr;
    for (const char* p = xml; (p = std::strstr(p, kCurrent)) != nullptr; ++p) last = p;
    if (last != nullptr) arena_bytes_total = std::strtoull(last + sizeof(kCurrent) - 1, nullptr, 10);
    std::free(xml);
  }
  constexpr double kMb = 1.0 / (1024.0 * 1024.0);
  spdlog::info("malloc: arenas {}, arena system bytes {:.1f} MB (mallinfo2 arena {:.1f} MB), "
               "in use {:.1f} MB, free in arenas {:.1f} MB (releasable top {:.1f} MB), mmapped "
               "chunks {} = {:.1f} MB",
               arenas, arena_bytes_total * kMb, mi.arena * kMb, mi.uordblks * kMb,
               mi.fordblks * kMb, mi.keepcost * kMb, mi.hblks, mi.hblkhd * kMb);
}

// SIGHUP: re-read and validate the whole file; hand the dynamic parameters to the loop (which
// applies them at its next cycle boundary) only if nothing static changed. All or nothing.
void Reload(const std::string& path, LoadedConfig* running,
            LatestValueMailbox<RuntimeParameters>* runtime, uint64_t* reloads) {
  LoadedConfig next;
  try {
    next = LoadConfig(path);
  } catch (const ConfigError& e) {
    spdlog::error("SIGHUP: {} is invalid, keeping the running configuration: {}", path, e.what());
    return;
  }
  // --domain overrides the file at start-up; it is not a change of the file.
  next.options.daemon.dds.domain_id = running->options.daemon.dds.domain_id;
  const std::vector<ConfigChange> changes = DiffConfig(*running, next);
  switch (Decide(changes)) {
    case ReloadDecision::kUnchanged:
      spdlog::info("SIGHUP: {} is valid and unchanged", path);
      return;
    case ReloadDecision::kRestartRequired: {
      const std::string dynamic = Describe(changes, /*dynamic=*/true);
      spdlog::warn("SIGHUP: static parameters changed ({}); they need a restart: nothing applied{}",
                   Describe(changes, /*dynamic=*/false),
                   dynamic.empty() ? "" : ", not even the run-time ones (" + dynamic + ")");
      return;
    }
    case ReloadDecision::kApply: {
      RuntimeParameters params = RuntimeParametersOf(next.options);
      params.generation = ++*reloads;
      runtime->Put(params);
      spdlog::info("SIGHUP: reload {}: applying at the next cycle: {}", params.generation,
                   Describe(changes, /*dynamic=*/true));
      *running = std::move(next);
      return;
    }
  }
}

int Main(int argc, char** argv) {
  // Before anything can start a thread (daemon/malloc_policy.h: why).
  const MallocPolicyResult malloc_policy = ApplyMallocPolicy(MallocPolicy{});
  CLI::App app{"coopnavd: cooperative navigation among people (Fast DDS, ROS 2 topics)."};
  std::string config = "/etc/coopnav/coopnavd.yaml";
  std::string check_config;
  bool print_config = false;
  int domain_override = -1;
  bool inject_failure = false;
  std::string loop_timing_path;
  double malloc_stats_s = 0.0;
  ReplayOptions replay;
  app.add_option("-c,--config", config, "configuration file");
  app.add_option("--check-config", check_config, "validate FILE and exit (0 = valid)");
  app.add_flag("--print-config", print_config, "print the effective configuration and exit");
  app.add_option("--domain", domain_override, "override dds.domain_id")->check(CLI::Range(0, 232));
  app.add_flag("--inject-planner-failure", inject_failure,
               "testing: treat every optimiser result as a failure (the robot must stay still)");
  app.add_option("--loop-timing", loop_timing_path,
                 "investigations: record every cycle's phase times (wake-up, snapshot, plan, "
                 "publication) and the loop thread's context switches; CSV written to FILE at "
                 "shutdown");
  app.add_option("--malloc-stats-s", malloc_stats_s,
                 "investigations: log glibc malloc statistics (mallinfo2, arenas) every S s "
                 "from the main thread; 0 = off")
      ->check(CLI::Range(0.0, 3600.0));
  auto* replay_opt = app.add_option("--replay", replay.input_path,
                                    "deterministic replay: run the navigator on the input topics "
                                    "of this MCAP recording instead of DDS, then exit")
                        ->check(CLI::ExistingFile);
  app.add_option("--replay-out", replay.output_path,
                 "with --replay: write cmd_vel, status, local_plan and plan to this MCAP file")
      ->needs(replay_opt);
  app.add_flag("--rate-free", replay.rate_free,
               "with --replay: as fast as possible instead of at the recording's speed")
      ->needs(replay_opt);
  CLI11_PARSE(app, argc, argv);

  spdlog::set_default_logger(spdlog::stderr_logger_st("coopnavd"));
  spdlog::set_pattern("%l: %v");
  global::InstallOmplLogToSpdlog();  // OMPL's Debian build logs at DEBUG on stdout otherwise

  LoadedConfig running;
  const std::string file = check_config.empty() ? config : check_config;
  try {
    running = LoadConfig(file);
  } catch (const ConfigError& e) {
    std::cerr << "coopnavd: invalid configuration: " << e.what() << "\n";
    return kExitConfig;
  }
  NavigatorOptions& options = running.options;
  if (!check_config.empty()) {
    std::cout << file << ": configuration is valid (robot " << options.daemon.robot.name << ")\n";
    return 0;
  }
  if (print_config) {
    std::cout << "# effective configuration from " << file << "\n" << running.effective << "\n";
    return 0;
  }
  if (domain_override >= 0) options.daemon.dds.domain_id = domain_override;
  spdlog::info("malloc: {}", malloc_policy.reason);
  if (!replay.input_path.empty()) {
    ReplaySummary summary;
    std::string error;
    const auto wall_start = std::chrono::steady_clock::now();
    const bool ok = RunReplay(options, replay, nullptr, &summary, &error);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    spdlog::info("replay: {:.1f} s of recording in {:.1f} s: {} input messages ({} skipped), {} "
                 "cycles, {} output messages{}",
                 summary.duration_s, wall_s, summary.input_messages, summary.skipped_messages,
                 summary.ticks, summary.output_messages,
                 replay.output_path.empty() ? "" : " to " + replay.output_path);
    if (!ok) {
      std::cerr << "coopnavd: replay: " << error << "\n";
      return 1;
    }
    return 0;
  }

  // Before any thread exists, so only the main thread ever receives these signals.
  BlockDaemonSignals();
  SystemdNotifier notifier;
  std::string error;
  auto participant = transport::Participant::Create(options.daemon.dds, &error);
  if (!participant) {
    std::cerr << "coopnavd: DDS: " << error << "\n";
    return kExitDds;
  }
  SystemClock stamps;
  auto io = std::make_unique<Endpoints>(*participant, options.daemon.topics, &stamps);
  if (const std::string e = io->Error(); !e.empty()) {
    std::cerr << "coopnavd: DDS: " << e << "\n";
    return kExitDds;
  }
  auto nav = std::make_unique<Navigator>(options, &stamps, /*worker_threaded=*/true);
  nav->InjectPlannerFailure(inject_failure);

  std::atomic<bool> stop{false};
  LatestValueMailbox<RuntimeParameters> runtime;
  uint64_t reloads = 0;
  // The loop gets its own copy: a reload replaces `running` on this thread.
  std::unique_ptr<LoopTimingRecorder> timing;
  if (!loop_timing_path.empty()) timing = std::make_unique<LoopTimingRecorder>(loop_timing_path);
  std::thread loop([&, loop_options = options] {
    RunLoop(loop_options, *io, *nav, stamps, runtime, notifier, stop, timing.get());
  });
  spdlog::info("ready: robot {}, loop {:.0f} Hz, DDS domain {}", options.daemon.robot.name,
               options.daemon.loop.rate_hz, participant->domain_id());
  notifier.Ready("planning at " + std::to_string(static_cast<int>(options.daemon.loop.rate_hz)) + " Hz");

  SteadyClock steady;
  Time next_malloc_stats = steady.Now();
  while (true) {
    const SignalEvent ev = WaitForSignal(Duration::FromSeconds(malloc_stats_s > 0.0 ? 0.2 : 1.0));
    if (ev == SignalEvent::kShutdown) break;
    if (ev == SignalEvent::kReload) Reload(config, &running, &runtime, &reloads);
    if (malloc_stats_s > 0.0 && steady.Now() >= next_malloc_stats) {
      next_malloc_stats = next_malloc_stats + Duration::FromSeconds(malloc_stats_s);
      LogMallocStats();
    }
  }
  notifier.Stopping();
  spdlog::info("shutting down");
  stop.store(true, std::memory_order_release);
  loop.join();
  if (timing && !timing->Write()) spdlog::error("--loop-timing: cannot write {}", loop_timing_path);
  nav.reset();
  io.reset();
  participant.reset();  // deletes every DDS entity: no /dev/shm leftovers
  return 0;
}

}  // namespace
}  // namespace coopnav::daemon

int main(int argc, char** argv) { return coopnav::daemon::Main(argc, argv); }
