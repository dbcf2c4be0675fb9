#include "tools/dds_exchange/exchange_payloads.h"

#include <cmath>
#include <string>

namespace coopnav::tools {
namespace {

constexpr const char* kPrefix = "exchange/";

HumanTrack ExpectedHuman(uint64_t n, int k) {
  HumanTrack h;
  h.id = n * 1000 + static_cast<uint64_t>(k);
  const double t = 0.01 * static_cast<double>(n);
  h.pose = {static_cast<double>(k) + 0.9 * t, 0.25 * k - 0.1 * t, NormalizeAngle(0.2 * k + t)};
  h.velocity = {0.9, -0.1, 0.0};
  h.radius_m = 0.3;
  h.confidence = 1.0 - 0.01 * k;
  h.covariance[0] = 1e-4;
  h.covariance[4] = 1e-4;
  h.covariance[8] = 1e-3;
  return h;
}

float ExpectedRange(uint64_t n, int i) { return 1.0f + 0.001f * static_cast<float>((n + i) % 5000); }

}  // namespace

void FillTracks(uint64_t n, int num_humans, Time stamp, TrackedHumansMsg* out) {
  out->header.stamp = stamp;
  out->header.frame_id = kPrefix + std::to_string(n);
  out->humans.resize(num_humans);
  for (int k = 0; k < num_humans; ++k) out->humans[k] = ExpectedHuman(n, k);
}

void FillScan(uint64_t n, int num_beams, Time stamp, LaserScanMsg* out) {
  out->header.stamp = stamp;
  out->header.frame_id = kPrefix + std::to_string(n);
  out->angle_min_rad = -static_cast<float>(M_PI);
  out->angle_increment_rad = static_cast<float>(2.0 * M_PI / num_beams);
  out->angle_max_rad = out->angle_min_rad + out->angle_increment_rad * static_cast<float>(num_beams - 1);
  out->time_increment_s = 0.0f;
  out->scan_time_s = 0.025f;
  out->range_min_m = 0.05f;
  out->range_max_m = 10.0f;
  out->ranges_m.resize(num_beams);
  out->intensities.clear();
  for (int i = 0; i < num_beams; ++i) out->ranges_m[i] = ExpectedRange(n, i);
}

std::optional<uint64_t> SequenceOf(const Header& header) {
  const std::string& f = header.frame_id;
  if (f.rfind(kPrefix, 0) != 0) return std::nullopt;
  try {
    return std::stoull(f.substr(std::char_traits<char>::length(kPrefix)));
  } catch (...) {
    return std::nullopt;
  }
}

bool TracksMatch(const TrackedHumansMsg& got, int num_humans) {
  const auto n = SequenceOf(got.header);
  if (!n || static_cast<int>(got.humans.size()) != num_humans) return false;
  for (int k = 0; k < num_humans; ++k) {
    const HumanTrack want = ExpectedHuman(*n, k);
    const HumanTrack& h = got.humans[k];
    if (h.id != want.id || h.pose.x != want.pose.x || h.pose.y != want.pose.y ||
        std::abs(NormalizeAngle(h.pose.theta - want.pose.theta)) > 1e-12 ||
        h.velocity != want.velocity || h.radius_m != want.radius_m ||
        h.confidence != want.confidence || h.covariance != want.covariance) {
      return false;
    }
  }
  return true;
}

bool ScanMatches(const LaserScanMsg& got, int num_beams) {
  const auto n = SequenceOf(got.header);
  if (!n || static_cast<int>(got.ranges_m.size()) != num_beams) return false;
  for (int i = 0; i < num_beams; ++i) {
    if (got.ranges_m[i] != ExpectedRange(*n, i)) return false;
  }
  return got.range_max_m == 10.0f && got.scan_time_s == 0.025f;
}

}  // namespace coopnav::tools
