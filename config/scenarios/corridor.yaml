# Corridor crossing (paper Fig. 1 and 5a): a 2.5 m wide, 21 m long corridor; the robot (PR2
# profile, 0.68 m across) and a person (0.6 m across) walking towards each other can pass side by
# side only if both move aside: 2.5 - 0.68 - 0.6 leaves 1.22 m, the planner's 0.6 m social
# distance plus 0.2 m clearance to each wall for both of them.
description: corridor crossing, 2.5 m wide; one cooperative person walking towards the robot
time_limit_s: 40.0
world:
  bounds_m: [-5.5, -1.5, 15.5, 1.5]     # min x, min y, max x, max y
  rectangles:                           # walls: min x, min y, max x, max y
    - min_max_m: [-5.5, -1.5, 15.5, -1.25]
    - min_max_m: [-5.5, 1.25, 15.5, 1.5]
robot:
  start_pose: [0.0, 0.0, 0.0]           # x m, y m, yaw rad
  goal_pose: [12.0, 0.0, 0.0]
  start_jitter_xy_m: [0.0, 0.05]
humans:
  - id: 1
    model: cooperative
    speed_mps: 1.0
    start_xy_m: [14.5, 0.1]
    goal_xy_m: [-5.0, 0.1]
    waypoints_xy_m: []                  # straight along the corridor
    start_jitter_xy_m: [0.3, 0.15]
    goal_jitter_xy_m: [0.0, 0.15]
    speed_jitter_mps: 0.1
    start_delay_s: 0.5
    start_delay_jitter_s: 0.5
