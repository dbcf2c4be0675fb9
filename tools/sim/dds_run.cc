#include "tools/sim/dds_run.h"

#include <chrono>
#include <memory>
#include <thread>

#include "transport/participant.h"
#include "transport/typed.h"

namespace coopnav::sim {
namespace {

transport::ReaderOptions QueueOf(transport::TopicKind kind, size_t capacity) {
  transport::ReaderOptions o;
  o.kind = kind;
  o.delivery = transport::Delivery::kQueue;
  o.queue_capacity = capacity;
  return o;
}

}  // namespace

bool RunRealtime(const Scenario& scenario, const RealtimeOptions& opts, RunResult* result,
                 std::string* error) {
  const auto wall_start = std::chrono::steady_clock::now();
  daemon::NavigatorOptions nav;
  if (!LoadNavigatorOptions(opts.config_path, scenario.robot.profile, PlannerKind::kCooperative,
                            /*lockstep=*/false, &nav, error)) {
    return false;
  }
  // The daemon uses its own configuration's robot profile; a scenario asking for another one
  // cannot be run against it.
  {
    daemon::NavigatorOptions daemon_view;
    if (!LoadNavigatorOptions(opts.config_path, "", PlannerKind::kCooperative, false, &daemon_view,
                              error)) {
      return false;
    }
    if (daemon_view.daemon.robot.name != nav.daemon.robot.name) {
      *error = "scenario robot.profile '" + scenario.robot.profile +
               "' differs from the daemon's '" + daemon_view.daemon.robot.name + "' (" +
               opts.config_path + ")";
      return false;
    }
  }
  transport::ParticipantOptions po = nav.daemon.dds;
  if (opts.domain_id >= 0) po.domain_id = opts.domain_id;
  auto participant = transport::Participant::Create(po, error);
  if (!participant) return false;
  const daemon::TopicNames& t = nav.daemon.topics;
  using transport::TopicKind;
  transport::Writer<OdometryMsg> odom_w(*participant, t.odom, TopicKind::kSensor);
  transport::Writer<LaserScanMsg> scan_w(*participant, t.scan, TopicKind::kSensor);
  transport::Writer<TrackedHumansMsg> tracks_w(*participant, t.human_tracks, TopicKind::kSensor);
  transport::Writer<OccupancyGridMsg> map_w(*participant, t.map, TopicKind::kLatched);
  transport::Writer<PoseStampedMsg> goal_w(*participant, t.goal_pose, TopicKind::kEvent);
  transport::Reader<CooperativePlanMsg> plan_r(*participant, t.local_plan,
                                               QueueOf(TopicKind::kEvent, 64));
  transport::Reader<PlannerStatusMsg> status_r(*participant, t.status,
                                               QueueOf(TopicKind::kLatched, 256));
  std::unique_ptr<transport::Reader<TwistMsg>> cmd_r;
  std::unique_ptr<transport::Reader<TwistStampedMsg>> cmd_stamped_r;
  if (t.cmd_vel_stamped) {
    cmd_stamped_r = std::make_unique<transport::Reader<TwistStampedMsg>>(
        *participant, t.cmd_vel, QueueOf(TopicKind::kCommand, 256));
  } else {
    cmd_r = std::make_unique<transport::Reader<TwistMsg>>(*participant, t.cmd_vel,
                                                          QueueOf(TopicKind::kCommand, 256));
  }
  for (const std::string* e : {&odom_w.error(), &scan_w.error(), &tracks_w.error(), &map_w.error(),
                               &goal_w.error(), &plan_r.error(), &status_r.error()}) {
    if (!e->empty()) {
      *error = "DDS: " + *e;
      return false;
    }
  }

  Simulation sim;
  if (!sim.Init(scenario, nav.daemon.robot, "cooperative", opts.seed,
                nav.daemon.navigation.goal_tolerance_m, error)) {
    return false;
  }
  // The daemon must be there before the clock starts: its goal reader is the last it creates.
  if (!goal_w.WaitForReaders(1, Duration::FromSeconds(opts.daemon_wait_s))) {
    *error = "no coopnavd on DDS domain " + std::to_string(participant->domain_id()) + " within " +
             std::to_string(opts.daemon_wait_s) + " s (topic " + t.goal_pose + ")";
    return false;
  }
  SystemClock system;
  sim.set_epoch(system.Now());
  map_w.Write(sim.map());
  MessageSink* sink = opts.sink;
  if (sink != nullptr) {
    sink->Begin(t);
    sink->Map(sim.map(), sim.Stamp());
  }

  const auto start = std::chrono::steady_clock::now();
  Twist2D command;
  OdometryMsg odom;
  LaserScanMsg scan;
  TrackedHumansMsg tracks;
  bool goal_sent = false;
  uint64_t last_overruns = 0;
  double next_second = 1.0;
  report::PlannerTiming& timing = sim.log().timing;
  while (!sim.Finished()) {
    std::this_thread::sleep_until(start + std::chrono::duration<double>(sim.time_s()));
    if (sim.OdometryDue(&odom)) {
      odom_w.Write(odom);
      if (sink != nullptr) sink->Odometry(odom);
    }
    if (sim.ScanDue(&scan)) {
      scan_w.Write(scan);
      if (sink != nullptr) sink->Scan(scan);
    }
    if (sim.TracksDue(&tracks)) {
      tracks_w.Write(tracks);
      if (sink != nullptr) sink->Tracks(tracks);
    }
    // The goal once the daemon has had a first odometry sample and the map.
    if (!goal_sent && sim.time_s() >= 0.2) {
      goal_w.Write(sim.Goal());
      if (sink != nullptr) sink->Goal(sim.Goal());
      goal_sent = true;
    }
    if (cmd_r) {
      while (auto c = cmd_r->queue().TryPop()) {
        command = c->msg.twist;
        if (sink != nullptr) sink->Command(command, sim.Stamp());
      }
    } else {
      while (auto c = cmd_stamped_r->queue().TryPop()) {
        command = c->msg.twist;
        if (sink != nullptr) sink->Command(command, sim.Stamp());
      }
    }
    while (auto p = plan_r.queue().TryPop()) {
      sim.OnLocalPlan(p->msg);
      if (sink != nullptr) sink->LocalPlan(p->msg);
    }
    while (auto s = status_r.queue().TryPop()) {
      if (s->msg.state == NavState::kGoalReached && goal_sent) sim.SetRobotArrived(true);
      if (s->msg.cycle_count > 0 && s->msg.cycle_time_ms > 0.0) {
        timing.plan_ms.push_back(s->msg.cycle_time_ms);
        timing.cycles = s->msg.cycle_count;
        last_overruns = std::max(last_overruns, s->msg.overrun_count);
      }
    }
    sim.Step(command);
    if (opts.on_second && sim.time_s() >= next_second) {
      opts.on_second(sim.time_s());
      next_second += 1.0;
    }
  }
  timing.overruns = last_overruns;
  // Leave the robot stopped and the daemon idle-free of our goal.
  result->log = std::move(sim.log());
  result->stats = sim.stats();
  result->wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return true;
}

}  // namespace coopnav::sim
