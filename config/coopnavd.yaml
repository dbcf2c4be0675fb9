# coopnavd configuration: every parameter of every component, with its default.
# Every key is required and range checked; unknown keys are rejected (coopnavd --check-config).
# Relative paths are resolved against the directory of this file.

dds:
  domain_id: 0                              # 0..232
  profiles_file: dds/coopnav_profiles.xml   # Fast DDS XML profiles; "" = Fast DDS defaults
  profile: coopnav_default                  # coopnav_default | coopnav_localhost | coopnav_shm

topics:                                     # DDS topic names (ROS 2 topic /x is DDS rt/x)
  scan: rt/scan                             # sensor_msgs/LaserScan in
  odom: rt/odom                             # nav_msgs/Odometry in
  human_tracks: rt/humans/tracks            # coopnav_msgs/TrackedHumans in
  goal_pose: rt/goal_pose                   # geometry_msgs/PoseStamped in
  cancel: rt/coopnav/cancel                 # geometry_msgs/PoseStamped in: any sample cancels the goal
  map: rt/map                               # nav_msgs/OccupancyGrid in (transient local)
  cmd_vel: rt/cmd_vel                       # geometry_msgs/Twist out
  cmd_vel_stamped: false                    # true: publish geometry_msgs/TwistStamped instead
  global_plan: rt/plan                      # nav_msgs/Path out
  local_plan: rt/coopnav/local_plan         # coopnav_msgs/CooperativePlan out
  status: rt/coopnav/status                 # coopnav_msgs/PlannerStatus out (transient local)

loop:
  rate_hz: 10.0                             # planning loop rate, 1..50 Hz
  planning_budget_fraction: 0.7             # share of the period the optimiser may use, 0.1..0.95
  status_summary_hz: 1.0                    # periodic status summaries
  realtime_priority: 0                      # SCHED_FIFO priority for the loop, 1..99; 0 = off
  cpu_affinity: -1                          # pin the loop thread to this CPU; -1 = no pinning

safety:                                     # the robot stops within one cycle if an input is older
  odom_timeout_s: 0.25
  scan_timeout_s: 0.5
  tracks_timeout_s: 0.5
  tracks_required: true                     # false: run without a people tracker

navigation:
  goal_tolerance_m: 0.2
  goal_yaw_tolerance_rad: 0.3
  check_goal_yaw: false
  blocked_after_s: 20.0                     # no progress this long -> BLOCKED (must exceed waits at doors)
  progress_min_m: 0.3                       # getting this much closer counts as progress

robot:
  profile: pr2                              # a file <profiles_dir>/<profile>.yaml
  profiles_dir: robots
