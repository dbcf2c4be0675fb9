// What the daemon's lockstep tests (the Navigator driven cycle by cycle on a test clock) share:
// the shipped configuration with a deterministic global planner, and a walled room.
#pragma once

#include <cstdint>
#include <string>

#include "daemon/config_loader.h"
#include "daemon/navigator.h"
#include "global/ompl_log.h"

namespace coopnav::daemon::testing {

// The shipped config/coopnavd.yaml with a small deterministic global planner (RRT*, a work
// budget of 3000 evaluations and a seed; time_budget_s only a backstop) and fewer optimiser
// iterations (2 x 3): these tests are about the layers around the optimiser, and many cycles
// must fit in a test's time.
inline NavigatorOptions LockstepOptions(uint64_t seed, double time_budget_s = 5.0) {
  global::InstallOmplLogToSpdlog();  // OMPL's own handler prints every plan at DEBUG
  NavigatorOptions o =
      LoadConfig(std::string(COOPNAV_SOURCE_DIR) + "/config/coopnavd.yaml").options;
  auto& g = o.global_planner.planner;
  g.planner = global::PlannerType::kRrtStar;
  g.max_evaluations = 3000;
  g.time_budget_s = time_budget_s;
  g.warmup_time_s = 0.0;
  g.random_seed = seed;
  o.planner.cycle.outer_iterations = 2;
  o.planner.cycle.inner_iterations = 3;
  return o;
}

// A 12 x 8 m room with walls on all four sides (0.1 m cells, origin (-6, -4)).
inline OccupancyGridMsg WalledRoom() {
  OccupancyGridMsg m;
  m.header.frame_id = "map";
  m.resolution_m = 0.1f;
  m.width = 120;
  m.height = 80;
  m.origin = {-6.0, -4.0, 0.0};
  m.data.assign(m.width * m.height, 0);
  for (uint32_t x = 0; x < m.width; ++x) m.data[x] = m.data[(m.height - 1) * m.width + x] = 100;
  for (uint32_t y = 0; y < m.height; ++y) {
    m.data[y * m.width] = m.data[y * m.width + m.width - 1] = 100;
  }
  return m;
}

}  // namespace coopnav::daemon::testing
