# Real pedestrians: the biwi_hotel sequence (ETH/UCY, 0.4 s per annotation), 30 s from t = 390 s
# (about 35 people; the window start moves by up to +-20 s per seed), replayed non-reactively in
# their own frame. The robot crosses the scene across the main walking direction.
description: biwi_hotel replay, the robot crossing the pedestrian flow
time_limit_s: 30.0
world:
  bounds_m: [-5.0, -11.0, 6.0, 5.0]
robot:
  start_pose: [-4.0, -2.0, 0.0]
  goal_pose: [5.0, -2.0, 0.0]
replay:
  file: ${COOPNAV_SHARED_DIR}/data/pedestrians/biwi_hotel.txt   # the shared materials
  window_start_s: 390.0
  window_length_s: 30.0
  window_start_jitter_s: 20.0
  offset_xy_m: [0.0, 0.0]
  rotate_rad: 0.0
  radius_m: 0.3
