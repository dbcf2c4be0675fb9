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

// The same plan for the same inputs (replay, lockstep simulation): a seed, a single-threaded
// planner instead of PRM*, the work budget (max_evaluations, which must be set) deciding and
// the wall-clock budgets only a backstop.
GlobalPlannerOptions Deterministic(GlobalPlannerOptions o);

}  // namespace coopnav::global
