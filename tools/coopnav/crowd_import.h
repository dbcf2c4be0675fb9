// ETH/UCY pedestrian annotation files -> TrackedHumans messages.
//
// The files (biwi_eth, biwi_hotel, crowds_zara*, students*) are tab-separated lines
// `frame ped_id x y` in metres, annotated every 10 video frames = 0.4 s. Each pedestrian's
// samples become a C1 cubic Hermite curve whose knot velocities are central differences of the
// samples (one-sided at the ends), so positions and velocities are smooth between annotations
// and can be emitted at any rate. Heading follows the velocity; the yaw rate is the curve's.
// A gap of more than 2.5 annotation periods splits a track (nothing is invented over it).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/messages.h"

namespace coopnav::tools {

struct CrowdSample {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
};

// ped_id -> samples sorted by time (t = frame * dt_s / 10).
using CrowdTracks = std::map<uint64_t, std::vector<CrowdSample>>;

// False with *error naming the line on malformed input.
bool ParseCrowdFile(const std::string& path, double dt_s, CrowdTracks* tracks, std::string* error);

struct CrowdImportOptions {
  double rate_hz = 10.0;    // output message rate
  double offset_x_m = 0.0;  // applied after the rotation
  double offset_y_m = 0.0;
  double rotate_rad = 0.0;  // about the file's origin
  std::string frame_id = "map";
  int64_t start_time_ns = 0;  // stamp of the first annotated frame (UNIX epoch)
  double radius_m = 0.3;
  double dt_s = 0.4;  // annotation period, for gap detection
};

// One message per output tick from the first to the last annotated time, each with every
// pedestrian whose track covers that instant (possibly none).
std::vector<TrackedHumansMsg> InterpolateCrowd(const CrowdTracks& tracks,
                                               const CrowdImportOptions& options);

}  // namespace coopnav::tools
