// Zero heap allocations in a steady-state warm-started CooperativePlanner::Plan (the real
// terms, the standard problem with humans in bands, crowd and obstacles).
#include <gtest/gtest.h>

#include "planner/cooperative_planner.h"
#include "tests/planner/planner_scenarios.h"
// This binary counts heap allocations (operator new and malloc).
#include "tests/planner/solver/counting_allocator.h"

namespace coopnav::planner {
namespace {

const SteadyClock kClock;

TEST(PlannerAllocation, SteadyStateWarmStartedPlanDoesNotAllocate) {
  scenarios::Scene s = scenarios::StandardProblem(4);
  PlannerOptions o;
  o.cycle.budget = Duration::Max();
  o.cycle.max_humans_in_band = 3;  // the fourth person is a moving obstacle
  // The scene is frozen (the robot never moves), so the crowd's slow band would be
  // re-initialised every cycle by the slow-band rule: that path rebuilds by design. This test is
  // about the warm path.
  o.cycle.reinit_slow_factor = 0.0;
  CooperativePlanner planner(scenarios::DiffDriveRobot(), o, &kClock);
  CooperativePlanMsg msg;
  Time stamp = Time::FromSeconds(100.0);
  int steady_cycles = 0;
  long steady_allocations = 0;
  int rebuild_cycles = 0;
  long rebuild_allocations = 0;
  for (int k = 0; k < 40; ++k) {
    const PlannerInput input = s.Input(stamp);
    const uint64_t version = planner.problem().structure_version();
    PlannerOutput out;
    const auto counts = counting_allocator::CountAllocations([&] { out = planner.Plan(input); });
    ASSERT_TRUE(IsUsable(out.status)) << ToString(out.status);
    ASSERT_EQ(out.humans_in_band, 3);
    if (planner.problem().structure_version() == version) {
      ++steady_cycles;
      steady_allocations += counts.news + counts.mallocs;
    } else {
      ++rebuild_cycles;
      rebuild_allocations += counts.news + counts.mallocs;
    }
    planner.FillPlanMessage(Header{stamp, "map"}, &msg);
    stamp = stamp + Duration::FromMilliseconds(1.0);  // warm start, nothing pruned
  }
  EXPECT_GE(steady_cycles, 5);
  EXPECT_EQ(steady_allocations, 0);
  // The counter does see allocations: the first cycle builds the structure.
  EXPECT_GE(rebuild_cycles, 1);
  EXPECT_GT(rebuild_allocations, 0);
}

}  // namespace
}  // namespace coopnav::planner
