# A copy of config/scenarios/door.yaml cut down for a checked-in recording
# (tests/replay/data/sim_door.mcap, docs/replay.md says how it is made): a 180-beam laser at
# 10 Hz instead of 720 beams at 40 Hz, odometry at 20 Hz instead of 50 Hz, tracks at
# 10 Hz instead of 100 Hz, 30 s instead of 40 s.
# World, robot and person are the original's.
description: door crossing (replay recording cut), 1.0 m door; one cooperative person
time_limit_s: 30.0
world:
  bounds_m: [-1.0, -2.5, 7.0, 2.5]
  rectangles:
    - min_max_m: [2.9, -2.5, 3.1, -0.5]
    - min_max_m: [2.9, 0.5, 3.1, 2.5]
robot:
  start_pose: [0.0, 0.0, 0.0]
  goal_pose: [6.0, 0.0, 0.0]
  start_jitter_xy_m: [0.0, 0.1]
humans:
  - id: 1
    model: cooperative
    speed_mps: 1.0
    start_xy_m: [6.3, 1.5]
    goal_xy_m: [0.5, -1.8]
    waypoints_xy_m: [3.0, 0.0]
    start_jitter_xy_m: [0.2, 0.2]
    goal_jitter_xy_m: [0.2, 0.2]
    speed_jitter_mps: 0.1
    start_delay_jitter_s: 0.3
sensors:
  laser:
    beams: 180
    rate_hz: 10.0
  odom_rate_hz: 20.0
  tracks_rate_hz: 10.0
