#include "planner/cycle_options.h"

namespace coopnav::planner {

CycleOptions ReadCycleOptions(OptionsReader& reader) {
  CycleOptions o;
  o.max_humans_in_band =
      static_cast<int>(reader.GetInt("max_humans_in_band", 0, CycleOptions::kMaxHumansInBand));
  o.max_poses = static_cast<int>(reader.GetInt("max_poses", 3, 1000));
  o.min_poses = static_cast<int>(reader.GetInt("min_poses", 2, 1000));
  if (o.min_poses > o.max_poses) reader.AddError("min_poses", "must not exceed max_poses");
  o.dt_ref_s = reader.GetDouble("dt_ref_s", 0.01, 5.0);
  o.dt_hysteresis_s = reader.GetDouble("dt_hysteresis_s", 0.0, 5.0);
  if (o.dt_hysteresis_s >= o.dt_ref_s) {
    reader.AddError("dt_hysteresis_s", "must be smaller than dt_ref_s");
  }
  o.min_dt_s = reader.GetDouble("min_dt_s", 1e-4, 1.0);
  if (o.min_dt_s >= o.dt_ref_s - o.dt_hysteresis_s) {
    reader.AddError("min_dt_s", "must be smaller than dt_ref_s - dt_hysteresis_s");
  }
  o.outer_iterations = static_cast<int>(reader.GetInt("outer_iterations", 1, 100));
  o.inner_iterations = static_cast<int>(reader.GetInt("inner_iterations", 1, 1000));
  o.budget = Duration::FromMilliseconds(reader.GetDouble("budget_ms", 0.1, 10000.0));
  o.cruise_speed_mps = reader.GetDouble("cruise_speed_mps", 0.01, 10.0);
  o.max_speed_mps = reader.GetDouble("max_speed_mps", 0.0, 10.0);
  o.max_backward_speed_mps = reader.GetDouble("max_backward_speed_mps", 0.0, 10.0);
  o.max_angular_speed_rps = reader.GetDouble("max_angular_speed_rps", 0.0, 20.0);
  o.reinit_goal_moved_m = reader.GetDouble("reinit_goal_moved_m", 0.0, 100.0);
  o.human_jump_m = reader.GetDouble("human_jump_m", 0.0, 100.0);
  o.human_horizon_s = reader.GetDouble("human_horizon_s", 0.1, 60.0);
  o.effort_sharing = reader.GetEnum<EffortSharing>(
      "effort_sharing", {{"robot_takes_load", EffortSharing::kRobotTakesLoad},
                         {"equal", EffortSharing::kEqual},
                         {"rude", EffortSharing::kRude}});
  o.feasibility_check_poses = static_cast<int>(reader.GetInt("feasibility_check_poses", 1, 100));

  OptionsReader solver = reader.Child("solver");
  o.solver.linear_solver = solver.GetEnum<LinearSolverType>(
      "linear_solver", {{"eigen_simplicial_ldlt", LinearSolverType::kEigenSimplicialLdlt},
                        {"cholmod_simplicial", LinearSolverType::kCholmodSimplicial},
                        {"cholmod_supernodal", LinearSolverType::kCholmodSupernodal}});
  o.solver.ordering = solver.GetEnum<VariableOrdering>(
      "ordering", {{"amd", VariableOrdering::kAmd},
                   {"time_major", VariableOrdering::kTimeMajor},
                   {"agent_major", VariableOrdering::kAgentMajor}});
  o.solver.gradient_tolerance = solver.GetDouble("gradient_tolerance", 0.0, 1.0);
  o.solver.step_tolerance = solver.GetDouble("step_tolerance", 0.0, 1.0);
  o.solver.relative_cost_tolerance = solver.GetDouble("relative_cost_tolerance", 0.0, 1.0);
  o.solver.initial_damping_factor = solver.GetDouble("initial_damping_factor", 1e-12, 1e6);
  // max_iterations comes from inner_iterations (CyclePlanner sets it).
  o.solver.max_iterations = o.inner_iterations;
  return o;
}

}  // namespace coopnav::planner
