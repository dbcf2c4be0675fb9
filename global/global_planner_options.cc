#include "global/global_planner_options.h"

#include <algorithm>
#include <cassert>
#include <numbers>

namespace coopnav::global {

GlobalPlannerOptions ReadGlobalPlannerOptions(OptionsReader& reader) {
  GlobalPlannerOptions o;
  {
    OptionsReader r = reader.Child("costmap");
    CostmapOptions& c = o.costmap;
    c.inscribed_radius_m = r.GetDouble("inscribed_radius_m", 0.0, 5.0);
    c.inflation_radius_m = r.GetDouble("inflation_radius_m", 0.0, 20.0);
    c.cost_scaling_factor = r.GetDouble("cost_scaling_factor", 0.0, 100.0);
    c.lethal_threshold = static_cast<int>(r.GetInt("lethal_threshold", 1, 100));
    c.unknown_is_lethal = r.GetEnum<bool>("unknown_cells", {{"lethal", true}, {"free", false}});
    if (c.inflation_radius_m < c.inscribed_radius_m) {
      r.AddError("inflation_radius_m", "must be at least inscribed_radius_m");
    }
  }
  {
    OptionsReader r = reader.Child("humans");
    HumanCostOptions& h = o.humans;
    h.enabled = r.GetBool("enabled");
    h.safety_weight = r.GetDouble("safety_weight", 0.0, 10.0);
    h.safety_sigma_m = r.GetDouble("safety_sigma_m", 0.01, 10.0);
    h.safety_radius_m = r.GetDouble("safety_radius_m", 0.0, 10.0);
    h.visibility_weight = r.GetDouble("visibility_weight", 0.0, 10.0);
    h.visibility_sigma_m = r.GetDouble("visibility_sigma_m", 0.01, 10.0);
    h.visibility_radius_m = r.GetDouble("visibility_radius_m", 0.0, 10.0);
    h.field_of_view_rad = r.GetDouble("field_of_view_deg", 0.0, 360.0) * std::numbers::pi / 180.0;
  }
  {
    OptionsReader r = reader.Child("planner");
    OmplPlannerOptions& p = o.planner;
    p.planner = r.GetEnum<PlannerType>("type", {{"informed_rrt_star", PlannerType::kInformedRrtStar},
                                                {"rrt_star", PlannerType::kRrtStar},
                                                {"bit_star", PlannerType::kBitStar},
                                                {"prm_star", PlannerType::kPrmStar},
                                                {"rrt_connect", PlannerType::kRrtConnect}});
    p.time_budget_s = r.GetDouble("time_budget_s", 0.001, 60.0);
    p.max_evaluations = static_cast<uint64_t>(r.GetInt("max_evaluations", 0, 1000000000000LL));
    p.stop_at_first_solution = r.GetBool("stop_at_first_solution");
    p.reuse_roadmap = r.GetBool("reuse_roadmap");
    p.roadmap_max_vertices = static_cast<uint32_t>(r.GetInt("roadmap_max_vertices", 1, 10000000));
    p.roadmap_vertices_per_m2 = r.GetDouble("roadmap_vertices_per_m2", 0.0, 10000.0);
    p.warmup_time_s = r.GetDouble("warmup_time_s", 0.0, 600.0);
    p.range_m = r.GetDouble("range_m", 0.0, 1000.0);
    p.cost_weight = r.GetDouble("cost_weight", 0.0, 1000.0);
    p.simplify = r.GetBool("simplify");
    p.simplify_time_s = r.GetDouble("simplify_time_s", 0.0, 10.0);
    p.smooth = r.GetBool("smooth");
    p.via_point_spacing_m = r.GetDouble("via_point_spacing_m", 0.01, 10.0);
    p.random_seed = static_cast<uint32_t>(r.GetInt("random_seed", 0, 4294967295LL));
  }
  {
    OptionsReader r = reader.Child("replan");
    ReplanOptions& p = o.replan;
    p.periodic_replan_period_s = r.GetDouble("periodic_replan_period_s", 0.0, 3600.0);
    p.replan_when_blocked = r.GetBool("replan_when_blocked");
    p.stray_distance_m = r.GetDouble("stray_distance_m", 0.0, 100.0);
    p.min_replan_interval_s = r.GetDouble("min_replan_interval_s", 0.0, 3600.0);
    p.failure_retry_period_s = r.GetDouble("failure_retry_period_s", 0.0, 3600.0);
  }
  return o;
}

GlobalPlannerOptions Deterministic(GlobalPlannerOptions o) {
  auto& p = o.planner;
  if (p.random_seed == 0) p.random_seed = 1;
  // PRM*'s solve() checks for solutions on a second thread, so what it returns depends on
  // thread timing; informed RRT* searches on the calling thread only.
  if (p.planner == PlannerType::kPrmStar) p.planner = PlannerType::kInformedRrtStar;
  assert(p.max_evaluations > 0 && "a deterministic plan needs a work budget");
  // The work budget decides; the time budgets are only a backstop on a very slow machine.
  p.time_budget_s = std::max(p.time_budget_s, 30.0);
  p.simplify_time_s = std::max(p.simplify_time_s, 5.0);
  p.warmup_time_s = 0.0;
  return o;
}

}  // namespace coopnav::global
