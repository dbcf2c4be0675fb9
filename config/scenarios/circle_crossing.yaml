# CrowdNav's circle crossing: 5 people (radius 0.3 m, 1 m/s) on a circle of radius 4 m, each
# walking to the opposite point (+-0.5 m noise on start and goal); the robot from (0, -4) to
# (0, 4); 25 s limit. CrowdNav's people are ORCA agents; here they are social force agents that
# see the robot. Start angles 18, 90, 162, 234 and 306 degrees (none on the robot's start).
description: CrowdNav circle crossing, 5 social-force people on a 4 m circle
time_limit_s: 25.0
world:
  bounds_m: [-6.0, -6.0, 6.0, 6.0]
robot:
  start_pose: [0.0, -4.0, 1.5707963267948966]
  goal_pose: [0.0, 4.0, 1.5707963267948966]
humans:
  - id: 1
    model: social_force
    speed_mps: 1.0
    start_xy_m: [3.804, 1.236]
    goal_xy_m: [-3.804, -1.236]
    waypoints_xy_m: []
    start_jitter_xy_m: [0.5, 0.5]
    goal_jitter_xy_m: [0.5, 0.5]
  - id: 2
    model: social_force
    speed_mps: 1.0
    start_xy_m: [0.000, 4.000]
    goal_xy_m: [-0.000, -4.000]
    waypoints_xy_m: []
    start_jitter_xy_m: [0.5, 0.5]
    goal_jitter_xy_m: [0.5, 0.5]
  - id: 3
    model: social_force
    speed_mps: 1.0
    start_xy_m: [-3.804, 1.236]
    goal_xy_m: [3.804, -1.236]
    waypoints_xy_m: []
    start_jitter_xy_m: [0.5, 0.5]
    goal_jitter_xy_m: [0.5, 0.5]
  - id: 4
    model: social_force
    speed_mps: 1.0
    start_xy_m: [-2.351, -3.236]
    goal_xy_m: [2.351, 3.236]
    waypoints_xy_m: []
    start_jitter_xy_m: [0.5, 0.5]
    goal_jitter_xy_m: [0.5, 0.5]
  - id: 5
    model: social_force
    speed_mps: 1.0
    start_xy_m: [2.351, -3.236]
    goal_xy_m: [-2.351, 3.236]
    waypoints_xy_m: []
    start_jitter_xy_m: [0.5, 0.5]
    goal_jitter_xy_m: [0.5, 0.5]
