# Pepper-like omnidirectional base (about 0.48 x 0.42 m; conservative speeds near people).
name: pepper
drive: omnidirectional
footprint:
  radius_m: 0.3
  polygon_xy_m: []
limits:
  max_forward_mps: 0.55
  max_backward_mps: 0.2
  max_lateral_mps: 0.3
  max_angular_radps: 1.0
  max_forward_accel_mps2: 0.4
  max_lateral_accel_mps2: 0.3
  max_angular_accel_radps2: 0.8
