// Loading static maps in the ROS map_server format (a YAML description next to a PGM image) into
// our OccupancyGridMsg. Start-up code: errors come back as a message naming the file and the
// problem, never as an exception, so the daemon can print it and exit before reporting ready.
//
// Conventions (identical to ROS 1 map_server and Nav2's map_io, so users' existing files load):
//  - image row 0 is the *top* of the map; grid row 0 is the bottom (origin) row, so rows flip;
//  - occupancy p = (maxval - v) / maxval, or v / maxval with negate: 1;
//  - trinary: p > occupied_thresh -> 100, p < free_thresh -> 0, else -1 (unknown);
//  - scale:   as trinary, but between the thresholds 1 + 98 * (p - free) / (occupied - free);
//  - raw:     the pixel value itself (0..100 occupancy, anything else unknown).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/messages.h"

namespace coopnav::global {

enum class MapMode : uint8_t { kTrinary, kScale, kRaw };

// The YAML half of a map_server map.
struct MapMetadata {
  std::string image_path;  // resolved against the YAML file's directory when relative
  double resolution_m = 0.05;
  Pose2D origin;           // pose of the lower-left cell's corner
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

// A grey image as read from a PGM file; row 0 is the top row, as stored.
struct GrayImage {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t max_value = 255;
  std::vector<uint16_t> pixels;  // row-major, width * height
};

// Outcome of a load: `error` is empty on success and otherwise says which file and what is wrong.
template <typename T>
struct LoadResult {
  T value{};
  std::string error;
  bool ok() const { return error.empty(); }
};

// Reads a PGM, binary (P5, 8 or 16 bit big-endian) or ASCII (P2), with '#' comments.
LoadResult<GrayImage> ReadPgm(const std::string& path);

// Parses a map_server YAML file (image, resolution, origin, negate, occupied_thresh,
// free_thresh, optional mode).
LoadResult<MapMetadata> ReadMapMetadata(const std::string& yaml_path);

// Converts an image to a grid with the metadata's thresholds and mode (rows flipped).
OccupancyGridMsg ImageToOccupancyGrid(const GrayImage& image, const MapMetadata& metadata);

// YAML + image in one call; the grid's header frame is "map".
LoadResult<OccupancyGridMsg> LoadMap(const std::string& yaml_path);

}  // namespace coopnav::global
