#include "tools/sim/replay.h"

#include <cmath>
#include <map>

#include "tools/coopnav/crowd_import.h"

namespace coopnav::sim {

bool ReplayCrowd::Load(const ReplaySpec& spec, double window_start_s, std::string* error) {
  tools::CrowdTracks tracks;
  if (!tools::ParseCrowdFile(spec.file, spec.frame_period_s, &tracks, error)) return false;
  radius_m_ = spec.radius_m;
  window_length_s_ = spec.window_length_s;
  const double t0 = window_start_s, t1 = window_start_s + spec.window_length_s;
  // Keep each track's samples around the window (one annotation either side keeps the curve's
  // shape at the window's edges).
  tools::CrowdTracks windowed;
  for (const auto& [id, samples] : tracks) {
    std::vector<tools::CrowdSample> kept;
    for (const auto& s : samples) {
      if (s.t_s >= t0 - 2.0 * spec.frame_period_s && s.t_s <= t1 + 2.0 * spec.frame_period_s) {
        kept.push_back(s);
      }
    }
    bool overlaps = false;
    for (const auto& s : kept) overlaps = overlaps || (s.t_s >= t0 && s.t_s <= t1);
    if (overlaps && kept.size() >= 2) windowed[id] = std::move(kept);
  }
  ids_.clear();
  samples_.clear();
  if (windowed.empty()) {
    *error = spec.file + ": no pedestrian within the window [" + std::to_string(t0) + ", " +
             std::to_string(t1) + "] s";
    return false;
  }
  // One interpolation over the whole window at kRateHz, stamps = file time in ns.
  double first = 1e18;
  for (const auto& [id, s] : windowed) first = std::min(first, s.front().t_s);
  tools::CrowdImportOptions o;
  o.rate_hz = kRateHz;
  o.rotate_rad = spec.rotate_rad;
  o.offset_x_m = spec.offset_in_map.x;
  o.offset_y_m = spec.offset_in_map.y;
  o.start_time_ns = std::llround(first * 1e9);
  o.radius_m = spec.radius_m;
  o.dt_s = spec.frame_period_s;
  const std::vector<TrackedHumansMsg> messages = tools::InterpolateCrowd(windowed, o);
  const auto n_samples = static_cast<size_t>(std::floor(spec.window_length_s * kRateHz)) + 2;
  std::map<uint64_t, size_t> index;
  for (const auto& [id, s] : windowed) {
    index[id] = ids_.size();
    ids_.push_back(spec.first_track_id + id);
    samples_.emplace_back(n_samples);
  }
  for (const TrackedHumansMsg& m : messages) {
    const double file_t = m.header.stamp.ns * 1e-9;
    const long n = std::lround((file_t - t0) * kRateHz);
    if (n < 0 || static_cast<size_t>(n) >= n_samples) continue;
    for (const HumanTrack& h : m.humans) {
      State& st = samples_[index.at(h.id)][static_cast<size_t>(n)];
      st.active = true;
      st.pose_in_map = h.pose;
      st.velocity_in_map = {h.velocity.vx, h.velocity.vy};
      st.yaw_rate_radps = h.velocity.omega;
    }
  }
  return true;
}

ReplayCrowd::State ReplayCrowd::At(size_t k, double t) const {
  const auto& s = samples_[k];
  const double x = t * kRateHz;
  if (x < 0.0 || x > static_cast<double>(s.size() - 1)) return {};
  const auto n = static_cast<size_t>(std::floor(x));
  if (n + 1 >= s.size()) return s[n];
  const State& a = s[n];
  const State& b = s[n + 1];
  if (!a.active || !b.active) return {};
  const double u = x - static_cast<double>(n);
  State out;
  out.active = true;
  out.pose_in_map = {a.pose_in_map.x + u * (b.pose_in_map.x - a.pose_in_map.x),
                     a.pose_in_map.y + u * (b.pose_in_map.y - a.pose_in_map.y),
                     NormalizeAngle(a.pose_in_map.theta +
                                    u * NormalizeAngle(b.pose_in_map.theta - a.pose_in_map.theta))};
  out.velocity_in_map = a.velocity_in_map + u * (b.velocity_in_map - a.velocity_in_map);
  out.yaw_rate_radps = a.yaw_rate_radps + u * (b.yaw_rate_radps - a.yaw_rate_radps);
  return out;
}

}  // namespace coopnav::sim
