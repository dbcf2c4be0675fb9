// Soak benchmark (issue 9, "Load and soak"): a real coopnavd process fed over real DDS by a
// harness in this process that plays a robot in a 20 x 10 m hall with N people walking, at a
// multiple of the nominal input rates (odometry 50 Hz, 720-beam scans 20 Hz, tracks 20 Hz), for
// a configurable duration. coopnavd runs a copy of the shipped configuration with a status every
// cycle (loop.status_summary_hz = loop.rate_hz), so the loop period is measured from consecutive
// statuses (their stamps are the cycle's start on the daemon's stamp clock).
//
// Reports: loop period p50/p99/max over consecutive cycles, the daemon's overrun counter,
// VmRSS at start (after warm-up) and end, VmHWM, and coopnavd's CPU time from /proc/<pid>/stat
// (utime + stime) as a share of one core and of the whole machine. Progress every 10 s.
// The status topic keeps only the last sample, so some statuses are missed under load: the
// period is taken over consecutive cycle counts only, and the commands' inter-arrival times
// (one command per cycle) are reported too.
//
// Where the memory goes: every progress line splits coopnavd's resident memory by mapping
// (/proc/<pid>/smaps): the main heap ([heap], brk), other anonymous memory (glibc's per-thread
// malloc arenas, thread stacks, large mmapped allocations), Fast DDS shared-memory segments
// (/dev/shm) and file-backed pages (libraries); coopnavd logs glibc's own statistics
// (--malloc-stats-s 10: arenas, bytes in use and free) to --daemon-log. --loop-timing FILE keeps
// coopnavd's per-cycle phase record (daemon/loop_timing.h), and the result names the phase that
// made each overrun.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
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

using bench_hall::kX0;
using bench_hall::kX1;
using bench_hall::kY0;
using bench_hall::kY1;

struct Args {
  double duration_s = 600.0;
  int humans = 20;
  double rate_multiplier = 10.0;
  int domain = 203;
  double warmup_s = 10.0;
  int realtime = 1;  // 0: loop.realtime_priority 0; 1: shipped (50, SCHED_FIFO); 2: and cpu_affinity 1
  std::string daemon_log = "";   // coopnavd's stderr (default /tmp/bench_soak_<pid>_coopnavd.log)
  std::string loop_timing = "";  // keep coopnavd's --loop-timing CSV here
};

void PrintHelp() {
  std::printf(
      "bench_soak: soak a real coopnavd over DDS with people and fast inputs.\n"
      "  --duration-s S       measured duration after warm-up (default 600)\n"
      "  --warmup-s S         warm-up before RSS/CPU baselines are taken (default 10)\n"
      "  --humans N           people walking in the hall (default 20)\n"
      "  --rate-multiplier K  inputs at K x (odom 50 Hz, scan 20 Hz, tracks 20 Hz) (default 10)\n"
      "  --domain D           DDS domain (default 203)\n"
      "  --realtime R         0 normal scheduling (loop.realtime_priority 0), 1 the shipped\n"
      "                       loop.realtime_priority 50 (SCHED_FIFO), 2 that and\n"
      "                       loop.cpu_affinity 1 (default 1)\n"
      "  --daemon-log FILE    coopnavd's log, with malloc statistics every 10 s\n"
      "                       (default /tmp/bench_soak_<pid>_coopnavd.log)\n"
      "  --loop-timing FILE   keep coopnavd's per-cycle phase times (CSV) in FILE\n"
      "  --help               this text\n");
}

bool ParseArgs(int argc, char** argv, Args* a) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const char* v = nullptr;
    if (k == "--help" || k == "-h") {
      PrintHelp();
      std::exit(0);
    } else if (k == "--duration-s" && (v = value())) {
      a->duration_s = std::atof(v);
    } else if (k == "--warmup-s" && (v = value())) {
      a->warmup_s = std::atof(v);
    } else if (k == "--humans" && (v = value())) {
      a->humans = std::atoi(v);
    } else if (k == "--rate-multiplier" && (v = value())) {
      a->rate_multiplier = std::atof(v);
    } else if (k == "--domain" && (v = value())) {
      a->domain = std::atoi(v);
    } else if (k == "--realtime" && (v = value())) {
      a->realtime = std::atoi(v);
    } else if (k == "--daemon-log" && (v = value())) {
      a->daemon_log = v;
    } else if (k == "--loop-timing" && (v = value())) {
      a->loop_timing = v;
    } else {
      std::fprintf(stderr, "bench_soak: bad argument %s (see --help)\n", k.c_str());
      return false;
    }
  }
  if (!(a->duration_s > 0) || a->humans < 0 || !(a->rate_multiplier > 0) || a->realtime < 0 ||
      a->realtime > 2) {
    std::fprintf(stderr,
                 "bench_soak: duration and rate multiplier must be > 0, humans >= 0, "
                 "realtime 0..2\n");
    return false;
  }
  return true;
}

std::string WriteConfig(int realtime) {
  const std::string dir = std::string(COOPNAV_SOURCE_DIR) + "/config/";
  std::ifstream in(dir + "coopnavd.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto set = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    if (at == std::string::npos) {
      std::fprintf(stderr, "bench_soak: '%s' not in the shipped config\n", from.c_str());
      std::exit(2);
    }
    text.replace(at, from.size(), to);
  };
  set("profiles_file: ", "profiles_file: " + dir);
  set("profiles_dir: ", "profiles_dir: " + dir);
  set("status_summary_hz: 1.0", "status_summary_hz: 10.0");
  if (realtime == 0) set("realtime_priority: 50 ", "realtime_priority: 0 ");  // shipped: 50
  if (realtime >= 2) set("cpu_affinity: -1 ", "cpu_affinity: 1 ");
  const std::string path = "/tmp/bench_soak_" + std::to_string(getpid()) + ".yaml";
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

// utime + stime of the process in seconds (fields 14 and 15 of /proc/<pid>/stat).
double ProcCpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string all((std::istreambuf_iterator<char>(in)), {});
  const size_t paren = all.rfind(')');
  if (paren == std::string::npos) return 0.0;
  std::istringstream rest(all.substr(paren + 2));
  std::string field;
  long long utime = 0, stime = 0;
  for (int f = 3; f <= 15 && rest >> field; ++f) {
    if (f == 14) utime = std::atoll(field.c_str());
    if (f == 15) stime = std::atoll(field.c_str());
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// Resident memory by kind of mapping, from /proc/<pid>/smaps (MB).
struct RssSplit {
  double heap = 0;   // [heap]: the main arena (brk)
  double anon = 0;   // other anonymous: thread arenas (64 MB reservations), stacks, mmapped chunks
  double shm = 0;    // /dev/shm: Fast DDS shared-memory transport segments
  double file = 0;   // file-backed: libraries, data files
  double Total() const { return heap + anon + shm + file; }
};

RssSplit ProcRssSplit(pid_t pid) {
  RssSplit r;
  std::ifstream in("/proc/" + std::to_string(pid) + "/smaps");
  std::string line, name;
  while (std::getline(in, line)) {
    // A mapping's header: "lo-hi perms offset dev inode [path]"; its fields are "Key: value".
    const size_t dash = line.find('-');
    const bool header = dash != std::string::npos && dash > 0 &&
                        std::isxdigit(static_cast<unsigned char>(line[0])) &&
                        line.find(' ') > dash && line.find(':') > line.find(' ');
    if (header) {
      std::istringstream f(line);
      std::string range, perms, offset, dev, inode;
      f >> range >> perms >> offset >> dev >> inode;
      std::getline(f, name);
      name.erase(0, std::min(name.size(), name.find_first_not_of(' ')));
      continue;
    }
    if (line.rfind("Rss:", 0) != 0) continue;
    const double mb = std::atof(line.c_str() + 4) / 1024.0;
    if (name == "[heap]") {
      r.heap += mb;
    } else if (name.rfind("/dev/shm/", 0) == 0) {
      r.shm += mb;
    } else if (name.empty() || name[0] == '[') {
      r.anon += mb;
    } else {
      r.file += mb;
    }
  }
  return r;
}

int ProcThreads(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Threads:", 0) == 0) return std::atoi(line.c_str() + 8);
  }
  return 0;
}

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

using bench_hall::HallMap;

// Which phase made the loop overrun, from coopnavd's --loop-timing CSV (daemon/loop_timing.h):
// for each cycle that ended after the next tick was due, the wake-up delay, the sleeper's last
// perception feed, the input drain, the optimiser, the rest of TickCommand, the command's
// Write, and the rest (plans, status, the after-publication perception feed).
void PrintOverrunPhases(const std::string& path, bool remove_file) {
  FILE* f = std::fopen(path.c_str(), "r");
  if (f == nullptr) {
    std::printf("loop timing: %s not written\n", path.c_str());
    return;
  }
  char header[512];
  if (std::fgets(header, sizeof(header), f) == nullptr) {
    std::fclose(f);
    return;
  }
  long long v[15];
  std::vector<double> cycle_ms, plan_ms, after_ms, wake_ms, feed_ms;
  int over = 0, over_plan = 0, over_after = 0, over_wake = 0, preempted = 0, cycles = 0;
  double sum_plan = 0, sum_after = 0, sum_wake_feed = 0, sum_rest = 0;
  while (std::fscanf(f, "%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld",
                     &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9], &v[10],
                     &v[11], &v[12], &v[13], &v[14]) == 15) {
    const double scheduled = v[1] * 1e-6, woke = v[2] * 1e-6, started = v[3] * 1e-6;
    const double command = v[6] * 1e-6, done = v[8] * 1e-6;
    const double plan = v[13] * 1e-6;
    if (v[8] == 0) continue;
    ++cycles;
    if (v[9] > 0) ++preempted;
    const bool slept = v[1] <= v[2] && v[2] <= v[3];
    const double wake_feed = started - scheduled;  // late wake-up + the sleeper's last feed
    const double after = done - command;           // Write, plans, status, perception feed
    cycle_ms.push_back(done - scheduled);
    plan_ms.push_back(plan);
    after_ms.push_back(after);
    if (slept) {
      wake_ms.push_back(woke - scheduled);
      feed_ms.push_back(started - woke);
    }
    if (done - scheduled > 100.0) {  // ended after the next tick (10 Hz) was due
      ++over;
      sum_plan += plan;
      sum_after += after;
      sum_wake_feed += wake_feed;
      sum_rest += (done - scheduled) - plan - after - wake_feed;
      const double biggest = std::max({plan, after, wake_feed});
      if (biggest == plan) ++over_plan;
      else if (biggest == after) ++over_after;
      else ++over_wake;
    }
  }
  std::fclose(f);
  if (remove_file) std::remove(path.c_str());
  std::printf("loop timing (%d cycles, whole run): tick due -> cycle done p50 %.1f p99 %.1f ms; "
              "optimiser p50 %.1f p99 %.1f ms; after TickCommand (Write, plans, status, "
              "perception feed) p50 %.1f p99 %.1f ms; wake-up late p99 %.2f ms; the sleeper's "
              "last feed p99 %.2f ms; loop thread preempted in %.1f %% of cycles\n",
              cycles, Percentile(cycle_ms, 0.5), Percentile(cycle_ms, 0.99),
              Percentile(plan_ms, 0.5), Percentile(plan_ms, 0.99), Percentile(after_ms, 0.5),
              Percentile(after_ms, 0.99), Percentile(wake_ms, 0.99), Percentile(feed_ms, 0.99),
              cycles == 0 ? 0.0 : 100.0 * preempted / cycles);
  if (over > 0) {
    std::printf("overrunning cycles %d: mean optimiser %.1f ms, after TickCommand %.1f ms, "
                "wake-up + last feed %.1f ms, the rest (drain, Navigator) %.1f ms; largest "
                "part: optimiser %d, after TickCommand %d, wake-up/feed %d\n",
                over, sum_plan / over, sum_after / over, sum_wake_feed / over, sum_rest / over,
                over_plan, over_after, over_wake);
  }
}

int Run(const Args& args) {
  const std::string config = WriteConfig(args.realtime);
  const std::string daemon_log = args.daemon_log.empty()
                                     ? "/tmp/bench_soak_" + std::to_string(getpid()) +
                                           "_coopnavd.log"
                                     : args.daemon_log;
  const std::string timing_path =
      args.loop_timing.empty() ? "/tmp/bench_soak_" + std::to_string(getpid()) + "_timing.csv"
                               : args.loop_timing;
  transport::ParticipantOptions po;
  po.domain_id = args.domain;
  std::string error;
  auto participant = transport::Participant::Create(po, &error);
  if (!participant) {
    std::fprintf(stderr, "bench_soak: %s\n", error.c_str());
    return 3;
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
  transport::Reader<TwistMsg> cmd_r(*participant, "rt/cmd_vel", ro);
  ro.kind = TopicKind::kLatched;
  transport::Reader<PlannerStatusMsg> status_r(*participant, "rt/coopnav/status", ro);
  map_w.Write(HallMap());

  std::vector<std::string> argv_s = {std::string(COOPNAV_BIN_DIR) + "/coopnavd", "--config", config,
                                     "--domain", std::to_string(args.domain),
                                     "--malloc-stats-s", "10", "--loop-timing", timing_path};
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, daemon_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  const int spawn_rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_rc != 0) {
    std::fprintf(stderr, "bench_soak: cannot start %s: %s\n", argv[0], std::strerror(spawn_rc));
    return 3;
  }
  if (!goal_w.WaitForReaders(1, Duration::FromSeconds(30))) {
    std::fprintf(stderr, "bench_soak: coopnavd did not subscribe to the goal within 30 s\n");
    kill(pid, SIGTERM);
    waitpid(pid, nullptr, 0);
    return 3;
  }
  std::printf(
      "bench_soak: coopnavd pid %d, %d people, inputs x%.1f (odom %.0f Hz, scan and "
      "tracks %.0f Hz), warm-up %.0f s, measuring %.0f s, realtime %d; load %s; coopnavd log %s\n",
      pid, args.humans, args.rate_multiplier, 50 * args.rate_multiplier, 20 * args.rate_multiplier,
      args.warmup_s, args.duration_s, args.realtime, LoadAverage().c_str(), daemon_log.c_str());
  std::fflush(stdout);

  SystemClock system_clock;
  Pose2D robot{0.0, 0.0, 0.0};
  Twist2D cmd;
  std::vector<Vec2> people(static_cast<size_t>(args.humans));
  std::vector<double> people_vx(people.size());
  for (size_t k = 0; k < people.size(); ++k) {
    people[k] = {1.0 + 0.8 * static_cast<double>(k), -4.0 + 0.9 * static_cast<double>(k % 10)};
    people_vx[k] = k % 2 == 0 ? -0.8 : 0.8;
  }
  LaserScanMsg scan;
  scan.header.frame_id = "base_laser";
  scan.angle_min_rad = static_cast<float>(-M_PI);
  scan.angle_increment_rad = static_cast<float>(2 * M_PI / 720);
  scan.angle_max_rad = scan.angle_min_rad + 719 * scan.angle_increment_rad;
  scan.range_min_m = 0.05f;
  scan.range_max_m = 10.0f;
  scan.ranges_m.resize(720);

  using Clk = std::chrono::steady_clock;
  const auto odom_period = std::chrono::duration<double>(1.0 / (50.0 * args.rate_multiplier));
  const auto sensor_period = std::chrono::duration<double>(1.0 / (20.0 * args.rate_multiplier));
  const auto start = Clk::now();
  const auto measure_from = start + std::chrono::duration<double>(args.warmup_s);
  const auto end = measure_from + std::chrono::duration<double>(args.duration_s);
  auto next_odom = start, next_sensor = start, last_sim = start;
  auto next_goal = start;
  auto next_progress = measure_from + std::chrono::seconds(10);
  bool goal_far = true;
  bool measuring = false;

  std::vector<double> period_ms;
  period_ms.reserve(static_cast<size_t>(args.duration_s * 12));
  uint64_t prev_cycle = 0, first_overruns = 0, last_overruns = 0, cycles = 0;
  Time prev_stamp;
  double rss_start = 0, cpu_start = 0, max_period = 0;
  RssSplit split_start;
  uint64_t odom_sent = 0, scans_sent = 0, tracks_sent = 0, commands = 0, nonfinite = 0;
  std::vector<double> cmd_gap_ms;  // command arrival intervals here (steady clock)
  Time prev_cmd_arrival;
  uint64_t gaps = 0;  // statuses missing between two received ones (not used for periods)

  while (Clk::now() < end) {
    const auto wake = std::min(next_odom, next_sensor);
    std::this_thread::sleep_until(wake);
    const auto t = Clk::now();
    if (!measuring && t >= measure_from) {
      measuring = true;
      rss_start = ProcStatusMb(pid, "VmRSS:");
      split_start = ProcRssSplit(pid);
      cpu_start = ProcCpuSeconds(pid);
      first_overruns = last_overruns;
      std::printf("warm-up done: VmRSS %.1f MB, overruns so far %llu\n", rss_start,
                  static_cast<unsigned long long>(first_overruns));
      std::fflush(stdout);
    }
    while (auto c = cmd_r.queue().TryPop()) {
      cmd = c->msg.twist;
      ++commands;
      if (measuring && !prev_cmd_arrival.IsZero()) {
        cmd_gap_ms.push_back((c->arrival - prev_cmd_arrival).Milliseconds());
      }
      prev_cmd_arrival = c->arrival;
      if (!IsFinite(cmd)) ++nonfinite;
    }
    while (auto s = status_r.queue().TryPop()) {
      const PlannerStatusMsg& m = s->msg;
      last_overruns = m.overrun_count;
      if (measuring && prev_cycle != 0) {
        if (m.cycle_count == prev_cycle + 1) {
          const double ms = (m.header.stamp - prev_stamp).Milliseconds();
          period_ms.push_back(ms);
          max_period = std::max(max_period, ms);
        } else if (m.cycle_count > prev_cycle + 1) {
          gaps += m.cycle_count - prev_cycle - 1;
        }
      }
      if (measuring) ++cycles;
      prev_cycle = m.cycle_count;
      prev_stamp = m.header.stamp;
    }
    // Kinematics since the last wake-up.
    const double dt = std::chrono::duration<double>(t - last_sim).count();
    last_sim = t;
    const double c = std::cos(robot.theta), sn = std::sin(robot.theta);
    robot.x += (c * cmd.vx - sn * cmd.vy) * dt;
    robot.y += (sn * cmd.vx + c * cmd.vy) * dt;
    robot.theta = NormalizeAngle(robot.theta + cmd.omega * dt);
    for (size_t k = 0; k < people.size(); ++k) {
      people[k].x += people_vx[k] * dt;
      if (people[k].x < kX0 + 1.0 || people[k].x > kX1 - 1.0) people_vx[k] = -people_vx[k];
    }
    const Time now = system_clock.Now();
    if (t >= next_odom) {
      OdometryMsg o;
      o.header = {now, "map"};
      o.pose = robot;
      o.twist = cmd;
      odom_w.Write(o);
      ++odom_sent;
      next_odom += std::chrono::duration_cast<Clk::duration>(odom_period);
      if (next_odom < t) next_odom = t;  // behind: do not burst
    }
    if (t >= next_sensor) {
      scan.header.stamp = now;
      for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
        scan.ranges_m[i] = bench_hall::HallRange(
            robot.Position(),
            robot.theta + scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad,
            people);
      }
      scan_w.Write(scan);
      ++scans_sent;
      TrackedHumansMsg tr;
      tr.header = {now, "map"};
      for (size_t k = 0; k < people.size(); ++k) {
        HumanTrack h;
        h.id = k + 1;
        h.pose = {people[k].x, people[k].y, people_vx[k] > 0 ? 0.0 : M_PI};
        h.velocity = {people_vx[k], 0.0, 0.0};
        tr.humans.push_back(h);
      }
      tracks_w.Write(tr);
      ++tracks_sent;
      next_sensor += std::chrono::duration_cast<Clk::duration>(sensor_period);
      if (next_sensor < t) next_sensor = t;
    }
    if (t >= next_goal) {
      goal_w.Write(PoseStampedMsg{{now, "map"}, {goal_far ? 14.0 : 0.0, 0.0, 0.0}});
      goal_far = !goal_far;
      next_goal += std::chrono::seconds(20);
    }
    if (measuring && t >= next_progress) {
      next_progress += std::chrono::seconds(10);
      const RssSplit split = ProcRssSplit(pid);
      std::printf(
          "%5.0f s: cycles %llu, period p50 %.1f p99 %.1f max %.1f ms, overruns %llu, "
          "VmRSS %.1f MB (heap %.1f, anon %.1f, shm %.1f, file %.1f), threads %d, load %s\n",
          std::chrono::duration<double>(t - measure_from).count(),
          static_cast<unsigned long long>(cycles), Percentile(period_ms, 0.5),
          Percentile(period_ms, 0.99), max_period,
          static_cast<unsigned long long>(last_overruns - first_overruns),
          ProcStatusMb(pid, "VmRSS:"), split.heap, split.anon, split.shm, split.file,
          ProcThreads(pid), LoadAverage().c_str());
      std::fflush(stdout);
    }
    if (waitpid(pid, nullptr, WNOHANG) == pid) {
      std::fprintf(stderr, "bench_soak: coopnavd exited during the soak\n");
      std::remove(config.c_str());
      return 1;
    }
  }
  const double elapsed = std::chrono::duration<double>(Clk::now() - measure_from).count();
  const double rss_end = ProcStatusMb(pid, "VmRSS:");
  const double hwm = ProcStatusMb(pid, "VmHWM:");
  const RssSplit split_end = ProcRssSplit(pid);
  const double cpu = ProcCpuSeconds(pid) - cpu_start;
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  std::remove(config.c_str());

  std::printf("\n== bench_soak result (%.0f s measured) ==\n", elapsed);
  std::printf("inputs sent: odom %llu (%.0f Hz), scans %llu (%.0f Hz), tracks %llu (%.0f Hz)\n",
              static_cast<unsigned long long>(odom_sent), odom_sent / (elapsed + args.warmup_s),
              static_cast<unsigned long long>(scans_sent), scans_sent / (elapsed + args.warmup_s),
              static_cast<unsigned long long>(tracks_sent),
              tracks_sent / (elapsed + args.warmup_s));
  std::printf("cycles (statuses received): %llu, %.2f Hz; consecutive pairs %zu, missed %llu\n",
              static_cast<unsigned long long>(cycles), cycles / elapsed, period_ms.size(),
              static_cast<unsigned long long>(gaps));
  std::printf("loop period: p50 %.2f ms, p99 %.2f ms, max %.2f ms\n", Percentile(period_ms, 0.5),
              Percentile(period_ms, 0.99), max_period);
  std::printf("command inter-arrival (DDS included): p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
              Percentile(cmd_gap_ms, 0.5), Percentile(cmd_gap_ms, 0.99),
              cmd_gap_ms.empty() ? 0.0 : *std::max_element(cmd_gap_ms.begin(), cmd_gap_ms.end()));
  std::printf("overruns during the measurement: %llu (total %llu)\n",
              static_cast<unsigned long long>(last_overruns - first_overruns),
              static_cast<unsigned long long>(last_overruns));
  std::printf("VmRSS start %.1f MB, end %.1f MB (%+.1f MB), VmHWM %.1f MB\n", rss_start, rss_end,
              rss_end - rss_start, hwm);
  std::printf("  by mapping, start -> end: heap %.1f -> %.1f, other anonymous %.1f -> %.1f, "
              "/dev/shm %.1f -> %.1f, file-backed %.1f -> %.1f MB\n",
              split_start.heap, split_end.heap, split_start.anon, split_end.anon, split_start.shm,
              split_end.shm, split_start.file, split_end.file);
  PrintOverrunPhases(timing_path, args.loop_timing.empty());
  std::printf("coopnavd CPU: %.1f s over %.0f s = %.1f %% of one core, %.1f %% of %ld cores\n", cpu,
              elapsed, 100.0 * cpu / elapsed, 100.0 * cpu / elapsed / cores, cores);
  std::printf("commands received %llu, non-finite %llu; coopnavd exit %d; load %s\n",
              static_cast<unsigned long long>(commands), static_cast<unsigned long long>(nonfinite),
              WIFEXITED(status) ? WEXITSTATUS(status) : -1, LoadAverage().c_str());
  return nonfinite == 0 ? 0 : 1;
}

}  // namespace
}  // namespace coopnav

int main(int argc, char** argv) {
  coopnav::Args args;
  if (!coopnav::ParseArgs(argc, argv, &args)) return 2;
  return coopnav::Run(args);
}
