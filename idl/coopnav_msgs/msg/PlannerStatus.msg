# State of the navigation daemon: sent on every state change and as a 1 Hz summary.

uint8 STATE_IDLE = 0
uint8 STATE_NAVIGATING = 1
uint8 STATE_GOAL_REACHED = 2
uint8 STATE_BLOCKED = 3
uint8 STATE_FAILED = 4

uint8 CYCLE_OK = 0
uint8 CYCLE_TIMEOUT = 1
uint8 CYCLE_INFEASIBLE = 2
uint8 CYCLE_STALE_INPUT = 3
uint8 CYCLE_INVALID_INPUT = 4
uint8 CYCLE_NO_GOAL = 5
uint8 CYCLE_NO_PATH = 6
uint8 CYCLE_SOLVER_FAILURE = 7

std_msgs/Header header
uint8 state
# Why the daemon is in this state, for people ("no global path to goal", "odometry stale").
string reason
# Outcome of the last planning cycle (CYCLE_*).
uint8 cycle_status
# Wall time the last cycle took [ms].
float64 cycle_time_ms
# Solver iterations in the last cycle.
uint32 iterations
# Cycles that overran the loop period since start.
uint64 overrun_count
# Cycles run since start.
uint64 cycle_count
