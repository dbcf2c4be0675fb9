// The robot as every component sees it: drive type, footprint and motion limits. Loaded from
// one of config/robots/*.yaml, selected by name in coopnavd.yaml.
#pragma once

#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/options.h"

namespace coopnav {

enum class DriveType {
  kDifferential,     // vx and omega only (non-holonomic)
  kOmnidirectional,  // vx, vy and omega (PR2, Pepper)
};

// Limits in the robot's base frame.
struct VelocityLimits {
  double max_forward_mps = 0.7;
  double max_backward_mps = 0.2;   // 0 forbids driving backwards
  double max_lateral_mps = 0.0;    // omnidirectional only
  double max_angular_radps = 1.0;
  double max_forward_accel_mps2 = 0.5;
  double max_lateral_accel_mps2 = 0.0;
  double max_angular_accel_radps2 = 1.0;
};

struct Footprint {
  // Radius of the circle that contains the robot, used for social distances (paper §3.2:
  // circles make the human-robot distance cheap and smooth).
  double radius_m = 0.34;
  // Optional polygon in the base frame (counter-clockwise), for obstacle clearance; empty means
  // the circle is used everywhere.
  std::vector<Vec2> polygon;
};

struct RobotProfile {
  std::string name = "pr2";
  DriveType drive = DriveType::kOmnidirectional;
  Footprint footprint;
  VelocityLimits limits;
};

// Reads a robot profile map ("name", "drive", "footprint", "limits"); errors go to the reader.
RobotProfile ReadRobotProfile(OptionsReader& reader);

}  // namespace coopnav
