// Zero heap allocations in a steady-state warm-started CooperativePlanner::Plan (the real
// terms, the standard problem with humans in bands, crowd and obstacles).
#include <gtest/gtest.h>

#include <memory>

#include "planner/cooperative_planner.h"
#include "tests/planner/planner_scenarios.h"
// This binary counts heap allocations (operator new and malloc).
#include "tests/planner/solver/counting_allocator.h"

namespace coopnav::planner {
namespace {

const SteadyClock kClock;

struct AllocationCounts {
  int unusable_cycles = 0;  // status not usable (e.g. infeasible): still counted below
  int steady_cycles = 0;
  long steady_allocations = 0;
  int rebuild_cycles = 0;
  long rebuild_allocations = 0;
};

// 40 warm-started cycles on the frozen standard problem with `people` people, `in_band` of them
// in bands; allocations counted per cycle, split by whether the structure changed.
AllocationCounts CountWarmCycles(int people, int in_band, VariableOrdering ordering,
                                 const CooperativePlanner** used,
                                 std::unique_ptr<CooperativePlanner>* keep) {
  scenarios::Scene s = scenarios::StandardProblem(people);
  PlannerOptions o;
  o.cycle.solver.ordering = ordering;
  o.cycle.budget = Duration::Max();
  o.cycle.max_humans_in_band = in_band;
  o.cycle.human_band_radius_m = 1000.0;  // everyone within reach gets a band
  // The scene is frozen (the robot never moves), so the crowd's slow band would be
  // re-initialised every cycle by the slow-band rule: that path rebuilds by design. This test is
  // about the warm path.
  o.cycle.reinit_slow_factor = 0.0;
  *keep = std::make_unique<CooperativePlanner>(scenarios::DiffDriveRobot(), o, &kClock);
  CooperativePlanner& planner = **keep;
  *used = &planner;
  CooperativePlanMsg msg;
  Time stamp = Time::FromSeconds(100.0);
  AllocationCounts c;
  for (int k = 0; k < 40; ++k) {
    const PlannerInput input = s.Input(stamp);
    const uint64_t version = planner.problem().structure_version();
    PlannerOutput out;
    const auto counts = counting_allocator::CountAllocations([&] { out = planner.Plan(input); });
    if (!IsUsable(out.status)) ++c.unusable_cycles;
    EXPECT_EQ(out.humans_in_band, in_band);
    if (planner.problem().structure_version() == version) {
      ++c.steady_cycles;
      c.steady_allocations += counts.news + counts.mallocs;
    } else {
      ++c.rebuild_cycles;
      c.rebuild_allocations += counts.news + counts.mallocs;
    }
    planner.FillPlanMessage(Header{stamp, "map"}, &msg);
    stamp = stamp + Duration::FromMilliseconds(1.0);  // warm start, nothing pruned
  }
  return c;
}

TEST(PlannerAllocation, SteadyStateWarmStartedPlanDoesNotAllocate) {
  const CooperativePlanner* planner = nullptr;
  std::unique_ptr<CooperativePlanner> keep;
  const AllocationCounts c =
      CountWarmCycles(4, 3, VariableOrdering::kAuto, &planner, &keep);  // one moving obstacle
  EXPECT_EQ(c.unusable_cycles, 0);
  EXPECT_GE(c.steady_cycles, 5);
  EXPECT_EQ(c.steady_allocations, 0);
  // The counter does see allocations: the first cycle builds the structure.
  EXPECT_GE(c.rebuild_cycles, 1);
  EXPECT_GT(c.rebuild_allocations, 0);
}

// A crowd of 16 in bands, on the people-first order (the human-human curvature kept within
// each person) and on whatever the shipped auto order picks for this warm band (time-major:
// the frozen scene stretches the robot's band to 40 poses, and people-first's estimated work,
// 22.5 M against 10.4 M multiply-adds, is the larger there): neither allocates in steady state.
// 16 people frozen while walking at the robot may make a cycle infeasible (the first poses
// overlap a person's prediction): a per-cycle outcome, counted like any other cycle here.
TEST(PlannerAllocation, SteadyStateWithACrowdInBandsDoesNotAllocate) {
  for (VariableOrdering ordering : {VariableOrdering::kPeopleFirst, VariableOrdering::kAuto}) {
    const CooperativePlanner* planner = nullptr;
    std::unique_ptr<CooperativePlanner> keep;
    const AllocationCounts c = CountWarmCycles(16, 16, ordering, &planner, &keep);
    EXPECT_GE(c.steady_cycles, 5) << ToString(ordering);
    EXPECT_EQ(c.steady_allocations, 0) << ToString(ordering);
    EXPECT_GE(c.rebuild_cycles, 1) << ToString(ordering);
    if (ordering == VariableOrdering::kPeopleFirst) {
      EXPECT_EQ(planner->solver().normal_equations().resolved_ordering(),
                VariableOrdering::kPeopleFirst);
    }
  }
}

}  // namespace
}  // namespace coopnav::planner
