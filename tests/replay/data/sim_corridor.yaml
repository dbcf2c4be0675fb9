# A copy of config/scenarios/corridor.yaml cut down for a checked-in recording
# (tests/replay/data/sim_corridor.mcap, docs/replay.md says how it is made): the first 14 s
# (the person and the robot meet at about 8 s), a 180-beam laser at 10 Hz instead of 720 beams
# at 40 Hz, odometry at 20 Hz instead of 50 Hz, tracks at
# 10 Hz instead of 100 Hz. World, robot and person are the original's.
description: corridor crossing (replay recording cut), 2.5 m wide; one cooperative person
time_limit_s: 14.0
world:
  bounds_m: [-5.5, -1.5, 15.5, 1.5]
  rectangles:
    - min_max_m: [-5.5, -1.5, 15.5, -1.25]
    - min_max_m: [-5.5, 1.25, 15.5, 1.5]
robot:
  start_pose: [0.0, 0.0, 0.0]
  goal_pose: [12.0, 0.0, 0.0]
  start_jitter_xy_m: [0.0, 0.05]
humans:
  - id: 1
    model: cooperative
    speed_mps: 1.0
    start_xy_m: [14.5, 0.1]
    goal_xy_m: [-5.0, 0.1]
    waypoints_xy_m: []
    start_jitter_xy_m: [0.3, 0.15]
    goal_jitter_xy_m: [0.0, 0.15]
    speed_jitter_mps: 0.1
    start_delay_s: 0.5
    start_delay_jitter_s: 0.5
sensors:
  laser:
    beams: 180
    rate_hz: 10.0
  odom_rate_hz: 20.0
  tracks_rate_hz: 10.0
