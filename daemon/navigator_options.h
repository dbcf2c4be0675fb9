// Every component's options as coopnavd.yaml holds them (daemon/config_loader.h reads them).
#pragma once

#include "daemon/daemon_options.h"
#include "global/global_planner_options.h"
#include "perception_bridge/perception_options.h"
#include "planner/cooperative_planner.h"

namespace coopnav::daemon {

struct NavigatorOptions {
  DaemonOptions daemon;
  perception::PerceptionOptions perception;
  global::GlobalPlannerOptions global_planner;
  planner::PlannerOptions planner;
};

}  // namespace coopnav::daemon
