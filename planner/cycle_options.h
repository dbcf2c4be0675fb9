// Reading CycleOptions (and the solver options inside it) from configuration, with every key
// required, range checked and consumed exactly once (common/options.h). Start-up code only.
// The keys mirror the struct fields; defaults and their meaning are in cycle.h and
// docs/planner_solver.md.
#pragma once

#include "common/options.h"
#include "planner/cycle.h"

namespace coopnav::planner {

// Reads the planning-cycle keys from `reader`'s map, including a nested `solver` map. Errors are
// recorded in the reader (the root's Finish() reports them all).
CycleOptions ReadCycleOptions(OptionsReader& reader);

}  // namespace coopnav::planner
