# Global planner (global/): costmap on the static map, human-aware costs around static humans,
# OMPL planning, replanning policy. Every key is required; the values below are the defaults of
# the option structs (global/*.h) and tests/global/options_test.cc checks they stay equal.
global_planner:
  costmap:
    # Radius (m) of the largest circle inside the robot's footprint: a robot centre closer than
    # this to an obstacle cell is a collision (cost 253, Nav2's INSCRIBED_INFLATED_OBSTACLE).
    inscribed_radius_m: 0.34
    # Distance (m) from obstacles beyond which the inflation cost is 0. >= inscribed_radius_m.
    inflation_radius_m: 1.0
    # Nav2's cost_scaling_factor (1/m): cost = 252 * exp(-k (d - inscribed)) beyond the
    # inscribed radius. Larger = cost falls off faster, paths hug walls more.
    cost_scaling_factor: 3.0
    # Occupancy values (0..100) at or above this are lethal obstacles. map_server's trinary maps
    # only contain 0, 100 and -1; for scale-mode maps this decides what counts as a wall.
    lethal_threshold: 65
    # Cells of unknown occupancy (-1): "lethal" (never entered, inflated like walls) or "free".
    unknown_cells: lethal
  humans:
    # Paint safety and visibility costs around static humans (their bodies are always lethal).
    enabled: true
    # Proxemic safety cost exp(-d^2 / (2 sigma^2)) within safety_radius_m of a person's centre.
    safety_weight: 1.0
    safety_sigma_m: 0.8
    safety_radius_m: 2.0
    # Visibility cost: 0 inside the field of view, rising linearly to 1 directly behind the
    # person, times exp(-d^2 / (2 sigma^2)), within visibility_radius_m.
    visibility_weight: 1.0
    visibility_sigma_m: 1.5
    visibility_radius_m: 3.0
    # Full field-of-view angle in degrees.
    field_of_view_deg: 120.0
  planner:
    # OMPL planner: prm_star, informed_rrt_star, rrt_star, bit_star or rrt_connect (first
    # solution only). prm_star is the default: on a 50 x 50 m office only it found paths within
    # 10 % of optimal in ~60 ms (bench_global). Planners that abort on Debian's OMPL build (KPIECE family, SBL, ...) are
    # not offered.
    type: prm_star
    # Wall-clock budget of OMPL's solve(), s. Optimising planners use all of it unless
    # stop_at_first_solution is true.
    time_budget_s: 0.06
    # Also stop after this many evaluations (state and motion collision
    # checks plus edge-cost evaluations); 0 = no limit. A work budget instead of a
    # time budget makes seeded runs independent of machine load (tests, replays).
    max_evaluations: 0
    # PRM* only: keep the roadmap between plans while the costmap (map + humans) is unchanged.
    reuse_roadmap: true
    # A kept roadmap (and the warm-up) stops growing at this many vertices (queries then stop at
    # the first, shortest-in-roadmap, solution): bounds memory and query time on a long-running
    # robot. 10000 covers a 50 x 50 m office densely enough for paths within 10 % of optimal.
    roadmap_max_vertices: 10000
    # When a map is set, grow the PRM* roadmap for this long (s) so the first query is not cold;
    # 0 disables. Start-up time, before the service reports ready.
    warmup_time_s: 1.0
    # Stop at the first exact solution (infinite cost threshold); then simplify/smooth.
    stop_at_first_solution: false
    # Maximum tree edge length, m; 0 = OMPL's default (20 % of the map's diagonal extent).
    range_m: 0.0
    # Objective = integral over the path of (1 + cost_weight * cost/252) ds. 0 = shortest path.
    cost_weight: 1.0
    # Objective-aware shortcutting (OMPL PathSimplifier) for at most simplify_time_s.
    simplify: true
    simplify_time_s: 0.02
    # B-spline smoothing after simplification (each step collision-checked).
    smooth: true
    # Spacing of the via-points handed to the local planner, m.
    via_point_spacing_m: 0.25
    # OMPL's process-wide RNG seed, set once before the first plan; 0 = random.
    random_seed: 0
  replan:
    # Replan every this many seconds while navigating; 0 disables.
    periodic_replan_period_s: 5.0
    # Replan when the path ahead crosses a cell the robot cannot be in.
    replan_when_blocked: true
    # Replan when the robot is farther than this from the path, m; 0 disables.
    stray_distance_m: 1.0
    # Minimum time between plan starts for the blocked / strayed triggers, s.
    min_replan_interval_s: 0.5
    # After a failed plan, try again after this long, s.
    failure_retry_period_s: 1.0
