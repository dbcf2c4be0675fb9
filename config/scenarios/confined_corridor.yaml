# Confined corridor crossing (paper Fig. 5b): 1.7 m wide = robot diameter (PR2 profile, 0.68 m)
# + person diameter (0.6 m) + 2 x 0.2 m. They cannot pass at the social distance; the robot
# should yield where it obstructs least and wait, not back up.
description: confined corridor, 1.7 m wide; one cooperative person walking towards the robot
time_limit_s: 50.0
world:
  bounds_m: [-5.5, -1.1, 15.5, 1.1]
  rectangles:
    - min_max_m: [-5.5, -1.1, 15.5, -0.85]
    - min_max_m: [-5.5, 0.85, 15.5, 1.1]
robot:
  start_pose: [0.0, 0.0, 0.0]
  goal_pose: [12.0, 0.0, 0.0]
  start_jitter_xy_m: [0.0, 0.05]
humans:
  - id: 1
    model: cooperative
    speed_mps: 1.0
    start_xy_m: [14.5, 0.05]
    goal_xy_m: [-5.0, 0.05]
    waypoints_xy_m: []
    start_jitter_xy_m: [0.3, 0.1]
    goal_jitter_xy_m: [0.0, 0.1]
    speed_jitter_mps: 0.1
    start_delay_s: 0.5
    start_delay_jitter_s: 0.5
