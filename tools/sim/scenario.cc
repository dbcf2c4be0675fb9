#include "tools/sim/scenario.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

#include "common/options.h"

namespace coopnav::sim {
namespace {

constexpr double kCoord = 1e4;  // |coordinate| bound, m

Vec2 ReadXy(OptionsReader& r, const std::string& key) {
  const std::vector<double> v = r.GetDoubleList(key, -kCoord, kCoord, 2, 2);
  return v.size() == 2 ? Vec2{v[0], v[1]} : Vec2{};
}

Pose2D ReadPose(OptionsReader& r, const std::string& key) {
  const std::vector<double> v = r.GetDoubleList(key, -kCoord, kCoord, 3, 3);
  return v.size() == 3 ? Pose2D{v[0], v[1], v[2]} : Pose2D{};
}

double OptDouble(OptionsReader& r, const std::string& key, double min, double max, double def) {
  return r.Has(key) ? r.GetDouble(key, min, max) : def;
}

Jitter OptJitter(OptionsReader& r, const std::string& xy_key, const std::string& yaw_key) {
  Jitter j;
  if (r.Has(xy_key)) {
    const std::vector<double> v = r.GetDoubleList(xy_key, 0.0, 100.0, 2, 2);
    if (v.size() == 2) j = {v[0], v[1], 0.0};
  }
  if (!yaw_key.empty()) j.yaw_rad = OptDouble(r, yaw_key, 0.0, 3.15, 0.0);
  return j;
}

std::vector<Vec2> ReadPoints(OptionsReader& r, const std::string& key, size_t min_points) {
  const std::vector<double> v = r.GetDoubleList(key, -kCoord, kCoord, 0, 20000);
  std::vector<Vec2> out;
  if (v.size() % 2 != 0) {
    r.AddError(key, "needs x, y pairs (an even number of values)");
    return out;
  }
  for (size_t i = 0; i + 1 < v.size(); i += 2) out.push_back({v[i], v[i + 1]});
  if (out.size() < min_points) {
    r.AddError(key, "needs at least " + std::to_string(min_points) + " points");
  }
  return out;
}

constexpr std::string_view kSharedDirVariable = "${COOPNAV_SHARED_DIR}";

// A file named in a scenario: relative to the scenario file, or under the shared materials when
// it starts with ${COOPNAV_SHARED_DIR} (the environment variable of that name, else the build's
// directory), so that a shipped scenario does not depend on where the checkout sits. Any other
// ${...} is an error naming `key`.
std::string Resolve(OptionsReader& r, const std::string& key, const std::string& file,
                    const std::string& base_dir) {
  if (file.empty()) return file;
  if (file.rfind(kSharedDirVariable, 0) == 0) {
    const char* from_env = std::getenv("COOPNAV_SHARED_DIR");
    const std::string shared_dir =
        from_env != nullptr && *from_env != '\0' ? from_env : COOPNAV_DEFAULT_SHARED_DIR;
    return (std::filesystem::path(shared_dir).string() + file.substr(kSharedDirVariable.size()));
  }
  if (file.find("${") != std::string::npos) {
    r.AddError(key, "only ${COOPNAV_SHARED_DIR}, at the start, is expanded in '" + file + "'");
    return file;
  }
  if (std::filesystem::path(file).is_absolute()) return file;
  return (std::filesystem::path(base_dir) / file).lexically_normal().string();
}

void ReadWorld(OptionsReader& w, const std::string& base_dir, WorldSpec* out) {
  const std::vector<double> b = w.GetDoubleList("bounds_m", -kCoord, kCoord, 4, 4);
  if (b.size() == 4) {
    out->min_corner_in_map = {b[0], b[1]};
    out->max_corner_in_map = {b[2], b[3]};
    if (b[2] <= b[0] || b[3] <= b[1])
      w.AddError("bounds_m", "needs min_x < max_x and min_y < max_y");
  }
  out->resolution_m = OptDouble(w, "resolution_m", 0.01, 1.0, 0.05);
  if (w.Has("rectangles")) {
    for (OptionsReader& rr : w.ChildList("rectangles")) {
      const std::vector<double> v = rr.GetDoubleList("min_max_m", -kCoord, kCoord, 4, 4);
      if (v.size() != 4) continue;
      if (v[2] <= v[0] || v[3] <= v[1]) {
        rr.AddError("min_max_m", "needs min_x < max_x and min_y < max_y");
        continue;
      }
      out->rectangles.push_back({{v[0], v[1]}, {v[2], v[3]}});
    }
  }
  if (w.Has("polygons")) {
    for (OptionsReader& pr : w.ChildList("polygons")) {
      std::vector<Vec2> pts = ReadPoints(pr, "xy_m", 3);
      if (pts.size() >= 3) out->polygons.push_back(std::move(pts));
    }
  }
  if (w.Has("map_file")) {
    out->map_file = Resolve(w, "map_file", w.GetString("map_file"), base_dir);
    if (!std::filesystem::exists(out->map_file)) {
      w.AddError("map_file", out->map_file + " does not exist");
    }
  }
}

void ReadRobot(OptionsReader& r, RobotSpec* out) {
  out->profile = r.Has("profile") ? r.GetString("profile", /*allow_empty=*/true) : "";
  out->start_in_map = ReadPose(r, "start_pose");
  out->goal_in_map = ReadPose(r, "goal_pose");
  out->start_jitter = OptJitter(r, "start_jitter_xy_m", "start_jitter_yaw_rad");
  out->goal_jitter = OptJitter(r, "goal_jitter_xy_m", "");
  out->brake_accel_factor = OptDouble(r, "brake_accel_factor", 1.0, 20.0, 2.0);
}

void ReadHuman(OptionsReader& h, HumanSpec* out) {
  out->id = static_cast<uint64_t>(h.GetInt("id", 1, 999));
  out->model = h.GetEnum<HumanModel>("model", {{"path_follower", HumanModel::kPathFollower},
                                               {"cooperative", HumanModel::kCooperative},
                                               {"refusing", HumanModel::kRefusing},
                                               {"social_force", HumanModel::kSocialForce}});
  out->radius_m = OptDouble(h, "radius_m", 0.1, 1.0, 0.3);
  out->speed_mps = h.GetDouble("speed_mps", 0.1, 3.0);
  out->start_in_map = ReadXy(h, "start_xy_m");
  out->goal_in_map = ReadXy(h, "goal_xy_m");
  if (h.Has("waypoints_xy_m")) out->waypoints_in_map = ReadPoints(h, "waypoints_xy_m", 0);
  out->start_delay_s = OptDouble(h, "start_delay_s", 0.0, 3600.0, 0.0);
  out->start_jitter = OptJitter(h, "start_jitter_xy_m", "");
  out->goal_jitter = OptJitter(h, "goal_jitter_xy_m", "");
  out->speed_jitter_mps = OptDouble(h, "speed_jitter_mps", 0.0, 1.0, 0.0);
  out->start_delay_jitter_s = OptDouble(h, "start_delay_jitter_s", 0.0, 60.0, 0.0);
  out->refuse_offset_m = OptDouble(h, "refuse_offset_m", 0.1, 5.0, 0.8);
  out->refuse_probability = OptDouble(h, "refuse_probability", 0.0, 1.0, 0.0);
  if (out->model != HumanModel::kCooperative && h.Has("refuse_probability")) {
    h.AddError("refuse_probability", "only for model cooperative");
  }
}

void ReadReplay(OptionsReader& r, const std::string& base_dir, ReplaySpec* out) {
  out->enabled = true;
  out->file = Resolve(r, "file", r.GetString("file"), base_dir);
  if (!out->file.empty() && !std::filesystem::exists(out->file)) {
    r.AddError("file", out->file + " does not exist");
  }
  out->frame_period_s = OptDouble(r, "frame_period_s", 0.01, 10.0, 0.4);
  out->window_start_s = r.GetDouble("window_start_s", 0.0, 1e6);
  out->window_length_s = r.GetDouble("window_length_s", 1.0, 3600.0);
  out->rotate_rad = OptDouble(r, "rotate_rad", -7.0, 7.0, 0.0);
  out->offset_in_map = r.Has("offset_xy_m") ? ReadXy(r, "offset_xy_m") : Vec2{};
  out->radius_m = OptDouble(r, "radius_m", 0.1, 1.0, 0.3);
  out->window_start_jitter_s = OptDouble(r, "window_start_jitter_s", 0.0, 1e4, 0.0);
  out->first_track_id = r.Has("first_track_id")
                            ? static_cast<uint64_t>(r.GetInt("first_track_id", 1000, 1000000000))
                            : 1000;
}

void ReadSensors(OptionsReader& s, SensorSpec* out) {
  if (s.Has("laser")) {
    OptionsReader l = s.Child("laser");
    LaserSpec& o = out->laser;
    o.beams = static_cast<int>(l.Has("beams") ? l.GetInt("beams", 2, 10000) : o.beams);
    o.rate_hz = OptDouble(l, "rate_hz", 1.0, 200.0, o.rate_hz);
    o.fov_rad = OptDouble(l, "fov_rad", 0.1, 6.283185307179586, o.fov_rad);
    o.range_max_m = OptDouble(l, "range_max_m", 0.5, 100.0, o.range_max_m);
    o.range_min_m = OptDouble(l, "range_min_m", 0.0, 1.0, o.range_min_m);
    o.noise_m = OptDouble(l, "noise_m", 0.0, 1.0, o.noise_m);
  }
  out->odom_rate_hz = OptDouble(s, "odom_rate_hz", 1.0, 1000.0, out->odom_rate_hz);
  out->tracks_rate_hz = OptDouble(s, "tracks_rate_hz", 1.0, 1000.0, out->tracks_rate_hz);
  out->tracks_noise_m = OptDouble(s, "tracks_noise_m", 0.0, 1.0, out->tracks_noise_m);
  out->tracks_range_m = OptDouble(s, "tracks_range_m", 0.5, 1e4, out->tracks_range_m);
}

}  // namespace

const char* ToString(HumanModel model) {
  switch (model) {
    case HumanModel::kPathFollower:
      return "path_follower";
    case HumanModel::kCooperative:
      return "cooperative";
    case HumanModel::kRefusing:
      return "refusing";
    case HumanModel::kSocialForce:
      return "social_force";
  }
  return "?";
}

bool ParseScenario(const std::string& text, const std::string& name, const std::string& base_dir,
                   Scenario* scenario, std::string* error) {
  Scenario s;
  s.name = name;
  try {
    OptionsReader root = OptionsReader::FromString(text, name);
    s.description = root.Has("description") ? root.GetString("description", true) : "";
    s.time_limit_s = root.GetDouble("time_limit_s", 1.0, 3600.0);
    s.step_s = OptDouble(root, "step_s", 0.001, 0.05, s.step_s);
    s.sample_period_s = OptDouble(root, "sample_period_s", 0.005, 1.0, s.sample_period_s);
    if (s.sample_period_s < s.step_s) root.AddError("sample_period_s", "must be >= step_s");
    OptionsReader world = root.Child("world");
    ReadWorld(world, base_dir, &s.world);
    OptionsReader robot = root.Child("robot");
    ReadRobot(robot, &s.robot);
    if (root.Has("humans")) {
      std::set<uint64_t> ids;
      for (OptionsReader& h : root.ChildList("humans")) {
        HumanSpec spec;
        ReadHuman(h, &spec);
        if (!ids.insert(spec.id).second) h.AddError("id", "is used twice");
        s.humans.push_back(std::move(spec));
      }
    }
    if (root.Has("replay")) {
      OptionsReader r = root.Child("replay");
      ReadReplay(r, base_dir, &s.replay);
    }
    if (root.Has("sensors")) {
      OptionsReader se = root.Child("sensors");
      ReadSensors(se, &s.sensors);
    }
    root.Finish();
  } catch (const ConfigError& e) {
    *error = e.what();
    return false;
  }
  *scenario = std::move(s);
  return true;
}

bool LoadScenario(const std::string& path, Scenario* scenario, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot open scenario " + path;
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::filesystem::path p(path);
  return ParseScenario(text.str(), p.stem().string(),
                       std::filesystem::absolute(p).parent_path().string(), scenario, error);
}

}  // namespace coopnav::sim
