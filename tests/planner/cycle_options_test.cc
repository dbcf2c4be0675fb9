#include "planner/cycle_options.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace coopnav::planner {
namespace {

// The reference defaults (docs/planner_solver.md, planner-formulas.md).
const char* kConfig = R"(
planner:
  max_humans_in_band: 8
  max_poses: 100
  min_poses: 3
  dt_ref_s: 0.3
  dt_hysteresis_s: 0.1
  min_dt_s: 0.01
  outer_iterations: 4
  inner_iterations: 5
  budget_ms: 50
  cruise_speed_mps: 0.7
  max_speed_mps: 0.7
  max_backward_speed_mps: 0.2
  max_angular_speed_rps: 1.2
  reinit_goal_moved_m: 1.0
  human_jump_m: 1.0
  human_horizon_s: 5.0
  effort_sharing: equal
  feasibility_check_poses: 3
  solver:
    linear_solver: cholmod_simplicial
    ordering: time_major
    gradient_tolerance: 1.0e-10
    step_tolerance: 1.0e-9
    relative_cost_tolerance: 1.0e-9
    initial_damping_factor: 1.0e-4
)";

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CycleOptionsTest, ReadsEveryKey) {
  auto root = OptionsReader::FromString(kConfig);
  auto planner = root.Child("planner");
  const CycleOptions o = ReadCycleOptions(planner);
  EXPECT_NO_THROW(root.Finish());
  EXPECT_EQ(o.max_humans_in_band, 8);
  EXPECT_EQ(o.max_poses, 100);
  EXPECT_DOUBLE_EQ(o.dt_ref_s, 0.3);
  EXPECT_EQ(o.budget, Duration::FromMilliseconds(50.0));
  EXPECT_EQ(o.effort_sharing, EffortSharing::kEqual);
  EXPECT_DOUBLE_EQ(o.human_horizon_s, 5.0);
  EXPECT_EQ(o.solver.linear_solver, LinearSolverType::kCholmodSimplicial);
  EXPECT_EQ(o.solver.ordering, VariableOrdering::kTimeMajor);
  EXPECT_EQ(o.solver.max_iterations, 5);
  EXPECT_DOUBLE_EQ(o.solver.initial_damping_factor, 1e-4);
}

TEST(CycleOptionsTest, RangeAndConsistencyErrorsNameTheKey) {
  std::string text = kConfig;
  text.replace(text.find("dt_hysteresis_s: 0.1"), 20, "dt_hysteresis_s: 0.4");
  text.replace(text.find("max_humans_in_band: 8"), 21, "max_humans_in_band: 99");
  text.replace(text.find("ordering: time_major"), 20, "ordering: metis");
  auto root = OptionsReader::FromString(text);
  auto planner = root.Child("planner");
  ReadCycleOptions(planner);
  const std::string err = ErrorOf([&] { root.Finish(); });
  EXPECT_NE(err.find("planner.dt_hysteresis_s: must be smaller than dt_ref_s"), std::string::npos)
      << err;
  EXPECT_NE(err.find("planner.max_humans_in_band: 99 is outside [0, 32]"), std::string::npos)
      << err;
  EXPECT_NE(err.find("planner.solver.ordering: 'metis' is not one of"), std::string::npos) << err;
}

TEST(CycleOptionsTest, UnknownAndMissingKeysAreRejected) {
  std::string text = kConfig;
  text.replace(text.find("human_jump_m: 1.0"), 17, "human_jump_mm: 1.0");
  auto root = OptionsReader::FromString(text);
  auto planner = root.Child("planner");
  ReadCycleOptions(planner);
  const std::string err = ErrorOf([&] { root.Finish(); });
  EXPECT_NE(err.find("planner.human_jump_mm: unknown key"), std::string::npos) << err;
  EXPECT_NE(err.find("planner.human_jump_m: missing required key"), std::string::npos) << err;
}

}  // namespace
}  // namespace coopnav::planner
