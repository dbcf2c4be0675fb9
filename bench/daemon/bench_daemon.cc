// The daemon's cycle on top of planning: what Navigator::Tick costs beyond the optimiser
// (draining inputs, track filtering, scan insertion, prediction, limiter, messages), and the
// DDS legs in and out, with h people walking past the robot in an open 20 x 10 m hall.
//
// BM_DaemonCycle/<h>: one 10 Hz cycle fed with one odometry, one 720-beam scan and one
// TrackedHumans message, the global planner stepped in lockstep. Counters (medians over the
// run): tick_ms (whole cycle), plan_ms (the optimiser inside it), overhead_ms = tick - plan,
// dds_in_out_ms (odometry write -> arrival, plus command write -> arrival, through real Fast
// DDS in this process), rss_mb (this process: navigator + two DDS participants).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "common/options.h"
#include "daemon/config_loader.h"
#include "daemon/navigator.h"
#include "global/ompl_log.h"
#include "transport/participant.h"
#include "transport/typed.h"

namespace coopnav::daemon {
namespace {

constexpr double kHallX0 = -2.0, kHallX1 = 18.0, kHallY0 = -5.0, kHallY1 = 5.0;

NavigatorOptions LoadOptions() {
  return LoadConfig(std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml").options;
}

OccupancyGridMsg Hall() {
  OccupancyGridMsg m;
  m.header.frame_id = "map";
  m.resolution_m = 0.05f;
  m.width = static_cast<uint32_t>((kHallX1 - kHallX0) / 0.05);
  m.height = static_cast<uint32_t>((kHallY1 - kHallY0) / 0.05);
  m.origin = {kHallX0, kHallY0, 0.0};
  m.data.assign(static_cast<size_t>(m.width) * m.height, 0);
  for (uint32_t x = 0; x < m.width; ++x) {
    m.data[x] = 100;
    m.data[(m.height - 1) * m.width + x] = 100;
  }
  for (uint32_t y = 0; y < m.height; ++y) {
    m.data[y * m.width] = 100;
    m.data[y * m.width + m.width - 1] = 100;
  }
  return m;
}

// Range from `p` along `a` to the hall's walls or a person (disc of 0.3 m).
double CastRay(Vec2 p, double a, const std::vector<Vec2>& people) {
  const double c = std::cos(a), s = std::sin(a);
  double best = 1e9;
  if (c > 1e-9) best = std::min(best, (kHallX1 - p.x) / c);
  if (c < -1e-9) best = std::min(best, (kHallX0 - p.x) / c);
  if (s > 1e-9) best = std::min(best, (kHallY1 - p.y) / s);
  if (s < -1e-9) best = std::min(best, (kHallY0 - p.y) / s);
  for (const Vec2& h : people) {
    const Vec2 d = h - p;
    const double along = d.x * c + d.y * s;
    const double perp2 = d.SquaredNorm() - along * along;
    if (along > 0 && perp2 < 0.09) best = std::min(best, along - std::sqrt(0.09 - perp2));
  }
  return best;
}

double RssMb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void BM_DaemonCycle(benchmark::State& state) {
  const int num_humans = static_cast<int>(state.range(0));
  global::InstallOmplLogToSpdlog();
  NavigatorOptions options = LoadOptions();
  SystemClock clock;
  SteadyClock steady;
  Navigator nav(options, &clock, /*worker_threaded=*/false);

  // The DDS legs: odometry in, command out, on a domain of their own.
  transport::ParticipantOptions po;
  po.domain_id = 201;
  std::string error;
  auto a = transport::Participant::Create(po, &error);
  auto b = transport::Participant::Create(po, &error);
  transport::Writer<OdometryMsg> odom_w(*a, "rt/odom", transport::TopicKind::kSensor);
  transport::ReaderOptions ro;
  ro.kind = transport::TopicKind::kSensor;
  transport::Reader<OdometryMsg> odom_r(*b, "rt/odom", ro);
  transport::Writer<TwistMsg> cmd_w(*b, "rt/cmd_vel", transport::TopicKind::kCommand);
  transport::ReaderOptions co;
  co.kind = transport::TopicKind::kCommand;
  transport::Reader<TwistMsg> cmd_r(*a, "rt/cmd_vel", co);
  odom_w.WaitForReaders(1, Duration::FromSeconds(5));
  cmd_w.WaitForReaders(1, Duration::FromSeconds(5));

  nav.OnMap(Hall());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(4.0, 14.0), uy(-3.5, 3.5);
  Pose2D robot{0.0, 0.0, 0.0};
  std::vector<Vec2> people(num_humans);
  auto reset = [&] {
    robot = {0.0, 0.0, 0.0};
    for (auto& p : people) p = {ux(rng), uy(rng)};
  };
  reset();
  Twist2D cmd;
  std::vector<double> tick_ms, plan_ms, dds_ms;
  LaserScanMsg scan;
  scan.header.frame_id = "base_laser";
  scan.angle_min_rad = -static_cast<float>(M_PI);
  scan.angle_increment_rad = static_cast<float>(2 * M_PI / 720);
  scan.angle_max_rad = scan.angle_min_rad + 719 * scan.angle_increment_rad;
  scan.range_min_m = 0.05f;
  scan.range_max_m = 10.0f;
  scan.ranges_m.resize(720);
  TrackedHumansMsg tracks;
  tracks.header.frame_id = "map";
  tracks.humans.resize(num_humans);
  int step = 0;
  for (auto _ : state) {
    if (++step % 80 == 0) reset();
    // 0.1 s of the world: the robot follows the command, people walk at 1 m/s towards -x.
    const double c = std::cos(robot.theta), s = std::sin(robot.theta);
    robot.x += 0.1 * (c * cmd.vx - s * cmd.vy);
    robot.y += 0.1 * (s * cmd.vx + c * cmd.vy);
    robot.theta = NormalizeAngle(robot.theta + 0.1 * cmd.omega);
    for (auto& p : people) p.x -= 0.1;
    const Time now = clock.Now();

    OdometryMsg odom;
    odom.header = {now, "map"};
    odom.pose = robot;
    odom.twist = cmd;
    const Time t_odom = steady.Now();
    odom_w.Write(odom);
    odom_r.WaitForSamples(odom_r.received_count() > 0 ? odom_r.received_count() - 1 : 0,
                          Duration::FromMilliseconds(50));
    const Duration odom_leg = steady.Now() - t_odom;

    scan.header.stamp = now;
    for (int i = 0; i < 720; ++i) {
      const double r = CastRay(robot.Position(), robot.theta + scan.angle_min_rad + i * scan.angle_increment_rad, people);
      scan.ranges_m[i] = r > 10.0 ? INFINITY : static_cast<float>(r);
    }
    tracks.header.stamp = now;
    for (int k = 0; k < num_humans; ++k) {
      tracks.humans[k].id = static_cast<uint64_t>(k + 1);
      tracks.humans[k].pose = {people[k].x, people[k].y, M_PI};
      tracks.humans[k].velocity = {-1.0, 0.0, 0.0};
    }
    if (step % 80 == 1) nav.OnGoal(PoseStampedMsg{{now, "map"}, {12.0, 0.0, 0.0}});

    const Time t0 = steady.Now();
    nav.OnOdometry(odom, now);
    nav.OnScan(scan, now);
    nav.OnTrackedHumans(tracks, now);
    const TickOutput& out = nav.Tick(now);
    const Time t1 = steady.Now();
    cmd = out.command;
    const uint64_t before = cmd_r.received_count();
    const Time t_cmd = steady.Now();
    cmd_w.Write(TwistMsg{cmd});
    cmd_r.WaitForSamples(before, Duration::FromMilliseconds(50));
    dds_ms.push_back((odom_leg + (steady.Now() - t_cmd)).Milliseconds());
    tick_ms.push_back((t1 - t0).Milliseconds());
    plan_ms.push_back(out.publish_local_plan ? out.status.cycle_time_ms : 0.0);
  }
  const double tick = Median(tick_ms), plan = Median(plan_ms);
  state.counters["tick_ms"] = tick;
  state.counters["plan_ms"] = plan;
  state.counters["overhead_ms"] = tick - plan;
  state.counters["dds_in_out_ms"] = Median(dds_ms);
  state.counters["rss_mb"] = RssMb();
}
BENCHMARK(BM_DaemonCycle)->Arg(0)->Arg(2)->Arg(8)->Unit(benchmark::kMillisecond)->Iterations(400);

}  // namespace
}  // namespace coopnav::daemon

BENCHMARK_MAIN();
