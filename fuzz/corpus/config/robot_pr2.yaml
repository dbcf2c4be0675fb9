# PR2-like omnidirectional base (0.668 m square; circular footprint as in the paper's configs).
name: pr2
drive: omnidirectional
footprint:
  radius_m: 0.34
  polygon_xy_m: [0.334, 0.334, -0.334, 0.334, -0.334, -0.334, 0.334, -0.334]
limits:
  max_forward_mps: 0.7
  max_backward_mps: 0.2
  max_lateral_mps: 0.4
  max_angular_radps: 1.2
  max_forward_accel_mps2: 0.3
  max_lateral_accel_mps2: 0.3
  max_angular_accel_radps2: 0.4
