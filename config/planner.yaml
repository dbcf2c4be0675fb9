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
  max_tracked_humans: 64        # input buffers sized for this many humans [1, 10000]
  # A human that comes without a predicted path gets a constant-velocity one:
  prediction_horizon_s: 5.0     # [0.5, 30] s (the references' 5 s)
  prediction_samples: 10        # [1, 100] (the references' 10)

  cycle:
    max_humans_in_band: 8       # the K nearest humans get bands [0, 32]
    max_poses: 100              # per band [3, 1000]
    min_poses: 3                # [2, 100]
    dt_ref_s: 0.3               # target interval of the shared time grid [0.05, 2] s
    dt_hysteresis_s: 0.1        # resize outside dt_ref +- this [0, dt_ref) s
    min_dt_s: 0.01              # lower bound of every interval [0.001, dt_ref - hysteresis) s
    outer_iterations: 4         # resize + rebuild + inner LM (paper / references: 4) [1, 50]
    inner_iterations: 5         # LM iterations per outer iteration (5) [1, 200]
    budget_ms: 50.0             # wall-clock budget of one cycle [1, 1000] ms
    cruise_speed_mps: 0.7       # spacing of a new robot band; capped at the robot's max speed
    reinit_goal_moved_m: 1.0    # re-initialise the robot band when the local goal jumps [0.01, 100]
    human_jump_m: 1.0           # re-initialise a human band when its track jumps [0.01, 100]
    feasibility_check_poses: 3  # robot poses checked for collisions before commanding [1, 100]
    solver:                     # Levenberg-Marquardt (planner/solver, docs/planner_solver.md)
      gradient_tolerance: 1.0e-10       # stop on |J^T W r|_inf [0, 1]
      step_tolerance: 1.0e-9            # stop on |h| relative to |x| [0, 1]
      relative_cost_tolerance: 1.0e-9   # stop on the relative cost reduction [0, 1]
      initial_damping_factor: 1.0e-4    # tau in mu0 = tau max diag(H) [1e-12, 1e6]
      linear_solver: eigen_simplicial_ldlt  # | cholmod_simplicial | cholmod_supernodal
      ordering: amd                     # amd | time_major | agent_major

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
      weight: 10.0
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

    visibility:                   # CoHAN: above(|bearing|, fov/2, eps) * max(0, 1 - d / range)
      enabled: false
      weight: 10.0                # (not in the table)
      field_of_view_rad: 2.0943951023931953   # [0.1, 2 pi] (90-120 degrees seen; 120)
      range_m: 3.0                # [0.1, 50]
