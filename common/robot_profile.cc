#include "common/robot_profile.h"

namespace coopnav {

RobotProfile ReadRobotProfile(OptionsReader& r) {
  RobotProfile p;
  p.name = r.GetString("name");
  p.drive = r.GetEnum<DriveType>(
      "drive", {{"differential", DriveType::kDifferential},
                {"omnidirectional", DriveType::kOmnidirectional}});
  OptionsReader fp = r.Child("footprint");
  p.footprint.radius_m = fp.GetDouble("radius_m", 0.05, 2.0);
  const std::vector<double> xy = fp.GetDoubleList("polygon_xy_m", -3.0, 3.0, 0, 64);
  if (xy.size() % 2 != 0 || (!xy.empty() && xy.size() < 6)) {
    fp.AddError("polygon_xy_m", "needs x, y pairs for at least 3 vertices, or be empty");
  } else {
    for (size_t i = 0; i + 1 < xy.size(); i += 2) p.footprint.polygon.push_back({xy[i], xy[i + 1]});
  }
  OptionsReader lim = r.Child("limits");
  VelocityLimits& l = p.limits;
  l.max_forward_mps = lim.GetDouble("max_forward_mps", 0.01, 5.0);
  l.max_backward_mps = lim.GetDouble("max_backward_mps", 0.0, 5.0);
  l.max_lateral_mps = lim.GetDouble("max_lateral_mps", 0.0, 5.0);
  l.max_angular_radps = lim.GetDouble("max_angular_radps", 0.01, 10.0);
  l.max_forward_accel_mps2 = lim.GetDouble("max_forward_accel_mps2", 0.01, 20.0);
  l.max_lateral_accel_mps2 = lim.GetDouble("max_lateral_accel_mps2", 0.0, 20.0);
  l.max_angular_accel_radps2 = lim.GetDouble("max_angular_accel_radps2", 0.01, 50.0);
  if (p.drive == DriveType::kDifferential && l.max_lateral_mps != 0.0) {
    lim.AddError("max_lateral_mps", "must be 0 for a differential-drive robot");
  }
  if (p.drive == DriveType::kOmnidirectional && l.max_lateral_mps > 0.0 &&
      l.max_lateral_accel_mps2 <= 0.0) {
    lim.AddError("max_lateral_accel_mps2", "must be > 0 when max_lateral_mps > 0");
  }
  return p;
}

}  // namespace coopnav
