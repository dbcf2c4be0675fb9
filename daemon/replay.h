// coopnavd's deterministic replay mode: the Navigator driven in lockstep by a recording of its
// input topics instead of DDS.
//
//   - Inputs: the channels of the recording named like the configured input topics (odom, scan,
//     human tracks, human paths, map, goal, cancel), decoded from their CDR bytes. Other
//     channels are skipped.
//   - Time: a ManualClock set to the recording's log times; the loop ticks at loop.rate_hz on
//     the recording's timeline, from its first message to its last. Each tick sees what the
//     daemon's mailboxes would hold: the newest map and odometry since the last tick, every scan,
//     track message, cancel and goal, each stamped with its log time as arrival time.
//   - The global planner is stepped in the tick (no worker thread) and made independent of the
//     machine's speed: wall-clock budgets become evaluation budgets with a fixed seed (see
//     DeterministicOptions). The optimiser's budget runs on the manual clock, so it always does
//     its full iteration count.
//   - Outputs (cmd_vel, status, local_plan, plan) go to an MCAP file, stamped (log and publish
//     time) with the tick's time. Two runs of the same recording and configuration in two
//     processes write identical bytes.
//
// Without rate_free the replay is paced at the recording's own speed (sleeping on the steady
// clock between ticks); the output is the same either way.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "daemon/navigator_options.h"

namespace coopnav::daemon {

struct ReplayOptions {
  std::string input_path;
  std::string output_path;  // empty: no output file (behaviour only)
  bool rate_free = false;   // run as fast as possible instead of at the recording's speed
};

struct ReplaySummary {
  uint64_t input_messages = 0;    // delivered to the navigator
  uint64_t skipped_messages = 0;  // channels that are not inputs, or undecodable payloads
  uint64_t ticks = 0;
  uint64_t output_messages = 0;
  double duration_s = 0.0;  // of the recording's timeline that was replayed
};

// The global planner's options with every wall-clock limit replaced by work limits (seed 1 if
// unseeded, evaluation budget if none, no time-based warm-up, PRM* replaced by informed RRT*
// whose search runs on one thread).
global::GlobalPlannerOptions DeterministicOptions(global::GlobalPlannerOptions o);

// False with *error on an unreadable input, no input channel, or an unwritable output. `stop`
// (may be null) ends the replay early; the output is finalised either way.
bool RunReplay(const NavigatorOptions& options, const ReplayOptions& replay,
               const std::atomic<bool>* stop, ReplaySummary* summary, std::string* error);

}  // namespace coopnav::daemon
