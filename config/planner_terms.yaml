# coopnav planner: the optimiser's cost terms (planner/terms, read by ReadTermsOptions in
# planner/terms/terms_options.h, whose struct defaults equal this file).
#
# Every term has `enabled` and `weight`: its cost is weight * e^2 (gamma in paper eq. 1; the
# graph applies sqrt(weight) to the residual). Defaults come from
# ../shared/reference/planner-formulas.md ("Default values seen in reference configurations");
# where that table gives a range, the value chosen is noted. Weights not in the table are the
# upstream timed-elastic-band defaults. Weights are in [0, 10000].
# Hinges: below(x, a, eps), above(x, a, eps), interval(x, lo, hi, eps) as in penalties.h.

# eps of every hinge penalty [0, 0.5] (0.01-0.1 in known configs).
penalty_epsilon: 0.05

# differential_drive: velocity in v (signed forward speed) and omega, plus the kinematics and
# forward_drive terms; holonomic: vx, vy, omega in the robot frame (PR2, Pepper), no kinematics.
robot_model: differential_drive

robot_footprint:
  type: circle     # circle | polygon
  radius_m: 0.34   # circle radius [0.01, 5] (circular PR2 footprint); unused for a polygon
  # Polygon vertices in the robot frame (x forward, y left), in order, >= 3 for type polygon,
  # each {x: .., y: ..} in [-5, 5] m. The time-to-collision term uses the circumscribed disc.
  polygon_m: []

# Radius of every human disc [0.05, 2] m (0.2-0.35 seen; 0.3 most common).
human_radius_m: 0.3

# ---------------------------------------------------------------- robot band
robot_velocity:               # interval(v, -max_backward, max_forward), interval(omega, +-max)
  enabled: true
  weight: 2.0
  max_forward_mps: 0.7        # [0.01, 10] (0.4 original, 0.7 PR2 configs)
  max_backward_mps: 0.4       # [0, 10]
  max_lateral_mps: 0.4        # [0, 10], holonomic model only (not in the table: PR2-like)
  max_angular_radps: 1.2      # [0.01, 20]

robot_acceleration:           # a = 2 (v2 - v1) / (dt1 + dt2); start/goal variants as well
  enabled: true
  weight: 1.0
  max_linear_mps2: 0.3        # [0.01, 10] (0.5 original, 0.3 PR2)
  max_angular_radps2: 0.4     # [0.01, 20] (0.5 original, 0.4 PR2)

kinematics:                   # non-holonomic: (cos t1 + cos t2) dy - (sin t1 + sin t2) dx
  enabled: true
  weight: 1000.0

forward_drive:                # below(dp . heading, 0, 0): no backward motion if avoidable
  enabled: true
  weight: 1.0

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

human_time_optimal:
  enabled: true
  weight: 3.0                 # (1-3 seen)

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
  weight: 20.0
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
  threshold_per_s: 5.0        # [0, 100]

relative_velocity:            # CoHAN: above((max(V.C, 0) + |v_R| + 1) / |C|, threshold, eps)
  enabled: false
  weight: 20.0
  threshold: 1.5              # [0, 100]

visibility:                   # CoHAN: above(|bearing|, fov/2, eps) * max(0, 1 - d / range)
  enabled: false
  weight: 10.0                # (not in the table)
  field_of_view_rad: 2.0943951023931953   # [0.1, 2 pi] (90-120 degrees seen; 120)
  range_m: 3.0                # [0.1, 50]
