// The global planner's thread: owns the GlobalPlanner (costmap, OMPL) and the ReplanPolicy, and
// decides on its own when to replan from the newest robot pose, goal, map and static humans the
// loop hands it. The loop never waits on it: it reads the newest path from a mailbox.
//
// Step() is one round of that work. Start() runs it on a thread at a fixed rate (the daemon);
// lockstep simulations and replays call Step() themselves, so results are deterministic.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "common/mailbox.h"
#include "common/messages.h"
#include "common/time.h"
#include "global/global_planner.h"
#include "global/global_planner_options.h"
#include "global/human_costs.h"
#include "global/replan_policy.h"

namespace coopnav::daemon {

struct GlobalPathSnapshot {
  uint64_t goal_sequence = 0;   // the goal this path belongs to
  global::GlobalPlanStatus status = global::GlobalPlanStatus::kNoMap;
  std::string message;
  std::vector<Pose2D> path;     // via-points in the map frame; empty when none
  bool has_result = false;      // a plan finished for goal_sequence (status/path are its outcome)
  uint64_t plans = 0;           // plans completed since start
  global::ReplanReason last_reason = global::ReplanReason::kNone;
};

class GlobalPlanWorker {
 public:
  GlobalPlanWorker(const global::GlobalPlannerOptions& options, const Clock* clock);
  ~GlobalPlanWorker();

  // From the loop thread (cheap: mailbox puts).
  void SetMap(const OccupancyGridMsg& map) { map_in_.Put(map); }
  void SetGoal(const Pose2D& goal, uint64_t goal_sequence) { goal_in_.Put(GoalRequest{true, goal, goal_sequence}); }
  void ClearGoal(uint64_t goal_sequence) { goal_in_.Put(GoalRequest{false, {}, goal_sequence}); }
  void UpdateRobot(const Pose2D& pose, std::vector<global::PlanningHuman> humans) {
    robot_in_.Put(RobotState{pose, std::move(humans)});
  }
  const LatestValueMailbox<GlobalPathSnapshot>& paths() const { return paths_out_; }

  // One round: apply new inputs, ask the policy, plan if needed, publish the outcome.
  void Step();

  void Start(Duration period);
  void Stop();

 private:
  struct GoalRequest {
    bool active = false;
    Pose2D goal;
    uint64_t sequence = 0;
  };
  struct RobotState {
    Pose2D pose;
    std::vector<global::PlanningHuman> humans;
  };

  global::GlobalPlannerOptions options_;
  const Clock* clock_;
  global::GlobalPlanner planner_;
  global::ReplanPolicy policy_;

  LatestValueMailbox<OccupancyGridMsg> map_in_;
  LatestValueMailbox<GoalRequest> goal_in_;
  LatestValueMailbox<RobotState> robot_in_;
  LatestValueMailbox<GlobalPathSnapshot> paths_out_;

  // Worker-thread state.
  uint64_t map_seen_ = 0, goal_seen_ = 0, robot_seen_ = 0;
  OccupancyGridMsg map_;
  GoalRequest goal_;
  RobotState robot_;
  bool have_robot_ = false;
  GlobalPathSnapshot snapshot_;

  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace coopnav::daemon
