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

std::string WriteConfig() {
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

void BM_DaemonProcess(benchmark::State& state) {
  const int humans = static_cast<int>(state.range(0));
  const std::string config = WriteConfig();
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
                                   "--domain", std::to_string(kDomain)};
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
  state.counters["rss_mb"] = rss;
  state.counters["hwm_mb"] = hwm;
}
BENCHMARK(BM_DaemonProcess)->Arg(0)->Arg(2)->Arg(8)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace coopnav

BENCHMARK_MAIN();
