// Per-cycle outcomes. A planning cycle never throws; it returns one of these and the loop acts
// on it (publish the command, stop the robot, report). Values match PlannerStatus.CYCLE_*.
#pragma once

#include <cstdint>
#include <string_view>

namespace coopnav {

enum class CycleStatus : uint8_t {
  kOk = 0,
  kTimeout = 1,          // the solver hit its wall-clock budget; result is the best so far
  kInfeasible = 2,       // the plan violates a hard constraint (collision, limits)
  kStaleInput = 3,       // an input is older than its timeout
  kInvalidInput = 4,     // an input failed validation (NaN, out of range)
  kNoGoal = 5,           // nothing to do
  kNoPath = 6,           // no global path to the goal
  kSolverFailure = 7,    // the optimiser failed numerically (singular system, NaN)
};

constexpr std::string_view ToString(CycleStatus s) {
  switch (s) {
    case CycleStatus::kOk: return "ok";
    case CycleStatus::kTimeout: return "timeout";
    case CycleStatus::kInfeasible: return "infeasible";
    case CycleStatus::kStaleInput: return "stale_input";
    case CycleStatus::kInvalidInput: return "invalid_input";
    case CycleStatus::kNoGoal: return "no_goal";
    case CycleStatus::kNoPath: return "no_path";
    case CycleStatus::kSolverFailure: return "solver_failure";
  }
  return "unknown";
}

// True when the command computed this cycle may be sent to the motors.
constexpr bool IsUsable(CycleStatus s) { return s == CycleStatus::kOk || s == CycleStatus::kTimeout; }

}  // namespace coopnav
