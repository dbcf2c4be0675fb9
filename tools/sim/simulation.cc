#include "tools/sim/simulation.h"

#include <algorithm>
#include <cmath>

#include "perception_bridge/grid_search.h"

namespace coopnav::sim {
namespace {

double Uniform(std::mt19937_64& rng, double half_width) {
  if (half_width <= 0.0) return 0.0;
  return std::uniform_real_distribution<double>(-half_width, half_width)(rng);
}

Vec2 Jittered(std::mt19937_64& rng, Vec2 p, const Jitter& j) {
  const double dx = Uniform(rng, j.x_m);
  const double dy = Uniform(rng, j.y_m);
  return {p.x + dx, p.y + dy};
}

int64_t PeriodNs(double rate_hz) { return Duration::FromSeconds(1.0 / rate_hz).ns; }

}  // namespace

Polyline HumanGlobalPath(const HumanSpec& spec, const World& world) {
  std::vector<Vec2> points;
  if (!spec.waypoints_in_map.empty()) {
    points.push_back(spec.start_in_map);
    points.insert(points.end(), spec.waypoints_in_map.begin(), spec.waypoints_in_map.end());
    points.push_back(spec.goal_in_map);
    return Polyline(std::move(points));
  }
  perception::GridSearchOptions o;
  o.inflation_m = spec.radius_m + 0.1;
  perception::GridSearch search(o);
  if (search.SetMap(world.grid()) == CycleStatus::kOk &&
      search.FindPath(spec.start_in_map, spec.goal_in_map, points) && points.size() >= 2) {
    points.front() = spec.start_in_map;
    points.back() = spec.goal_in_map;
    return Polyline(std::move(points));
  }
  return Polyline({spec.start_in_map, spec.goal_in_map});
}

bool Simulation::Init(const Scenario& scenario, const RobotProfile& profile,
                      const std::string& planner, uint64_t seed, double goal_tolerance_m,
                      std::string* error) {
  scenario_ = scenario;
  rng_.seed(seed);
  if (!world_.Build(scenario.world, error)) return false;

  // The seed's randomisation, always drawn in the same order.
  RobotSpec& r = scenario_.robot;
  const Vec2 start = Jittered(rng_, r.start_in_map.Position(), r.start_jitter);
  r.start_in_map = {start.x, start.y, r.start_in_map.theta + Uniform(rng_, r.start_jitter.yaw_rad)};
  const Vec2 goal = Jittered(rng_, r.goal_in_map.Position(), r.goal_jitter);
  r.goal_in_map = {goal.x, goal.y, r.goal_in_map.theta};
  for (HumanSpec& h : scenario_.humans) {
    h.start_in_map = Jittered(rng_, h.start_in_map, h.start_jitter);
    h.goal_in_map = Jittered(rng_, h.goal_in_map, h.goal_jitter);
    h.speed_mps = std::max(0.1, h.speed_mps + Uniform(rng_, h.speed_jitter_mps));
    h.start_delay_s = std::max(0.0, h.start_delay_s + Uniform(rng_, h.start_delay_jitter_s));
    // Always drawn, so the sequence does not depend on the probability.
    const double draw = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
    if (h.model == HumanModel::kCooperative && draw < h.refuse_probability) {
      h.model = HumanModel::kRefusing;
    }
  }
  double window_start = scenario_.replay.window_start_s;
  if (scenario_.replay.enabled) {
    window_start =
        std::max(0.0, window_start + Uniform(rng_, scenario_.replay.window_start_jitter_s));
    if (!crowd_.Load(scenario_.replay, window_start, error)) return false;
    have_crowd_ = true;
  }

  if (world_.Blocked(r.start_in_map.Position())) {
    *error = "robot.start_pose is inside an obstacle or outside the world bounds";
    return false;
  }
  if (world_.Blocked(r.goal_in_map.Position())) {
    *error = "robot.goal_pose is inside an obstacle or outside the world bounds";
    return false;
  }
  robot_ = std::make_unique<RobotModel>(profile, r.brake_accel_factor, r.start_in_map);
  goal_ = r.goal_in_map;
  goal_tolerance_m_ = goal_tolerance_m;
  humans_.clear();
  for (const HumanSpec& h : scenario_.humans) {
    if (world_.Blocked(h.start_in_map) || world_.Blocked(h.goal_in_map)) {
      *error = "human " + std::to_string(h.id) +
               ": start or goal inside an obstacle or outside the bounds";
      return false;
    }
    humans_.emplace_back(h, HumanGlobalPath(h, world_));
  }
  last_proposal_s_.assign(humans_.size(), -1e9);

  const SensorSpec& s = scenario_.sensors;
  odom_ = {PeriodNs(s.odom_rate_hz), 0};
  scan_ = {PeriodNs(s.laser.rate_hz), 0};
  tracks_ = {PeriodNs(s.tracks_rate_hz), 0};
  sample_every_ = std::max<int64_t>(1, std::llround(scenario_.sample_period_s / scenario_.step_s));
  step_ = 0;
  finished_ = false;
  stats_ = {};

  log_ = {};
  log_.scenario = scenario_.name;
  log_.planner = planner;
  log_.seed = seed;
  log_.world = world_.Geometry();
  log_.robot_radius_m = profile.footprint.radius_m;
  log_.robot_start_in_map = r.start_in_map;
  log_.robot_goal_in_map = goal_;
  log_.goal_tolerance_m = goal_tolerance_m;
  log_.time_limit_s = scenario_.time_limit_s;
  log_.sample_dt_s = static_cast<double>(sample_every_) * scenario_.step_s;
  for (const SimHuman& h : humans_) {
    report::HumanInfo info;
    info.track_id = h.spec().id;
    info.radius_m = h.spec().radius_m;
    info.model = ToString(h.spec().model);
    info.start_time_s = h.spec().start_delay_s;
    log_.humans.push_back(info);
  }
  for (size_t k = 0; k < crowd_.size(); ++k) {
    report::HumanInfo info;
    info.track_id = crowd_.track_id(k);
    info.radius_m = crowd_.radius_m();
    info.model = "replay";
    log_.humans.push_back(info);
  }
  ComputeNominal(scenario_);
  LogSample();
  return true;
}

void Simulation::ComputeNominal(const Scenario& randomised) {
  // The same people, the same crowd, no robot: what they do when nobody is in their way.
  std::vector<SimHuman> alone;
  for (const SimHuman& h : humans_) alone.emplace_back(h.spec(), h.global_path());
  const double dt = randomised.step_s;
  const double limit = 3.0 * randomised.time_limit_s;
  std::vector<Neighbour> others;
  const Neighbour no_robot;
  for (double t = 0.0; t < limit; t += dt) {
    bool all_done = true;
    for (size_t i = 0; i < alone.size(); ++i) {
      others.clear();
      for (size_t j = 0; j < alone.size(); ++j) {
        if (j != i)
          others.push_back(
              {true, alone[j].position(), alone[j].velocity(), alone[j].spec().radius_m});
      }
      for (size_t k = 0; k < crowd_.size(); ++k) {
        const auto st = crowd_.At(k, t);
        if (st.active)
          others.push_back(
              {true, st.pose_in_map.Position(), st.velocity_in_map, crowd_.radius_m()});
      }
      alone[i].Step(t, dt, world_, others, no_robot);
      all_done = all_done && alone[i].done();
    }
    if (all_done) break;
  }
  for (size_t i = 0; i < alone.size(); ++i) {
    if (!alone[i].done()) continue;  // never arrives even alone: no nominal run
    log_.humans[i].nominal_path_length_m = alone[i].path_length_m();
    log_.humans[i].nominal_time_s = alone[i].goal_time_s() - alone[i].start_time_s();
  }
}

PoseStampedMsg Simulation::Goal() const {
  PoseStampedMsg g;
  g.header = {Stamp(), "map"};
  g.pose = goal_;
  return g;
}

bool Simulation::OdometryDue(OdometryMsg* out) {
  if (!odom_.Due(now_ns())) return false;
  *out = MakeOdometry(robot_->pose(), robot_->velocity_in_base(), Stamp());
  return true;
}

bool Simulation::ScanDue(LaserScanMsg* out) {
  if (!scan_.Due(now_ns())) return false;
  discs_.clear();
  Neighbours(&neighbours_);
  for (size_t i = 0; i < neighbours_.size(); ++i) {
    if (neighbours_[i].present)
      discs_.push_back({neighbours_[i].position, neighbours_[i].radius_m});
  }
  SimulateScan(world_, discs_, robot_->pose(), scenario_.sensors.laser, Stamp(), &rng_, out);
  return true;
}

bool Simulation::TracksDue(TrackedHumansMsg* out) {
  if (!tracks_.Due(now_ns())) return false;
  tracked_.clear();
  for (const SimHuman& h : humans_) {
    tracked_.push_back(
        {h.spec().id, h.pose(), h.velocity(), h.yaw_rate_radps(), h.spec().radius_m});
  }
  const double t = time_s();
  for (size_t k = 0; k < crowd_.size(); ++k) {
    const auto st = crowd_.At(k, t);
    if (st.active) {
      tracked_.push_back({crowd_.track_id(k), st.pose_in_map, st.velocity_in_map, st.yaw_rate_radps,
                          crowd_.radius_m()});
    }
  }
  *out = MakeTracks(tracked_, robot_->pose().Position(), scenario_.sensors.tracks_range_m,
                    scenario_.sensors.tracks_noise_m, Stamp(), &rng_);
  return true;
}

void Simulation::Neighbours(std::vector<Neighbour>* out) const {
  out->clear();
  for (const SimHuman& h : humans_)
    out->push_back({true, h.position(), h.velocity(), h.spec().radius_m});
  const double t = time_s();
  for (size_t k = 0; k < crowd_.size(); ++k) {
    const auto st = crowd_.At(k, t);
    out->push_back({st.active, st.pose_in_map.Position(), st.velocity_in_map, crowd_.radius_m()});
  }
}

void Simulation::OnLocalPlan(const CooperativePlanMsg& plan) {
  const double now = time_s();
  const double plan_t = (plan.header.stamp - epoch_).Seconds();
  const Neighbour robot{true, robot_->pose().Position(), robot_->velocity_in_map(),
                        robot_->profile().footprint.radius_m};
  for (const HumanTrajectoryMsg& band : plan.humans) {
    if (band.points.size() < 2) continue;
    for (size_t i = 0; i < humans_.size(); ++i) {
      if (humans_[i].spec().id != band.human_id) continue;
      // The band from now on (a DDS plan arrives a little after it was stamped).
      band_.clear();
      band_times_.clear();
      for (const auto& p : band.points) {
        const double t = plan_t + p.time_from_start.Seconds();
        if (t >= now - 1e-9) {
          band_.push_back(p.pose.Position());
          band_times_.push_back(t);
        }
      }
      humans_[i].OnProposal(now, band_, band_times_, robot, world_);
      if (now - last_proposal_s_[i] >= 1.0 - 1e-9) {
        last_proposal_s_[i] = now;
        report::Proposal pr;
        pr.time_s = now;
        pr.track_id = band.human_id;
        for (const auto& p : band.points) {
          pr.positions_in_map.push_back(p.pose.Position());
          pr.times_s.push_back(plan_t + p.time_from_start.Seconds());
        }
        log_.proposals.push_back(std::move(pr));
      }
    }
  }
}

void Simulation::SetRobotArrived(bool arrived) {
  if (arrived && !stats_.robot_arrived) {
    stats_.robot_arrived = true;
    stats_.robot_arrival_s = time_s();
  }
}

void Simulation::StepHumans(double t, double dt, bool with_robot) {
  const Neighbour robot{with_robot, robot_->pose().Position(), robot_->velocity_in_map(),
                        robot_->profile().footprint.radius_m};
  std::vector<Neighbour> others;
  for (size_t i = 0; i < humans_.size(); ++i) {
    others.clear();
    for (size_t j = 0; j < humans_.size(); ++j) {
      if (j != i)
        others.push_back(
            {true, humans_[j].position(), humans_[j].velocity(), humans_[j].spec().radius_m});
    }
    for (size_t k = 0; k < crowd_.size(); ++k) {
      const auto st = crowd_.At(k, t);
      if (st.active)
        others.push_back({true, st.pose_in_map.Position(), st.velocity_in_map, crowd_.radius_m()});
    }
    humans_[i].Step(t, dt, world_, others, robot);
  }
}

double Simulation::ClosestSurface() const {
  double best = 1e9;
  const Vec2 r = robot_->pose().Position();
  const double rr = robot_->profile().footprint.radius_m;
  for (const SimHuman& h : humans_) {
    best = std::min(best, (h.position() - r).Norm() - rr - h.spec().radius_m);
  }
  const double t = time_s();
  for (size_t k = 0; k < crowd_.size(); ++k) {
    const auto st = crowd_.At(k, t);
    if (st.active)
      best = std::min(best, (st.pose_in_map.Position() - r).Norm() - rr - crowd_.radius_m());
  }
  return best;
}

void Simulation::Step(const Twist2D& command) {
  if (finished_) return;
  const double t = time_s();
  const double dt = scenario_.step_s;
  StepHumans(t, dt, /*with_robot=*/true);
  // The base; motion into a wall is refused (the robot stops against it).
  Twist2D v;
  const Pose2D next = robot_->Predict(command, dt, &v);
  const double radius = robot_->profile().footprint.radius_m;
  const double clearance_now = world_.Distance(robot_->pose().Position(), radius + 0.5);
  const double clearance_next = world_.Distance(next.Position(), radius + 0.5);
  if (clearance_next < radius && clearance_next < clearance_now) {
    ++stats_.wall_contacts;
    robot_->Apply(robot_->pose(), Twist2D{});
  } else {
    robot_->Apply(next, v);
  }
  ++step_;
  const double now = time_s();
  if ((robot_->pose().Position() - goal_.Position()).Norm() <= goal_tolerance_m_)
    SetRobotArrived(true);
  if (ClosestSurface() < 0.0) {
    stats_.collision = true;
    stats_.end_reason = "collision";
    finished_ = true;
  }
  bool humans_done = true;
  for (const SimHuman& h : humans_) humans_done = humans_done && h.done();
  if (!finished_ && stats_.robot_arrived && humans_done) {
    stats_.end_reason = "goal reached";
    finished_ = true;
  }
  if (!finished_ && now >= scenario_.time_limit_s - 1e-9) {
    stats_.end_reason = stats_.robot_arrived
                            ? "goal reached, people still walking at the time limit"
                            : "time limit";
    finished_ = true;
  }
  if (finished_ || step_ % sample_every_ == 0) LogSample();
  if (finished_) {
    for (size_t i = 0; i < humans_.size(); ++i) {
      log_.humans[i].reaches_goal = humans_[i].done();
      log_.humans[i].goal_reached_time_s = humans_[i].goal_time_s();
    }
  }
}

void Simulation::LogSample() {
  report::Sample s;
  s.time_s = time_s();
  s.robot.pose_in_map = robot_->pose();
  s.robot.velocity_in_map = robot_->velocity_in_map();
  s.robot.forward_speed_mps = robot_->velocity_in_base().vx;
  s.robot.angular_speed_radps = robot_->velocity_in_base().omega;
  for (const SimHuman& h : humans_) {
    report::AgentSample a;
    a.pose_in_map = h.pose();
    a.velocity_in_map = h.velocity();
    a.forward_speed_mps = h.velocity().Norm();
    a.angular_speed_radps = h.yaw_rate_radps();
    s.humans.push_back(a);
  }
  for (size_t k = 0; k < crowd_.size(); ++k) {
    const auto st = crowd_.At(k, s.time_s);
    report::AgentSample a;
    a.active = st.active;
    a.pose_in_map = st.pose_in_map;
    a.velocity_in_map = st.velocity_in_map;
    a.forward_speed_mps = st.velocity_in_map.Norm();
    a.angular_speed_radps = st.yaw_rate_radps;
    s.humans.push_back(a);
  }
  const double c = ClosestSurface();
  s.closest_surface_m = c;
  log_.samples.push_back(std::move(s));
}

}  // namespace coopnav::sim
