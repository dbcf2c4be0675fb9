// The simulated world of one run, independent of who plans for the robot: the scenario with its
// per-seed randomisation, the robot base, the people, the sensors on their own schedules, and
// the run log every step fills. The lockstep runner (lockstep.h) and the DDS mode (dds_run.h)
// both drive it: ask which sensor messages are due, hand over the plan and the command, Step().
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "common/messages.h"
#include "common/robot_profile.h"
#include "tools/report/run_log.h"
#include "tools/sim/humans.h"
#include "tools/sim/replay.h"
#include "tools/sim/robot_model.h"
#include "tools/sim/scenario.h"
#include "tools/sim/sensors.h"
#include "tools/sim/world.h"

namespace coopnav::sim {

// What the sim knows about how the run went beyond the RunLog.
struct SimStats {
  bool collision = false;  // robot and a person overlapped (the run stops)
  int wall_contacts = 0;   // steps whose robot motion was refused because of a wall
  bool robot_arrived = false;
  double robot_arrival_s = 0.0;
  std::string end_reason;  // "goal reached", "time limit", "collision"
};

class Simulation {
 public:
  // Applies the seed's randomisation, builds the world, the robot and the people, and runs each
  // person once without the robot (their nominal path length and time). `goal_tolerance_m`:
  // the navigator's, for the end condition and the log.
  bool Init(const Scenario& scenario, const RobotProfile& profile, const std::string& planner,
            uint64_t seed, double goal_tolerance_m, std::string* error);

  double time_s() const { return static_cast<double>(step_) * scenario_.step_s; }
  // Message stamps: `epoch` + simulated time.
  void set_epoch(Time epoch) { epoch_ = epoch; }
  Time Stamp() const { return epoch_ + Duration::FromSeconds(time_s()); }
  Time epoch() const { return epoch_; }

  // Sensor messages due at the current time (each at most once per call).
  bool OdometryDue(OdometryMsg* out);
  bool ScanDue(LaserScanMsg* out);
  bool TracksDue(TrackedHumansMsg* out);
  const OccupancyGridMsg& map() const { return world_.grid(); }
  PoseStampedMsg Goal() const;

  // A local plan from the robot's planner: proposals to the people, logged (at most one per
  // human per second).
  void OnLocalPlan(const CooperativePlanMsg& plan);
  // Whether the navigator says the goal is reached (ends the robot's part of the run).
  void SetRobotArrived(bool arrived);

  // One physics step under `command` (robot base frame).
  void Step(const Twist2D& command);
  bool Finished() const { return finished_; }

  const RobotModel& robot() const { return *robot_; }
  const World& world() const { return world_; }
  const Scenario& scenario() const { return scenario_; }
  const std::vector<SimHuman>& humans() const { return humans_; }
  const ReplayCrowd& crowd() const { return crowd_; }
  // Every person (scenario humans, then replayed pedestrians) as a neighbour at this time.
  void Neighbours(std::vector<Neighbour>* out) const;

  report::RunLog& log() { return log_; }
  const report::RunLog& log() const { return log_; }
  const SimStats& stats() const { return stats_; }

 private:
  struct Periodic {
    int64_t period_ns = 0;
    int64_t next_ns = 0;
    bool Due(int64_t now_ns) {
      if (now_ns < next_ns) return false;
      next_ns += period_ns;
      if (next_ns <= now_ns) next_ns = now_ns + period_ns;  // never burst after a stall
      return true;
    }
  };
  int64_t now_ns() const { return Duration::FromSeconds(time_s()).ns; }
  void StepHumans(double t, double dt, bool with_robot);
  void LogSample();
  double ClosestSurface() const;
  void ComputeNominal(const Scenario& randomised);

  Scenario scenario_;
  World world_;
  std::unique_ptr<RobotModel> robot_;
  std::vector<SimHuman> humans_;
  ReplayCrowd crowd_;
  bool have_crowd_ = false;
  Pose2D goal_;
  double goal_tolerance_m_ = 0.2;
  std::mt19937_64 rng_;
  Time epoch_ = Time::FromSeconds(1'700'000'000.0);
  int64_t step_ = 0;
  int64_t sample_every_ = 10;
  Periodic odom_, scan_, tracks_;
  std::vector<double> last_proposal_s_;  // per scenario human
  std::vector<Neighbour> neighbours_;    // reused
  std::vector<Disc> discs_;
  std::vector<TrackedAgent> tracked_;
  std::vector<Vec2> band_;
  std::vector<double> band_times_;  // absolute simulation time of each band_ position
  bool finished_ = false;
  report::RunLog log_;
  SimStats stats_;
};

// Builds a person's global path: start, waypoints, goal; without waypoints an A* route on the
// world's grid (inflated by the person's radius + 0.1 m), straight if that fails.
Polyline HumanGlobalPath(const HumanSpec& spec, const World& world);

}  // namespace coopnav::sim
