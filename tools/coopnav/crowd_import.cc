#include "tools/coopnav/crowd_import.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace coopnav::tools {

bool ParseCrowdFile(const std::string& path, double dt_s, CrowdTracks* tracks, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot open " + path;
    return false;
  }
  tracks->clear();
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    double frame, id, x, y;
    if (!(fields >> frame >> id >> x >> y) || !std::isfinite(frame) || !std::isfinite(x) ||
        !std::isfinite(y) || id < 0 || frame < 0) {
      *error = path + ":" + std::to_string(line_no) + ": expected `frame ped_id x y`, got \"" +
               line + "\"";
      return false;
    }
    (*tracks)[static_cast<uint64_t>(id)].push_back({frame * dt_s / 10.0, x, y});
  }
  for (auto& [id, samples] : *tracks) {
    std::stable_sort(samples.begin(), samples.end(),
                     [](const CrowdSample& a, const CrowdSample& b) { return a.t_s < b.t_s; });
    // Duplicate annotations of one frame: keep the first.
    samples.erase(
        std::unique(samples.begin(), samples.end(),
                    [](const CrowdSample& a, const CrowdSample& b) { return a.t_s == b.t_s; }),
        samples.end());
  }
  if (tracks->empty()) {
    *error = path + ": no pedestrian samples";
    return false;
  }
  return true;
}

namespace {

// One gap-free piece of a track, with Hermite knot velocities.
struct Segment {
  uint64_t id;
  std::vector<CrowdSample> p;
  std::vector<double> vx, vy;
};

std::vector<Segment> Segments(const CrowdTracks& tracks, double dt_s) {
  std::vector<Segment> out;
  for (const auto& [id, samples] : tracks) {
    size_t start = 0;
    for (size_t i = 1; i <= samples.size(); ++i) {
      if (i < samples.size() && samples[i].t_s - samples[i - 1].t_s <= 2.5 * dt_s) continue;
      Segment s{id, {samples.begin() + start, samples.begin() + i}, {}, {}};
      const size_t n = s.p.size();
      s.vx.assign(n, 0.0);
      s.vy.assign(n, 0.0);
      for (size_t k = 0; k < n && n > 1; ++k) {
        const size_t a = k == 0 ? 0 : k - 1;
        const size_t b = k + 1 == n ? n - 1 : k + 1;
        const double dt = s.p[b].t_s - s.p[a].t_s;
        s.vx[k] = (s.p[b].x_m - s.p[a].x_m) / dt;
        s.vy[k] = (s.p[b].y_m - s.p[a].y_m) / dt;
      }
      out.push_back(std::move(s));
      start = i;
    }
  }
  return out;
}

struct State {
  double x, y, vx, vy, ax, ay;
};

// Cubic Hermite on [k, k+1] at time t: position, first and second derivative.
State Evaluate(const Segment& s, size_t k, double t) {
  if (s.p.size() == 1) return {s.p[0].x_m, s.p[0].y_m, 0, 0, 0, 0};
  const double t0 = s.p[k].t_s, h = s.p[k + 1].t_s - t0;
  const double u = (t - t0) / h;
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
  const double d00 = (6 * u * u - 6 * u) / h, d10 = 3 * u * u - 4 * u + 1;
  const double d01 = (-6 * u * u + 6 * u) / h, d11 = 3 * u * u - 2 * u;
  const double e00 = (12 * u - 6) / (h * h), e10 = (6 * u - 4) / h;
  const double e01 = (-12 * u + 6) / (h * h), e11 = (6 * u - 2) / h;
  auto mix = [&](double a, double b, double c, double d, double p0, double m0, double p1,
                 double m1) { return a * p0 + b * h * m0 + c * p1 + d * h * m1; };
  State st;
  st.x = mix(h00, h10, h01, h11, s.p[k].x_m, s.vx[k], s.p[k + 1].x_m, s.vx[k + 1]);
  st.y = mix(h00, h10, h01, h11, s.p[k].y_m, s.vy[k], s.p[k + 1].y_m, s.vy[k + 1]);
  // Derivatives: the tangent terms already carry h, so divide those basis derivatives by h.
  st.vx = d00 * s.p[k].x_m + d10 * s.vx[k] + d01 * s.p[k + 1].x_m + d11 * s.vx[k + 1];
  st.vy = d00 * s.p[k].y_m + d10 * s.vy[k] + d01 * s.p[k + 1].y_m + d11 * s.vy[k + 1];
  st.ax = e00 * s.p[k].x_m + e10 * s.vx[k] + e01 * s.p[k + 1].x_m + e11 * s.vx[k + 1];
  st.ay = e00 * s.p[k].y_m + e10 * s.vy[k] + e01 * s.p[k + 1].y_m + e11 * s.vy[k + 1];
  return st;
}

}  // namespace

std::vector<TrackedHumansMsg> InterpolateCrowd(const CrowdTracks& tracks,
                                               const CrowdImportOptions& o) {
  const std::vector<Segment> segments = Segments(tracks, o.dt_s);
  double t_first = INFINITY, t_last = -INFINITY;
  for (const auto& s : segments) {
    t_first = std::min(t_first, s.p.front().t_s);
    t_last = std::max(t_last, s.p.back().t_s);
  }
  std::vector<TrackedHumansMsg> out;
  if (segments.empty() || o.rate_hz <= 0) return out;
  const double c = std::cos(o.rotate_rad), sn = std::sin(o.rotate_rad);
  // Last heading per pedestrian, held while they stand still (heading of a zero velocity is
  // undefined).
  std::map<uint64_t, double> last_yaw;
  std::vector<size_t> cursor(segments.size(), 0);
  const auto ticks = static_cast<int64_t>(std::floor((t_last - t_first) * o.rate_hz + 1e-9));
  out.reserve(static_cast<size_t>(ticks + 1));
  for (int64_t n = 0; n <= ticks; ++n) {
    const double t = t_first + static_cast<double>(n) / o.rate_hz;
    TrackedHumansMsg msg;
    msg.header.frame_id = o.frame_id;
    msg.header.stamp =
        Time{o.start_time_ns + std::llround(static_cast<double>(n) * 1e9 / o.rate_hz)};
    for (size_t i = 0; i < segments.size(); ++i) {
      const Segment& s = segments[i];
      if (t < s.p.front().t_s - 1e-9 || t > s.p.back().t_s + 1e-9) continue;
      size_t& k = cursor[i];
      while (k + 2 < s.p.size() && t > s.p[k + 1].t_s) ++k;
      const State st = Evaluate(s, k, std::clamp(t, s.p.front().t_s, s.p.back().t_s));
      HumanTrack h;
      h.id = s.id;
      h.pose.x = c * st.x - sn * st.y + o.offset_x_m;
      h.pose.y = sn * st.x + c * st.y + o.offset_y_m;
      h.velocity.vx = c * st.vx - sn * st.vy;
      h.velocity.vy = sn * st.vx + c * st.vy;
      const double speed2 = st.vx * st.vx + st.vy * st.vy;
      constexpr double kMinSpeedForHeading = 0.05;  // m/s
      double& yaw = last_yaw.try_emplace(s.id, o.rotate_rad).first->second;
      if (speed2 > kMinSpeedForHeading * kMinSpeedForHeading) {
        yaw = std::atan2(h.velocity.vy, h.velocity.vx);
        h.velocity.omega = (st.vx * st.ay - st.vy * st.ax) / speed2;  // curvature * speed
      }
      h.pose.theta = yaw;
      h.radius_m = o.radius_m;
      h.confidence = 1.0;
      msg.humans.push_back(h);
    }
    out.push_back(std::move(msg));
  }
  return out;
}

}  // namespace coopnav::tools
