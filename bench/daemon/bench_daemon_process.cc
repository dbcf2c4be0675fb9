// The real coopnavd process under load: a harness in this process plays a robot in a 20 x 10 m
// hall (odometry integrating the commands at 50 Hz, 720-beam scans at 20 Hz, a TrackedHumans
// message with h people walking back and forth at 20 Hz, the map, goals at either end) over
// real DDS, against coopnavd started from a copy of the shipped configuration with
// topics.cmd_vel_stamped = true and loop.status_summary_hz = 10 (a status every cycle).
//
// BM_DaemonProcess/<h>, counters:
//   cmd_latency_p50_ms / _p99_ms  command stamp -> command arrival here. coopnavd stamps the
//        command when its cycle takes the input snapshot, so this is input taken -> command
//        delivered: draining, perception, planning, limiter, publication and the DDS leg;
//   plan_p50_ms / _p99_ms         the optimiser's time in those cycles (status.cycle_time_ms);
//   beyond_plan_p50_ms / _p99_ms  per cycle, latency minus that cycle's plan time (target
//        <= 2 ms; the status and the command of one cycle carry the same stamp);
//   odom_to_cmd_p50_ms / _p99_ms  odometry write here -> the first command computed from it
//        arrives here: adds the wait for the next 10 Hz cycle (0..100 ms by design);
//   rss_mb, hwm_mb                coopnavd's VmRSS at the end and VmHWM (peak), from /proc.
// The second argument is the loop's scheduling: 0 = normal (CFS, loop.realtime_priority 0),
// 1 = the shipped loop.realtime_priority 50 (SCHED_FIFO; needs root or LimitRTPRIO), 2 = that
// and loop.cpu_affinity 1. The variants of one
// people count run back to back, so they see the same machine load.
// coopnavd runs with --loop-timing, and its per-cycle phases (daemon/loop_timing.h) are joined
// with the commands by stamp, all on the daemon's clocks except the DDS leg:
//   daemon_beyond_plan_p50/_p99_ms  stamp -> the command's Write returned, minus the plan: the
//        issue #6 measure inside the daemon (no DDS delivery);
//   dds_leg_p50/_p99_ms             Write returned -> arrival here (delivery and this process's
//        reader thread waking up);
//   drain_p99_ms (snapshot of the inputs), pre_plan_p99_ms (Navigator before the optimiser),
//   post_plan_p99_ms (limiter, status), write_p99_ms (the command's Write): the phases;
//   wake_late_p99_ms                the tick was due -> the sleeper's last wake-up;
//   last_feed_p99_ms                that wake-up -> the tick (the sleeper's last perception feed);
//   preempted_pct                   cycles whose loop thread was switched out involuntarily
//        between stamp and Write (getrusage ru_nivcsw);
//   beyond_plan_preempted_p99_ms / _not_preempted_p99_ms  daemon_beyond_plan split by that.
// COOPNAV_BENCH_COOPNAVD=PATH runs another coopnavd build; COOPNAV_BENCH_EDIT edits the
// configuration (docs/daemon.md, "Benchmarks").
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "bench/daemon/hall_scene.h"
#include "common/messages.h"
#include "transport/participant.h"
#include "transport/typed.h"

extern char** environ;

namespace coopnav {
namespace {

constexpr int kDomain = 202;
using bench_hall::kX0;
using bench_hall::kX1;
using bench_hall::kY0;
using bench_hall::kY1;

std::string WriteConfig(int realtime) {
  const std::string dir = std::string(COOPNAV_SOURCE_DIR) + "/config/";
  std::ifstream in(dir + "coopnavd.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto set = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  set("profiles_file: ", "profiles_file: " + dir);
  set("profiles_dir: ", "profiles_dir: " + dir);
  set("cmd_vel_stamped: false", "cmd_vel_stamped: true");
  set("status_summary_hz: 1.0", "status_summary_hz: 10.0");
  if (realtime == 0) set("realtime_priority: 50 ", "realtime_priority: 0 ");  // shipped: 50
  if (realtime >= 2) set("cpu_affinity: -1 ", "cpu_affinity: 1 ");
  // Investigations: COOPNAV_BENCH_EDIT="from=>to;from=>to" edits the configuration further
  // (e.g. "roadmap_max_vertices: 10000=>roadmap_max_vertices: 2000").
  if (const char* edit = std::getenv("COOPNAV_BENCH_EDIT")) {
    std::string e = edit;
    for (size_t start = 0; start < e.size();) {
      size_t end = e.find(';', start);
      if (end == std::string::npos) end = e.size();
      const std::string item = e.substr(start, end - start);
      if (const size_t arrow = item.find("=>"); arrow != std::string::npos) {
        set(item.substr(0, arrow), item.substr(arrow + 2));
      }
      start = end + 1;
    }
  }
  const std::string path = "/tmp/bench_daemon_process_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

double ProcStatusMb(pid_t pid, const std::string& key) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(key.size())) / 1024.0;
  }
  return 0.0;
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

using bench_hall::HallMap;

// One row of coopnavd's --loop-timing CSV (daemon/loop_timing.h), the fields used here.
struct CycleRow {
  int64_t stamp_ns, scheduled_ns, woke_ns, started_ns, stamped_ns, snapshot_ns, command_ns,
      published_ns, done_ns;
  int involuntary, voluntary, overruns;
  int64_t before_plan_ns, plan_ns, after_plan_ns;
};

std::vector<CycleRow> ReadLoopTiming(const std::string& path) {
  std::vector<CycleRow> rows;
  FILE* f = std::fopen(path.c_str(), "r");
  if (f == nullptr) return rows;
  char header[512];
  if (std::fgets(header, sizeof(header), f) == nullptr) {
    std::fclose(f);
    return rows;
  }
  CycleRow r{};
  long long v[12];
  while (std::fscanf(f, "%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%d,%d,%d,%lld,%lld,%lld",
                     &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8],
                     &r.involuntary, &r.voluntary, &r.overruns, &v[9], &v[10], &v[11]) == 15) {
    r.stamp_ns = v[0];
    r.scheduled_ns = v[1];
    r.woke_ns = v[2];
    r.started_ns = v[3];
    r.stamped_ns = v[4];
    r.snapshot_ns = v[5];
    r.command_ns = v[6];
    r.published_ns = v[7];
    r.done_ns = v[8];
    r.before_plan_ns = v[9];
    r.plan_ns = v[10];
    r.after_plan_ns = v[11];
    rows.push_back(r);
  }
  std::fclose(f);
  return rows;
}

void BM_DaemonProcess(benchmark::State& state) {
  const int humans = static_cast<int>(state.range(0));
  const int realtime = static_cast<int>(state.range(1));
  const std::string config = WriteConfig(realtime);
  const std::string timing_path = "/tmp/bench_daemon_process_" + std::to_string(getpid()) + "_" +
                                  std::to_string(humans) + "_" + std::to_string(realtime) + ".csv";
  transport::ParticipantOptions po;
  po.domain_id = kDomain;
  std::string error;
  auto participant = transport::Participant::Create(po, &error);
  if (!participant) {
    state.SkipWithError(error.c_str());
    return;
  }
  using transport::TopicKind;
  transport::Writer<OdometryMsg> odom_w(*participant, "rt/odom", TopicKind::kSensor);
  transport::Writer<LaserScanMsg> scan_w(*participant, "rt/scan", TopicKind::kSensor);
  transport::Writer<TrackedHumansMsg> tracks_w(*participant, "rt/humans/tracks",
                                               TopicKind::kSensor);
  transport::Writer<OccupancyGridMsg> map_w(*participant, "rt/map", TopicKind::kLatched);
  transport::Writer<PoseStampedMsg> goal_w(*participant, "rt/goal_pose", TopicKind::kEvent);
  transport::ReaderOptions ro;
  ro.kind = TopicKind::kCommand;
  ro.delivery = transport::Delivery::kQueue;
  ro.queue_capacity = 4096;
  SystemClock system_clock;
  ro.clock = &system_clock;
  transport::Reader<TwistStampedMsg> cmd_r(*participant, "rt/cmd_vel", ro);
  ro.kind = TopicKind::kLatched;
  transport::Reader<PlannerStatusMsg> status_r(*participant, "rt/coopnav/status", ro);
  map_w.Write(HallMap());

  // COOPNAV_BENCH_COOPNAVD=PATH runs another build of coopnavd (before/after comparisons in
  // one run on the same loaded machine).
  const char* binary = std::getenv("COOPNAV_BENCH_COOPNAVD");
  std::vector<std::string> args = {binary != nullptr ? std::string(binary)
                                                     : std::string(COOPNAV_BIN_DIR) + "/coopnavd",
                                   "--config", config,
                                   "--domain", std::to_string(kDomain),
                                   "--loop-timing", timing_path};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);

  std::vector<double> latency_ms, plan_ms, beyond_ms, odom_to_cmd_ms;
  std::map<int64_t, double> command_latency_by_stamp;
  double rss = 0, hwm = 0;
  for (auto _ : state) {
    goal_w.WaitForReaders(1, Duration::FromSeconds(20));
    Pose2D robot{0.0, 0.0, 0.0};
    Twist2D cmd;
    std::vector<Vec2> people(static_cast<size_t>(humans));
    std::vector<double> people_vx(people.size());
    for (size_t k = 0; k < people.size(); ++k) {
      people[k] = {2.0 + 1.7 * static_cast<double>(k), -3.5 + static_cast<double>(k % 8)};
      people_vx[k] = k % 2 == 0 ? -1.0 : 1.0;
    }
    LaserScanMsg scan;
    scan.header.frame_id = "base_laser";
    scan.angle_min_rad = static_cast<float>(-M_PI);
    scan.angle_increment_rad = static_cast<float>(2 * M_PI / 720);
    scan.angle_max_rad = scan.angle_min_rad + 719 * scan.angle_increment_rad;
    scan.range_min_m = 0.05f;
    scan.range_max_m = 10.0f;
    scan.ranges_m.resize(720);
    std::map<int64_t, double> odom_written;  // odometry stamp -> written (system ns)
    std::map<int64_t, double> cmd_latency;   // command stamp -> latency ms
    std::map<int64_t, double> cycle_plan;    // status stamp -> cycle_time_ms
    const auto start = std::chrono::steady_clock::now();
    bool goal_far = true;
    auto next_goal = start + std::chrono::seconds(2);
    int step = 0;
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(25)) {
      const auto tick = start + std::chrono::milliseconds(20 * step);
      std::this_thread::sleep_until(tick);
      while (auto c = cmd_r.queue().TryPop()) {
        cmd = c->msg.twist;
        const double ms = (c->arrival - c->msg.header.stamp).Milliseconds();
        cmd_latency[c->msg.header.stamp.ns] = ms;
        // The newest odometry the cycle stamped at header.stamp could have used.
        auto it = odom_written.upper_bound(c->msg.header.stamp.ns);
        if (it != odom_written.begin()) {
          --it;
          if (it->second > 0) {
            odom_to_cmd_ms.push_back((c->arrival.ns - it->second) * 1e-6);
            it->second = -1;  // counted once: for the first command after it
          }
        }
      }
      while (auto s = status_r.queue().TryPop()) {
        if (s->msg.cycle_time_ms > 0) cycle_plan[s->msg.header.stamp.ns] = s->msg.cycle_time_ms;
      }
      const double dt = 0.02;
      const double c = std::cos(robot.theta), s = std::sin(robot.theta);
      robot.x += (c * cmd.vx - s * cmd.vy) * dt;
      robot.y += (s * cmd.vx + c * cmd.vy) * dt;
      robot.theta = NormalizeAngle(robot.theta + cmd.omega * dt);
      for (size_t k = 0; k < people.size(); ++k) {
        people[k].x += people_vx[k] * dt;
        if (people[k].x < kX0 + 1.0 || people[k].x > kX1 - 1.0) people_vx[k] = -people_vx[k];
      }
      const Time now = system_clock.Now();
      OdometryMsg o;
      o.header = {now, "map"};
      o.pose = robot;
      o.twist = cmd;
      odom_w.Write(o);
      odom_written[now.ns] = static_cast<double>(now.ns);
      if (step % 2 == 0) {
        scan.header.stamp = now;
        for (int i = 0; i < 720; ++i) {
          scan.ranges_m[static_cast<size_t>(i)] = bench_hall::HallRange(
              robot.Position(), robot.theta + scan.angle_min_rad + i * scan.angle_increment_rad,
              people);
        }
        scan_w.Write(scan);
        TrackedHumansMsg t;
        t.header = {now, "map"};
        for (size_t k = 0; k < people.size(); ++k) {
          HumanTrack h;
          h.id = k + 1;
          h.pose = {people[k].x, people[k].y, people_vx[k] > 0 ? 0.0 : M_PI};
          h.velocity = {people_vx[k], 0.0, 0.0};
          t.humans.push_back(h);
        }
        tracks_w.Write(t);
      }
      if (std::chrono::steady_clock::now() >= next_goal) {
        goal_w.Write(PoseStampedMsg{{now, "map"}, {goal_far ? 14.0 : 0.0, 0.0, 0.0}});
        goal_far = !goal_far;
        next_goal += std::chrono::seconds(10);
      }
      ++step;
    }
    rss = ProcStatusMb(pid, "VmRSS:");
    hwm = ProcStatusMb(pid, "VmHWM:");
    command_latency_by_stamp = cmd_latency;
    for (const auto& [stamp, ms] : cmd_latency) {
      latency_ms.push_back(ms);
      if (auto it = cycle_plan.find(stamp); it != cycle_plan.end()) {
        plan_ms.push_back(it->second);
        beyond_ms.push_back(ms - it->second);
      }
    }
  }
  kill(pid, SIGTERM);
  waitpid(pid, nullptr, 0);
  std::remove(config.c_str());
  // The daemon's own view of each planning cycle, joined with the command's arrival by stamp.
  const std::map<int64_t, double>& arrival_ms = command_latency_by_stamp;  // stamp -> latency
  std::vector<double> daemon_beyond, dds_leg, drain, pre_plan, post_plan, write, wake_late,
      last_feed, beyond_preempted, beyond_not_preempted;
  size_t preempted = 0, planned = 0;
  for (const CycleRow& r : ReadLoopTiming(timing_path)) {
    if (r.scheduled_ns <= r.woke_ns && r.woke_ns <= r.started_ns) {  // the loop slept
      wake_late.push_back((r.woke_ns - r.scheduled_ns) * 1e-6);
      last_feed.push_back((r.started_ns - r.woke_ns) * 1e-6);
    }
    if (r.plan_ns <= 0 || r.published_ns == 0) continue;
    ++planned;
    const double to_write_ms = (r.published_ns - r.stamped_ns) * 1e-6;
    const double beyond = to_write_ms - r.plan_ns * 1e-6;
    daemon_beyond.push_back(beyond);
    (r.involuntary > 0 ? beyond_preempted : beyond_not_preempted).push_back(beyond);
    if (r.involuntary > 0) ++preempted;
    drain.push_back((r.snapshot_ns - r.stamped_ns) * 1e-6);
    pre_plan.push_back(r.before_plan_ns * 1e-6 - (r.snapshot_ns - r.stamped_ns) * 1e-6);
    post_plan.push_back(r.after_plan_ns * 1e-6);
    write.push_back((r.published_ns - r.command_ns) * 1e-6);
    if (auto it = arrival_ms.find(r.stamp_ns); it != arrival_ms.end()) {
      dds_leg.push_back(it->second - to_write_ms);
    }
  }
  if (std::getenv("COOPNAV_BENCH_KEEP_TIMING") == nullptr) {
    std::remove(timing_path.c_str());
  } else {
    std::fprintf(stderr, "loop timing kept in %s\n", timing_path.c_str());
  }
  state.counters["cmd_latency_p50_ms"] = Percentile(latency_ms, 0.5);
  state.counters["cmd_latency_p99_ms"] = Percentile(latency_ms, 0.99);
  state.counters["plan_p50_ms"] = Percentile(plan_ms, 0.5);
  state.counters["plan_p99_ms"] = Percentile(plan_ms, 0.99);
  state.counters["beyond_plan_p50_ms"] = Percentile(beyond_ms, 0.5);
  state.counters["beyond_plan_p99_ms"] = Percentile(beyond_ms, 0.99);
  state.counters["odom_to_cmd_p50_ms"] = Percentile(odom_to_cmd_ms, 0.5);
  state.counters["odom_to_cmd_p99_ms"] = Percentile(odom_to_cmd_ms, 0.99);
  state.counters["planning_cycles"] = static_cast<double>(plan_ms.size());
  state.counters["commands"] = static_cast<double>(latency_ms.size());
  state.counters["daemon_beyond_plan_p50_ms"] = Percentile(daemon_beyond, 0.5);
  state.counters["daemon_beyond_plan_p99_ms"] = Percentile(daemon_beyond, 0.99);
  state.counters["dds_leg_p50_ms"] = Percentile(dds_leg, 0.5);
  state.counters["dds_leg_p99_ms"] = Percentile(dds_leg, 0.99);
  state.counters["drain_p99_ms"] = Percentile(drain, 0.99);
  state.counters["pre_plan_p99_ms"] = Percentile(pre_plan, 0.99);
  state.counters["post_plan_p99_ms"] = Percentile(post_plan, 0.99);
  state.counters["write_p99_ms"] = Percentile(write, 0.99);
  state.counters["wake_late_p50_ms"] = Percentile(wake_late, 0.5);
  state.counters["wake_late_p99_ms"] = Percentile(wake_late, 0.99);
  state.counters["last_feed_p99_ms"] = Percentile(last_feed, 0.99);
  state.counters["preempted_pct"] =
      planned == 0 ? 0.0 : 100.0 * static_cast<double>(preempted) / static_cast<double>(planned);
  state.counters["beyond_plan_preempted_p99_ms"] = Percentile(beyond_preempted, 0.99);
  state.counters["beyond_plan_not_preempted_p99_ms"] = Percentile(beyond_not_preempted, 0.99);
  state.counters["rss_mb"] = rss;
  state.counters["hwm_mb"] = hwm;
}
// Interleaved: the three scheduling variants of one people count back to back.
void DaemonProcessArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"people", "rt"});
  for (int people : {0, 2, 8}) {
    for (int rt : {0, 1, 2}) b->Args({people, rt});
  }
}
BENCHMARK(BM_DaemonProcess)
    ->Apply(DaemonProcessArgs)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace coopnav

BENCHMARK_MAIN();
