# A generic differential-drive base (TurtleBot-like, 0.5 m across). Units in key names.
name: diff_drive
drive: differential            # differential | omnidirectional
footprint:
  radius_m: 0.25               # circle around the base, used for social distances
  polygon_xy_m: []             # optional x, y pairs (base frame, CCW) for obstacle clearance
limits:
  max_forward_mps: 0.5
  max_backward_mps: 0.1        # small: the planner prefers waiting to backing away
  max_lateral_mps: 0.0         # must be 0 for differential drive
  max_angular_radps: 1.0
  max_forward_accel_mps2: 0.5
  max_lateral_accel_mps2: 0.0
  max_angular_accel_radps2: 1.0
