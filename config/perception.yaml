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
    max_humans: 32                # more in one message: the farthest from the robot are dropped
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
    nominal_speed_mps: 1.0        # speed given to a standing person sent along a route
    behind_distance_m: 3.0        # behind_robot: goal this far behind the robot, seen from the person
    interaction_range_m: 8.0      # auto: behind_robot only for people this close
    facing_angle_rad: 0.7854      # auto: "facing each other" = both headings within this (45 deg)
    confined_width_m: 3.0         # auto: free width across the person-robot line below this = confined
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
