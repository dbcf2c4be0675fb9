# coopnavd configuration: every parameter of every component, with its default (the option
# structs in the code equal these values; each component has a test that checks it).
# Every key is required and range checked; unknown keys are rejected (coopnavd --check-config).
# Relative paths are resolved against the directory of this file.
# Keys marked [dynamic] are applied at run time: edit the file and send SIGHUP (systemctl reload
# coopnavd); the daemon validates the whole file and applies them at the next cycle boundary.
# Outside the daemon's sections two more keys are dynamic: planner.effort and
# perception.prediction.mode. Every other key is static (restart to change it); a reload that
# changes a static key applies nothing at all (docs/daemon.md).

dds:
  domain_id: 0                              # 0..232
  profiles_file: dds/coopnav_profiles.xml   # Fast DDS XML profiles; "" = Fast DDS defaults
  profile: coopnav_default                  # coopnav_default | coopnav_localhost | coopnav_shm
                                            # | coopnav_discovery_client (docs/multi_robot.md)
  security:                                 # DDS Security (docs/security.md); paths relative to this file
    enabled: false                          # true: authenticate, access-control and encrypt everything
    identity_ca: ""                         # PEM CA certificate that signs participant certificates
    certificate: ""                         # PEM identity certificate of coopnavd
    private_key: ""                         # PEM private key of that certificate
    permissions_ca: ""                      # PEM CA certificate that signs governance and permissions
    governance: ""                          # S/MIME signed governance (.p7s)
    permissions: ""                         # S/MIME signed permissions (.p7s)

topics:                                     # DDS topic names (ROS 2 topic /x is DDS rt/x)
  # Several robots on one DDS domain: a namespace per robot ("robot1" or "fleet/robot1";
  # letters, digits, '_', tokens separated by '/') is inserted after rt/ in every topic below:
  # rt/cmd_vel -> rt/robot1/cmd_vel, like a ROS 2 node namespace. "" = none (docs/multi_robot.md).
  namespace: ""
  scan: rt/scan                             # sensor_msgs/LaserScan in
  odom: rt/odom                             # nav_msgs/Odometry in
  human_tracks: rt/humans/tracks            # coopnav_msgs/TrackedHumans in
  human_paths: rt/humans/predicted_paths    # coopnav_msgs/CooperativePlan in: people's predicted
                                            # paths (only `humans` is read; prediction mode external)
  goal_pose: rt/goal_pose                   # geometry_msgs/PoseStamped in
  cancel: rt/coopnav/cancel                 # geometry_msgs/PoseStamped in: any sample cancels the goal
  map: rt/map                               # nav_msgs/OccupancyGrid in (transient local)
  cmd_vel: rt/cmd_vel                       # geometry_msgs/Twist out
  cmd_vel_stamped: false                    # true: publish geometry_msgs/TwistStamped instead
  global_plan: rt/plan                      # nav_msgs/Path out
  local_plan: rt/coopnav/local_plan         # coopnav_msgs/CooperativePlan out
  status: rt/coopnav/status                 # coopnav_msgs/PlannerStatus out (transient local)

loop:
  rate_hz: 10.0                             # planning loop rate, 1..50 Hz
  planning_budget_fraction: 0.7             # share of the period the optimiser may use, 0.1..0.95
  status_summary_hz: 1.0                    # periodic status summaries [dynamic]
  realtime_priority: 50                     # SCHED_FIFO priority for the loop, 1..99; 0 = off.
                                            # Needs root, CAP_SYS_NICE or an RLIMIT_RTPRIO this
                                            # high (the unit sets LimitRTPRIO=80); without it
                                            # coopnavd says so and runs with normal scheduling.
                                            # Only with it is the command's p99 latency within
                                            # plan + 2 ms on a loaded 2-core computer (daemon.md)
  cpu_affinity: -1                          # pin the loop thread to this CPU; -1 = no pinning
  memory_trim_period_s: 10.0                # the loop gives the free pages inside glibc's
                                            # arenas back to the system this often (malloc_trim:
                                            # fragmentation made RSS grow in steps), s; 0 = never

safety:                                     # [dynamic] every key of this section
  # the robot stops within one cycle if an input is older than its timeout
  odom_timeout_s: 0.25
  scan_timeout_s: 0.5
  tracks_timeout_s: 0.5
  tracks_required: true                     # false: run without a people tracker
  max_stamp_lead_s: 0.5                     # samples stamped more than this ahead of their arrival,
                                            # or older than their timeout on arrival, are dropped
  max_speed_scale: 1.0                      # command velocity limits = the profile's x this, 0.05..1

# The last safety layer before the wheels, independent of the optimiser (daemon/approach_guard.h):
# the command is scaled down until the robot's own motion over the next horizon_s does not bring
# it closer than min_surface_distance_m to any tracked person (constant-velocity predictions).
# Moving is always allowed when it is no worse than stopping, so a person walking up to a
# standing robot does not freeze or chase it. [static]
approach_guard:
  enabled: true
  horizon_s: 1.5                            # look-ahead [0.1, 10] s (braking from 0.7 m/s at 0.5 m/s2: 1.4 s)
  step_s: 0.05                              # its time step [0.005, 0.5] s
  min_surface_distance_m: 0.2               # [0, 2] m

# When the planner has no usable plan (infeasible, no global path) while a tracked person is in
# contact with the robot, the robot backs away from them at speed_mps instead of standing still
# (daemon/make_room.h): a person standing in a doorway blocks the global path, the planner
# rejects plans deeper into a contact, and a person waiting for the robot to move would face a
# robot that never does. Not into a wall, not towards another person in contact. Off: measured
# (lockstep seeds 1-40, with the shipped planner) it ends such stand-offs (door seed 33: backed
# away, the person passed) but the simulated people already walk round a standing robot, and it
# added backward motion (confined corridor max 0.16 -> 0.30 m) and a door time-out (37 vs 38
# of 40); docs/planner.md. [static]
make_room:
  enabled: false
  contact_m: 0.15                           # surface distance of a contact [0, 1] m
  speed_mps: 0.1                            # [0.01, 1] m/s (capped by the profile's limits)
  horizon_s: 1.0                            # the motion checked against walls [0.1, 10] s
  wall_clearance_m: 0.05                    # [0, 1] m

navigation:                                 # [dynamic] every key of this section
  goal_tolerance_m: 0.2
  goal_yaw_tolerance_rad: 0.3
  check_goal_yaw: false
  blocked_after_s: 20.0                     # no progress this long -> BLOCKED (must exceed waits at doors)
  progress_min_m: 0.3                       # getting this much closer counts as progress

robot:
  profile: pr2                              # a file <profiles_dir>/<profile>.yaml
  profiles_dir: robots

# ----------------------------------------------------------------------------------------------
# perception_bridge options (coopnav). Every key is required; the values below are the defaults
# (they equal the structs in perception_bridge/*.h; tests/perception_bridge/options_test.cc
# checks that). Units are in the key names. Frames: map unless said otherwise.
perception:
  # Human tracks from motion capture or any tracker (TrackedHumans, ~100 Hz).
  track_filter:
    output_rate_hz: 10.0          # resampled output rate (paper §4: 10 Hz)
    window_s: 0.5                 # moving-average and velocity-fit window
    max_samples_per_track: 128    # ring size per person; at 100 Hz covers 1.28 s
    min_samples_for_velocity: 3   # fewer samples in the window: velocity 0
    min_velocity_span_s: 0.25     # window history shorter than this: velocity 0 (noise); <= window_s
    lost_timeout_s: 1.0           # no sample for this long: the person is lost (id reuse = new person)
    max_humans: 32                # live tracks at most (over all messages): the farthest are dropped
    max_human_speed_mps: 3.0      # faster apparent motion between two samples is a tracker jump
    jump_tolerance_m: 0.15        # slack added to the jump test
    jumps_before_reset: 5         # this many jumps in a row: the id now belongs to someone else
    robot_radius_m: 0.35          # a person's centre closer than this to the robot is bogus
    static_speed_mps: 0.1         # slower than this ...
    static_min_duration_s: 1.0    # ... for this long: the person is marked static
    min_radius_m: 0.1             # person radius clamped to [min_radius_m, max_radius_m]
    max_radius_m: 1.0
    turn_rate_smoothing: 0.5      # exponential smoothing factor of the turn rate, (0, 1]

  # Robot poses in the map frame, kept to place scans at their own timestamp.
  odometry:
    capacity: 512                 # samples kept (5 s at 100 Hz)
    max_extrapolation_s: 0.05     # a scan newer than the newest pose by more is not inserted
    max_gap_s: 0.5                # no interpolation across a larger gap between poses

  # Laser scans into an OctoMap OcTree (one voxel layer), merged with the static map.
  obstacle_map:
    resolution_m: 0.05            # voxel size
    laser_mount_in_base:          # laser pose in the robot's base frame
      x_m: 0.0
      y_m: 0.0
      yaw_rad: 0.0
    max_insert_range_m: 10.0      # hits farther away only clear free space
    clear_on_no_return: true      # beams without a return clear up to max_insert_range_m
    human_margin_m: 0.2           # beams ending within (person radius + this) of a person: no hit
    max_human_extrapolation_s: 0.5  # bound on predicting a track to the scan's stamp
    prob_hit: 0.7                 # OctoMap sensor model
    prob_miss: 0.4
    clamp_min: 0.12               # clamping: with these, 9 misses clear a fully confirmed cell
    clamp_max: 0.97
    occupancy_threshold: 0.5      # octree cell is an obstacle at or above; clamp_min < it < clamp_max
    static_occupied_threshold: 65 # static map cells >= this (0..100) are obstacles
    static_unknown_is_obstacle: false  # static map cells -1
    shadow_size_m: 60.0           # without a static map: side of the square around the first scan
                                  # where insertion takes the fast path (a 2-D mirror of the laser
                                  # layer, 4 bytes + 4 bytes per cell); with one: the map + range
    deskew_beams: true            # each beam with the robot pose at its own time (stamp +
                                  # i * time_increment_s); false: the whole scan at its stamp

  # Obstacle query for the optimiser: points and 2-D distance field around the robot.
  local_obstacles:
    window_half_size_m: 4.0       # a square of 8 x 8 m centred on the robot

  # Human prediction (initial human bands).
  prediction:
    mode: auto                    # auto | constant_velocity | behind_robot | known_goals | external
    horizon_s: 5.0                # predicted duration
    dt_s: 0.1                     # spacing of predicted points; <= horizon_s
    static_speed_mps: 0.1         # slower: the person stands still
    min_turn_rate_radps: 0.05     # constant velocity: an arc above this turn rate, else a line
    # Constant velocity: the turn rate of a turning person decays as exp(-t / this), so the
    # predicted heading changes by at most turn rate x this; 0 = the full arc. Off: lockstep
    # seeds 1-40, 1 s made the open area's mean of the minima 0.42 -> 0.50 m (closest 0.24 m,
    # a person stepping aside was predicted a quarter circle across the robot's path), but the
    # door's person, who does turn through the door, was predicted straight on: the person's
    # delay 2.8 -> 4.6 s and path ratios up to 1.31 (2.5 s and 5 s: 37/40). [0, 60] s
    turn_time_constant_s: 0.0
    nominal_speed_mps: 1.0        # speed given to a standing person sent along a route
    behind_distance_m: 3.0        # behind_robot: goal this far behind the robot, seen from the person
    interaction_range_m: 8.0      # auto: behind_robot only for people this close
    facing_angle_rad: 0.7854      # auto: "facing each other" = both headings within this (45 deg)
    confined_width_m: 3.0         # auto: free width across the person-robot line below this = confined
    # behind_robot: a person this close to the robot is routed beside it where there is room (its
    # footprint radius + theirs), not through it; 0 = never. Confined corridor seeds 1-40: the
    # person's delay 11.6 -> 10.4 s, backward motion max 0.78 -> 0.60 m. [0, 100] m
    route_around_robot_within_m: 3.0
    known_goals: []               # list of {x_m, y_m}: goals people walk to (doors, desks)
    goal_cone_rad: 1.0472         # known_goals: goals farther off the heading (60 deg) are unlikely
    progress_weight: 1.0          # known_goals: score = cos(angle to goal) + weight * progress
    goal_reached_m: 0.5           # known_goals: goals this close are not candidates
    external_timeout_s: 1.0       # external: paths older than this are ignored
    grid_search:                  # route of a person on the static map (behind_robot, known_goals)
      inflation_m: 0.3            # clearance a person keeps from walls
      occupied_threshold: 65      # static map cells >= this are walls
      unknown_is_obstacle: true   # people do not walk through unmapped space
      max_expansions: 200000      # bound on one search
      goal_search_radius_m: 1.0   # a goal inside the inflation moves to the nearest free cell within

# ----------------------------------------------------------------------------------------------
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
    # the first, shortest-in-roadmap, solution); one that queries grew past 1.25 x the cap is
    # rebuilt after a plan. Bounds memory (3-4 kB per vertex) and query time on a long-running
    # robot. The absolute ceiling; roadmap_vertices_per_m2 sets the cap on most maps.
    roadmap_max_vertices: 10000
    # The cap is also at most this many vertices per m² of traversable area (at least 200);
    # 0 = roadmap_max_vertices only. 2.0: a 50 x 50 m office gets ~3200 vertices, every
    # bench_global path within 10 % of grid A* (median 1.4 % above); a 20 x 10 m hall ~340.
    roadmap_vertices_per_m2: 2.0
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

# ----------------------------------------------------------------------------------------------
# coopnav planner: the whole `planner:` section (read by ReadPlannerOptions in
# planner/cooperative_planner.h, whose struct defaults equal this file; the `terms:` sub-map is
# read by ReadTermsOptions in planner/terms/terms_options.h). Every key is required, range
# checked, and unknown keys are rejected. The robot's drive type, footprint and limits are NOT
# here: they come from the robot profile (config/robots/*.yaml).
planner:
  # Who avoids (paper Fig. 6): the weights of each band's own velocity, acceleration, nominal
  # speed and via-point terms are scaled so one band is `effort_ratio` times tighter.
  #   robot_takes_load  human bands tighter: the robot moves aside (default)
  #   equal             same weights
  #   rude              robot band tighter, people expected to move: never for deployment
  effort: robot_takes_load
  # [1, 1000]. 8: with 5 the robot deviated less than the person under robot_takes_load
  # (0.58 vs 0.64 m, open-space head-on); 8 gives 0.77 vs 0.44. At 10 the tighter human band
  # pushed the robot into a slow backward creep (-0.09 m/s) in the confined corridor; 20 passes
  # again (behaviour_test.cc): the effect is not monotonic, re-check when retuning.
  effort_ratio: 8.0

  # Local goal: this much path length of the global path, from the point nearest to the robot,
  # gives the robot band's via-points; its end is the band's last (fixed) pose. [0.5, 50] m
  local_window_m: 4.0

  obstacles_per_pose: 3         # nearest obstacle points with a clearance term per pose [0, 16]
  # Humans beyond cycle.max_humans_in_band are moving obstacles on their predicted paths: this
  # many nearest of them at each robot pose's time get a safety term. [0, 8]
  moving_obstacles_per_pose: 2
  # Human-human safety terms only between bands that come within this surface distance at a
  # common time (the term is zero beyond its min_distance_m + eps; all pairs make the factor's
  # cost cubic in the number of humans, docs/planner_solver.md). [0, 100] m
  human_pair_relevance_m: 1.0
  human_pair_hysteresis_m: 0.5  # a pair with terms keeps them up to relevance + this [0, 10] m
  # How the human-human terms' curvature enters the solver's linear system: full (exact
  # Gauss-Newton) | within_person (their cross-person blocks left out: no two people's bands
  # are coupled in the factor, which with cycle.solver.ordering people_first grows linearly
  # in the number of people instead of cubically; cost and gradient stay exact, the step is a
  # block-Jacobi approximation for the pairs) | auto (within_person where the solver's order is
  # people_first or a fill-reducing one, full on time_major, where leaving the blocks out buys
  # nothing; docs/planner_solver.md, round 6).
  human_pair_curvature: auto
  # Obstacles are points on surfaces (the local map's cell centres, 5 cm apart). A band segment
  # that passes within this distance of one has gone through that surface: the poses beyond it
  # count as behind it, where the clearance terms grow with the depth instead of pushing them on
  # into the wall. About the cells' half diagonal; 0 = off. [0, 1] m
  obstacle_crossing_radius_m: 0.04
  # Keep right (paper Fig. 1: the robot moves to its right well before the person is near): the
  # robot's via-points move this far to the right of the global path at the poses where a
  # person with a band walks head-on towards the robot in its lane (within ~25 degrees; a
  # crossing person, as at the door, has a side already), until that person is 1-2 m behind,
  # times the robot's share of the avoidance (robot_takes_load, ratio 8: 8/9 of it; equal 1/2;
  # rude 1/9). Without it the head-on encounter is laterally symmetric and the robot stopped in
  # the middle of the corridor until the safety term acted. Corridor seeds 1-20 (lockstep): 0
  # -> 0.45 m: moved aside at 3 m min 0.005 -> 0.385 m, backward max 0.57 -> 0.25 m, person's
  # delay 12.6 -> 5.6 s, min surface 0.610 -> 0.615 m; door 16 -> 14 of 20 (path ratio <=
  # 1.12), open area 16 -> 18 of 20. With people to the right of the path (two side by side
  # straddling it, or one who took the robot's side) the shift is from the right-most one's
  # line, and a robot band threading the gap of such a pair starts bulged right of it; when
  # passing left of them all is 0.5 m shorter there is no shift. Open area seeds 1-20: mean min
  # surface 0.36 -> 0.41 m, people's mean delay 5.4 -> 3.6 s. [0, 2] m
  pass_right_m: 0.45
  # A band that drifts back slower than this on average over its next second is not commanded
  # backwards (the robot stands instead): the forward-drive preference is a soft penalty, and
  # a band that waits while a person comes towards it keeps a creep of a few cm/s away from
  # them. A backward first step of a band that then goes forward, or a real move back, is
  # commanded (planner/robot_command.h). Lockstep seeds 1-40, 0 -> 0.08: confined corridor
  # backward max 0.17 -> 0.10 m (mean 0.08 -> 0.04), door backward max 1.69 -> 0.55 m, 39/40
  # both. Every backward command below 0.08 m/s suppressed instead stalled the PR2 before the
  # door (seeds 3, 10, 19 of 1-20). 0 = off. [0, 0.5] m/s
  backward_creep_mps: 0.08
  max_tracked_humans: 64        # input buffers sized for this many humans [1, 10000]
  # A human that comes without a predicted path gets a constant-velocity one:
  prediction_horizon_s: 5.0     # [0.5, 30] s (the references' 5 s)
  prediction_samples: 10        # [1, 100] (the references' 10)

  cycle:
    max_humans_in_band: 8       # the K nearest humans get bands [0, 32]
    # ... among those within this distance of the robot and not behind it walking away; the
    # others are moving obstacles. A band shares the robot's time intervals, so any person's
    # band sets the robot's pace: one standing 11 m behind held the PR2 at 0.1-0.3 m/s in the
    # corridor, one 14 m ahead stretched the first interval to 2 s at the start (the robot
    # took 1.5 s to move off). Corridor seeds 1-8 in lockstep: 8 m, 12 m and 20 m all 8/8
    # successes, min distance 0.28 / 0.22 / 0.27 m. [0.5, 1000] m
    human_band_radius_m: 8.0
    max_poses: 100              # per band [3, 1000]
    min_poses: 3                # [2, 100]
    # Resizing splits the robot band only up to this many times the poses a straight drive to
    # the local goal at cruise speed needs; without it a steady state grows to max_poses (the
    # time-optimal sum dt^2 = T^2 / n weakens with every split). [1, 100]
    reach_pose_factor: 2.0
    dt_ref_s: 0.3               # target interval of the shared time grid [0.05, 2] s
    dt_hysteresis_s: 0.1        # resize outside dt_ref +- this [0, dt_ref) s
    min_dt_s: 0.01              # lower bound of every interval [0.001, dt_ref - hysteresis) s
    outer_iterations: 4         # resize + rebuild + inner LM (paper / references: 4) [1, 50]
    # LM iterations per outer iteration [1, 200]. 20, not the paper's / references' 5: with 5
    # the closed loop acts on a band far from its optimum (a solve stops earlier once
    # converged, relative_cost_tolerance). Lockstep seeds 1-40, with passing_speed on, 5 -> 20:
    # confined corridor 40/40 both, the person's delay 10.4 -> 2.0 s, backward max 0.60 ->
    # 0.16 m; corridor delay 3.9 -> 0.45 s, min 0.624 -> 0.605 m, backward max 0.21 -> 0.07 m;
    # door 38/40 both; open area mean of the minima 0.44 -> 0.41 m (docs/planner.md). The
    # benchmarks' standard problem P(h) keeps 5 (issue 3's definition).
    inner_iterations: 20
    budget_ms: 50.0             # wall-clock budget of one cycle [1, 1000] ms
    cruise_speed_mps: 0.7       # spacing of a new robot band; capped at the robot's max speed
    reinit_goal_moved_m: 1.0    # re-initialise the robot band when the local goal jumps [0.01, 100]
    # Re-initialise the robot band when it takes this many times a fresh one (a stale
    # "retreat and wait" band after the person has passed). Gating it on nobody being ahead was
    # worse (corridor seeds 1-6: 3 collisions instead of 0). While the robot waits it fires every
    # few cycles; at most one per 2 s / 5 s was worse too (seeds 1-20: confined corridor 5 -> 0
    # successes with 6-7.6 m backward, open area mean minimum 0.45 -> 0.38 m). [0 = off, 100]
    reinit_slow_factor: 1.5
    # Fresh bands of a head-on encounter start bulged this far to their right (the robot and
    # the person walking towards it) so re-initialisations agree on the passing side. 0.4 (with
    # d_s 0.75) helped the corridor in closed loop but breaks the static planner_behaviour_test
    # cases (passing below cruise, waiting in the confined corridor), so off. [0 = off, 5] m
    keep_right_m: 0.0
    human_jump_m: 1.0           # re-initialise a human band when its track jumps [0.01, 100]
    feasibility_check_poses: 3  # robot poses checked for collisions before commanding [1, 100]
    solver:                     # Levenberg-Marquardt (planner/solver, docs/planner_solver.md)
      gradient_tolerance: 1.0e-10       # stop on |J^T W r|_inf [0, 1]
      step_tolerance: 1.0e-9            # stop on |h| relative to |x| [0, 1]
      relative_cost_tolerance: 1.0e-9   # stop on the relative cost reduction [0, 1]
      initial_damping_factor: 1.0e-4    # tau in mu0 = tau max diag(H) [1e-12, 1e6]
      # mu0 = tau min(max diag(H), initial_damping_outlier_ratio * this quantile of diag(H)):
      # robust to a few percent of huge curvatures (a crowd's collision hinges). 1 = max diag(H).
      # Off: 0.95 reaches Ceres's 20-iteration cost at 11 of 12 benchmark crowd sizes but fails
      # the confined-corridor behaviour test; 0.99 passes every test but changes the closed loop
      # for no clear gain (docs/planner_solver.md, round 8). [0.5, 1]
      initial_damping_quantile: 1.0
      initial_damping_outlier_ratio: 10.0  # [1, 1e12]; see initial_damping_quantile
      # Start an inner solve at min(mu0, the last solve's damping) (reset on re-initialisation).
      # Off: alone it made the confined-corridor plan back up (docs/planner_solver.md).
      keep_damping: false
      # Shorten a full step that fails Armijo's sufficient decrease by up to this many
      # backtracking trials (cost-only evaluations) instead of rejecting it, as Ceres does on
      # bounded problems. 0 = off. 4 lowers the optimiser's cost at every h; alone it makes the
      # confined-corridor plan yield less, with keep_damping every behaviour test passes
      # (docs/planner_solver.md, round 5). [0, 20]
      line_search_steps: 0
      linear_solver: envelope_ldlt      # | eigen_simplicial_ldlt | cholmod_simplicial | cholmod_supernodal
      # auto: time_major or people_first, whichever gives the envelope less work (estimated at
      # each structure change) | time_major | people_first | amd | agent_major | metis |
      # nested_dissection | amd_intervals_last
      ordering: auto
      structure_cache_size: 4           # structures (pattern + symbolic factor) kept [1, 16]

  # The optimiser's cost terms (planner/terms, docs/planner_terms.md). Every term has `enabled`
  # and `weight`: its cost is weight * e^2 (gamma in paper eq. 1; the graph applies
  # sqrt(weight) to the residual). Defaults come from ../shared/reference/planner-formulas.md
  # ("Default values seen in reference configurations"); where that table gives a range, the
  # value chosen is noted. Weights not in the table are the upstream timed-elastic-band
  # defaults. Weights are in [0, 10000].
  # Hinges: below(x, a, eps), above(x, a, eps), interval(x, lo, hi, eps) as in penalties.h.
  terms:
    # eps of every hinge penalty [0, 0.5] (0.01-0.1 in known configs).
    penalty_epsilon: 0.05

    # Radius of every human disc [0.05, 2] m (0.2-0.35 seen; 0.3 most common).
    human_radius_m: 0.3

    # ---------------------------------------------------------------- robot band
    # The robot's drive model (differential / omnidirectional), footprint and velocity and
    # acceleration limits come from the robot profile (config/robots/*.yaml); only the weights of
    # the robot's limit terms are planner configuration.
    robot_velocity:               # interval(v, -max_backward, max_forward), interval(omega, +-max)
      enabled: true               # (holonomic: vx, vy, omega in the robot frame)
      weight: 2.0

    robot_acceleration:           # a = 2 (v2 - v1) / (dt1 + dt2); start/goal variants as well
      enabled: true
      weight: 1.0

    kinematics:                   # non-holonomic: (cos t1 + cos t2) dy - (sin t1 + sin t2) dx
      enabled: true
      weight: 1000.0

    forward_drive:                # below(dp . heading, 0, 0): no backward motion if avoidable
      enabled: true
      # 1000, not the references' 1: the residual is a displacement (metres per interval), so
      # at 1 a backward step of 0.1 m costs 0.01 and the robot backed away from an oncoming
      # person in the confined corridor test; 1000 makes it wait instead (behaviour_test.cc).
      weight: 1000.0

    heading_alignment:            # omnidirectional only: r = lateral displacement in the mean-
      enabled: true               # heading frame, so the base faces where it drives (without it
      weight: 20.0                # the PR2 drove crabwise, yaw up to 1 rad off the corridor)

    robot_time_optimal:           # r = dt
      enabled: true
      weight: 1.0

    robot_via_point:              # r = p_i - via point of the global plan
      enabled: true
      weight: 1.0

    robot_obstacle:               # paper eq. 3 on the footprint-to-point signed distance
      enabled: true
      weight: 50.0                # (10-50 seen)
      min_distance_m: 0.2         # d_o [0, 5] (0.2-0.5 seen)
      shape_s: 1.0                # S [0, 100]; 0 = plain hinge; not given in the paper

    # ---------------------------------------------------------------- human bands
    human_velocity:               # above(|dp|/dt, max_speed), interval(omega, +-max_angular)
      enabled: true
      weight: 2.0
      max_speed_mps: 1.3          # [0.01, 10] (1.1-1.3 seen)
      max_angular_radps: 1.1      # [0.01, 20]

    human_nominal_speed:          # r = |dp|/dt - nominal: people keep their pace
      enabled: true
      weight: 1.0
      nominal_speed_mps: 1.1      # [0, 10], not above human_velocity.max_speed_mps (0.8-1.1 seen)
      # The pace proposed to a person is their own, as perception saw them walk (the configured
      # nominal until it has: a just-started person's velocity fit is still low), and to one
      # who has slowed down not below this fraction of it: much of the slowing down is our own
      # proposal being followed. Lockstep seeds 1-20 with 0.5 against the tracked speed alone
      # (before): door 17 -> 19 successes (the person's delay 11.3 -> 4.7 s), confined corridor
      # 20 -> 20 (13.6 -> 11.3 s), corridor min surface 0.616 -> 0.608 m. Fraction 1 (their
      # full pace): confined corridor delay 5.7 s, but corridor min 0.563 m (the proposals to a
      # person passing the waiting robot zig-zag and both crawl); 0.75: 0.596 m.
      min_pace_fraction: 0.5      # [0, 1]

    # The band proposed to a person does not send them back the way they came (walking
    # direction from the tracked velocity, else the prediction; none for a person standing
    # still): r = max(0, -(dp . u) / dt - max_backward). Off: measured in lockstep (seeds
    # 1-40, weight 30): door successes 32 -> 38 (its stand-offs are proposals asking the person
    # in the doorway to step back 0.3-0.4 m, which simulated people refuse), confined corridor
    # 14 -> 17, corridor and open area as good; but in 4 of 20 door seeds the robot then drives
    # into the door while the person is in it, 3 exceed the 1.15 path ratio, and in the
    # recorded door replay it creeps towards the door at 0.13 m/s with the person in it.
    # Weight 50 or max_backward 0.1 break the static confined-corridor test.
    human_progress:
      enabled: false
      weight: 30.0
      max_backward_mps: 0.0       # [0, 10]

    human_acceleration:
      enabled: true
      weight: 1.0
      max_linear_mps2: 0.6        # [0.01, 10]
      max_angular_radps2: 0.8     # [0.01, 20]

    human_time_optimal:           # NOT added by CooperativeTerms: on the one shared time grid a
      enabled: true               # human band has no time variables of its own (it would only
      weight: 3.0                 # be a heavier robot time term); the human pace is nominal speed

    human_via_point:              # r = p_i - point of the predicted path
      enabled: true
      weight: 1.0

    human_obstacle:               # eq. 3 on |p - o| - human radius
      enabled: true
      # 30, not the references' 10: with 10 the human-robot safety term (weight 200) pressed the
      # band proposed to a person in the 1.7 m confined corridor 0.1-0.3 m into the wall (the
      # simulated person refuses such proposals; the two then stood off). Lockstep seeds 1-20,
      # with people who stop for the robot predicted to walk on: confined corridor 6 -> 20
      # successes, door 14 -> 17, corridor min surface 0.625 -> 0.616 m, open area and circle
      # crossing unchanged. 20 and 25 fail static behaviour tests (head-on corridor, confined
      # corridor); 100 (before the prediction change) left the two standing 0.5 m apart.
      weight: 30.0
      min_distance_m: 0.2         # [0, 5]
      shape_s: 0.0                # [0, 100]

    # ---------------------------------------------------------------- social
    human_robot_safety:           # paper eq. 4: below(surface distance, d_s, eps)
      enabled: true
      # 200, not the references' 20: with 20 the soft constraint gave way by 6 cm (0.54 m) in the
      # 2.2 m corridor head-on test against the tight human band of robot_takes_load, and with
      # forward_drive at 1000 (the robot may not back away) 100 still gave 0.54 m; 200 keeps
      # >= 0.6 m at every pose (tests/planner/behaviour_test.cc; tried 20 / 50 / 100 / 200 / 400).
      weight: 200.0
      # In closed loop the realised distance falls short of this soft target (tracker lag
      # ~0.25 m, people walking their own path): corridor seeds 1-5 gave 0.46-0.60 m with 0.6,
      # 0.61-0.77 m with 0.75 (20 seeds: min 0.41, 13/20 >= 0.6), 0.85 worse (min 0.30). 0.75
      # is not shipped: it breaks the static planner_behaviour_test margins (effort presets,
      # confined corridor), which use these defaults.
      min_distance_m: 0.6         # d_s [0, 5]

    human_human_safety:           # below(|pk - pl| - rk - rl, d_hh, eps)
      enabled: true
      weight: 20.0
      min_distance_m: 0.2         # [0, 5] (0.2-0.6, inconsistent in the references)

    time_to_collision:            # paper eq. 5: [(tau + eps) - ttc] alpha / C^2
      enabled: true
      weight: 20.0
      threshold_s: 5.0            # tau [0.1, 60] (the paper's example: 8)
      alpha: 1.0                  # [0, 100]
      graze_band: 0.1             # [0, 1] taper near grazing passes (ttc_term.h); 0 = printed eq. 5

    directional:                  # eqs. 6-7, bounded from ABOVE (the paper's intent; see
      enabled: true               # directional_term.h): above(V.C / |C|^2, threshold, eps)
      weight: 20.0
      # [0, 100] /s. The references' 5 was tuned for the printed (wrong-signed) formula; with the
      # bound from above, 5 acts only 0.35 m apart at 1.7 m/s closing speed. 1.0 acts from
      # ~1.7 m on a head-on approach at walking + cruise speed, and makes the robot slow down
      # and move aside early (behaviour_test.cc: tried 5 / 1 / 0.5 / 0.3; 0.5 and below make
      # the robot stop and turn away at the start, 5 never slows it before the pass).
      threshold_per_s: 1.0

    relative_velocity:            # CoHAN: above((max(V.C, 0) + |v_R| + 1) / |C|, threshold, eps)
      enabled: false
      weight: 20.0
      threshold: 1.5              # [0, 100]

    # Speed and separation: the robot's speed limit falls from the profile's forward limit
    # beyond far_distance_m of a person to near_speed_mps within near_distance_m (surface
    # distances at the same time; r = above(|v_R|, limit(d))), so it passes people slowly.
    # Without it a converged band (20 inner iterations) that keeps its distance passes at full
    # speed: the head-on snapshot's band passed the person at 0.76 m/s, with it at 0.37 m/s
    # (planner_behaviour_test).
    passing_speed:
      enabled: true
      weight: 20.0
      near_distance_m: 0.45       # [0, 10] m (the intimate zone, docs/evaluation.md)
      far_distance_m: 1.2         # [0, 20] m, > near_distance_m (the personal zone)
      near_speed_mps: 0.3         # [0, 10] m/s; capped at the profile's forward limit

    visibility:                   # CoHAN: above(|bearing|, fov/2, eps) * max(0, 1 - d / range)
      enabled: false
      weight: 10.0                # (not in the table)
      field_of_view_rad: 2.0943951023931953   # [0.1, 2 pi] (90-120 degrees seen; 120)
      range_m: 3.0                # [0.1, 50]
