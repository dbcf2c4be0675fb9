# Open area crossing with two people (paper Fig. 5c): they walk side by side towards the robot,
# 0.9 m apart. Each is cooperative but, per seed, refuses with probability 0.5 and takes the
# side opposite to the one the robot proposes (the paper's "when the persons decide otherwise").
description: open area, two people walking towards the robot; some seeds refuse the proposal
time_limit_s: 40.0
world:
  bounds_m: [-2.0, -5.0, 13.0, 5.0]
robot:
  start_pose: [0.0, 0.0, 0.0]
  goal_pose: [9.0, 0.0, 0.0]
  start_jitter_xy_m: [0.0, 0.1]
humans:
  - id: 1
    model: cooperative
    refuse_probability: 0.5
    speed_mps: 1.0
    start_xy_m: [11.5, 0.45]
    goal_xy_m: [-1.5, 0.45]
    waypoints_xy_m: []
    start_jitter_xy_m: [0.3, 0.2]
    goal_jitter_xy_m: [0.0, 0.2]
    speed_jitter_mps: 0.1
  - id: 2
    model: cooperative
    refuse_probability: 0.5
    speed_mps: 1.0
    start_xy_m: [11.5, -0.45]
    goal_xy_m: [-1.5, -0.45]
    waypoints_xy_m: []
    start_jitter_xy_m: [0.3, 0.2]
    goal_jitter_xy_m: [0.0, 0.2]
    speed_jitter_mps: 0.1
