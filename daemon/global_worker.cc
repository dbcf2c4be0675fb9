#include "daemon/global_worker.h"

#include <chrono>

#include "global/path_utils.h"

namespace coopnav::daemon {

GlobalPlanWorker::GlobalPlanWorker(const global::GlobalPlannerOptions& options, const Clock* clock)
    : options_(options),
      clock_(clock),
      planner_(options.costmap, options.humans, options.planner),
      policy_(options.replan, *clock) {}

GlobalPlanWorker::~GlobalPlanWorker() { Stop(); }

void GlobalPlanWorker::Step() {
  bool publish = false;
  if (map_in_.CopyIfNewer(&map_seen_, &map_)) {
    const std::string error = planner_.SetMap(map_);
    if (!error.empty()) {
      snapshot_.status = global::GlobalPlanStatus::kNoMap;
      snapshot_.message = "unusable map: " + error;
      publish = true;
    }
  }
  if (robot_in_.CopyIfNewer(&robot_seen_, &robot_)) {
    have_robot_ = true;
    planner_.SetHumans(robot_.humans);
  }
  if (goal_in_.CopyIfNewer(&goal_seen_, &goal_)) {
    if (goal_.active) {
      policy_.SetGoal(goal_.goal);
    } else {
      policy_.ClearGoal();
    }
    snapshot_.goal_sequence = goal_.sequence;
    snapshot_.path.clear();
    snapshot_.has_result = false;
    snapshot_.status = global::GlobalPlanStatus::kNoMap;
    snapshot_.message = goal_.active ? "planning" : "no goal";
    publish = true;
  }
  if (goal_.active && have_robot_ && planner_.has_map()) {
    const auto& path = policy_.current_path();
    const size_t from = path.empty() ? 0 : global::ClosestSegment(robot_.pose.Position(), path);
    const bool blocked = !path.empty() && global::IsPathBlocked(planner_.costmap(), path, from);
    const global::ReplanReason reason = policy_.Check(robot_.pose, blocked);
    if (reason != global::ReplanReason::kNone) {
      policy_.BeginPlan();
      global::GlobalPlanResult result = planner_.Plan(robot_.pose, goal_.goal);
      snapshot_.status = result.status;
      snapshot_.message = result.message;
      snapshot_.last_reason = reason;
      snapshot_.has_result = true;
      ++snapshot_.plans;
      policy_.FinishPlan(result.status, std::move(result.via_points));
      snapshot_.path = policy_.current_path();
      publish = true;
    }
  } else if (goal_.active && !planner_.has_map() && snapshot_.message != "no map yet") {
    snapshot_.status = global::GlobalPlanStatus::kNoMap;
    snapshot_.message = "no map yet";
    publish = true;
  }
  if (publish) paths_out_.Put(snapshot_);
  // After the result is out: a rebuild takes up to the warm-up time, which no one waits for.
  planner_.BoundRoadmap();
}

void GlobalPlanWorker::Start(Duration period) {
  stop_ = false;
  thread_ = std::thread([this, period] {
    auto next = std::chrono::steady_clock::now();
    while (!stop_.load(std::memory_order_acquire)) {
      Step();
      next += std::chrono::nanoseconds(period.ns);
      const auto now = std::chrono::steady_clock::now();
      if (next < now) next = now;  // a long plan: re-anchor rather than spin
      std::this_thread::sleep_until(next);
    }
  });
}

void GlobalPlanWorker::Stop() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
}

}  // namespace coopnav::daemon
