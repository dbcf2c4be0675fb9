// Every option of the global planner, read from the `global_planner:` map of the daemon's YAML
// (the global_planner: section of config/coopnavd.yaml documents each key and ships the defaults of these structs).
#pragma once

#include "common/options.h"
#include "global/costmap.h"
#include "global/global_planner.h"
#include "global/human_costs.h"
#include "global/replan_policy.h"

namespace coopnav::global {

struct GlobalPlannerOptions {
  CostmapOptions costmap;
  HumanCostOptions humans;
  OmplPlannerOptions planner;
  ReplanOptions replan;
};

// `reader` is the global_planner map itself (the caller does root.Child("global_planner") and
// later root.Finish()). Every key is required and range checked; errors name the key.
GlobalPlannerOptions ReadGlobalPlannerOptions(OptionsReader& reader);

}  // namespace coopnav::global
