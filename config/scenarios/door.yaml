# Door crossing (paper Fig. 5d): two rooms 3.9 m deep (5 m wide) joined by a 1.0 m door in a
# 0.2 m wall at x = 3. The person comes through the door towards the robot's side; the robot
# should stop near the door and let the person through, then pass without a detour.
description: door crossing, 1.0 m door; one cooperative person coming through it
time_limit_s: 40.0
world:
  bounds_m: [-1.0, -2.5, 7.0, 2.5]
  rectangles:
    - min_max_m: [2.9, -2.5, 3.1, -0.5]   # the wall, door from y = -0.5 to 0.5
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
    waypoints_xy_m: [3.0, 0.0]            # through the door
    start_jitter_xy_m: [0.2, 0.2]
    goal_jitter_xy_m: [0.2, 0.2]
    speed_jitter_mps: 0.1
    start_delay_jitter_s: 0.3
