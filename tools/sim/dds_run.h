// The simulation in real time on DDS (`coopnav sim --realtime`): the simulator is the robot. It
// publishes odometry, laser scans, people tracks, the map and the goal on the topics of
// coopnavd.yaml's `topics:` section (participant from its `dds:` section) and integrates what a
// separate, unchanged coopnavd sends on cmd_vel; the people see its local plans. Stamps are
// system time (what a robot's drivers send).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "tools/sim/lockstep.h"
#include "tools/sim/message_sink.h"
#include "tools/sim/scenario.h"

namespace coopnav::sim {

struct RealtimeOptions {
  std::string config_path;  // the coopnavd.yaml the daemon runs with
  int domain_id = -1;       // -1: the configuration's dds.domain_id
  uint64_t seed = 1;
  double daemon_wait_s = 20.0;  // how long to wait for coopnavd's readers to appear
  std::function<void(double)> on_second;
  MessageSink* sink = nullptr;  // optional copy of every message sent and received
};

// Plan timings come from the daemon's status messages (its own cycle time and overrun count,
// one value per status message), not from this process.
bool RunRealtime(const Scenario& scenario, const RealtimeOptions& options, RunResult* result,
                 std::string* error);

}  // namespace coopnav::sim
