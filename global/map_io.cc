#include "global/map_io.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace coopnav::global {
namespace {

// Skips whitespace and '#' comments in a PNM header.
void SkipSpaceAndComments(const std::string& data, size_t& pos) {
  while (pos < data.size()) {
    if (std::isspace(static_cast<unsigned char>(data[pos]))) {
      ++pos;
    } else if (data[pos] == '#') {
      while (pos < data.size() && data[pos] != '\n') ++pos;
    } else {
      break;
    }
  }
}

bool ReadHeaderNumber(const std::string& data, size_t& pos, uint64_t& out) {
  SkipSpaceAndComments(data, pos);
  if (pos >= data.size() || !std::isdigit(static_cast<unsigned char>(data[pos]))) return false;
  out = 0;
  while (pos < data.size() && std::isdigit(static_cast<unsigned char>(data[pos]))) {
    out = out * 10 + static_cast<uint64_t>(data[pos] - '0');
    if (out > (1ull << 32)) return false;
    ++pos;
  }
  return true;
}

}  // namespace

LoadResult<GrayImage> ReadPgm(const std::string& path) {
  LoadResult<GrayImage> result;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    result.error = path + ": cannot open image";
    return result;
  }
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.size() < 2 || data[0] != 'P' || (data[1] != '5' && data[1] != '2')) {
    result.error = path + ": not a PGM image (expected magic P5 or P2)";
    return result;
  }
  const bool binary = data[1] == '5';
  size_t pos = 2;
  uint64_t width = 0;
  uint64_t height = 0;
  uint64_t max_value = 0;
  if (!ReadHeaderNumber(data, pos, width) || !ReadHeaderNumber(data, pos, height) ||
      !ReadHeaderNumber(data, pos, max_value)) {
    result.error = path + ": malformed PGM header (width, height, maxval)";
    return result;
  }
  if (width == 0 || height == 0 || width > 100000 || height > 100000) {
    result.error = path + ": PGM size " + std::to_string(width) + "x" + std::to_string(height) +
                   " is outside 1..100000";
    return result;
  }
  if (max_value == 0 || max_value > 65535) {
    result.error = path + ": PGM maxval " + std::to_string(max_value) + " is outside 1..65535";
    return result;
  }
  GrayImage& image = result.value;
  image.width = static_cast<uint32_t>(width);
  image.height = static_cast<uint32_t>(height);
  image.max_value = static_cast<uint32_t>(max_value);
  const size_t count = static_cast<size_t>(width * height);
  // The header is untrusted: a 20-byte file may declare 100000 x 100000 pixels. Check that the
  // file can hold that many before allocating (P5: 1 or 2 bytes a pixel; P2: at least a digit
  // and a separator each), so a bad map fails with a message instead of exhausting memory.
  const size_t bytes_per_pixel = max_value > 255 ? 2 : 1;
  const size_t available = pos > data.size() ? 0 : data.size() - pos;
  if (binary && available < count * bytes_per_pixel + 1) {
    result.error = path + ": truncated P5 raster (" + std::to_string(available == 0 ? 0 : available - 1) +
                   " bytes, expected " + std::to_string(count * bytes_per_pixel) + ")";
    return result;
  }
  if (!binary && available < 2 * count - 1) {
    result.error = path + ": truncated or malformed P2 raster (" + std::to_string(count) +
                   " pixels need at least " + std::to_string(2 * count - 1) + " bytes, the file has " +
                   std::to_string(available) + ")";
    return result;
  }
  image.pixels.resize(count);
  if (binary) {
    // Exactly one whitespace byte separates maxval from the raster.
    if (pos >= data.size() || !std::isspace(static_cast<unsigned char>(data[pos]))) {
      result.error = path + ": malformed PGM header (no whitespace before raster)";
      return result;
    }
    ++pos;
    if (data.size() - pos < count * bytes_per_pixel) {
      result.error = path + ": truncated P5 raster (" + std::to_string(data.size() - pos) +
                     " bytes, expected " + std::to_string(count * bytes_per_pixel) + ")";
      return result;
    }
    for (size_t i = 0; i < count; ++i) {
      const auto* p = reinterpret_cast<const unsigned char*>(data.data() + pos + i * bytes_per_pixel);
      image.pixels[i] = bytes_per_pixel == 2 ? static_cast<uint16_t>((p[0] << 8) | p[1]) : p[0];
    }
  } else {
    for (size_t i = 0; i < count; ++i) {
      uint64_t v = 0;
      if (!ReadHeaderNumber(data, pos, v)) {
        result.error = path + ": truncated or malformed P2 raster at pixel " + std::to_string(i);
        return result;
      }
      if (v > max_value) {
        result.error = path + ": P2 pixel " + std::to_string(i) + " value " + std::to_string(v) +
                       " exceeds maxval " + std::to_string(max_value);
        return result;
      }
      image.pixels[i] = static_cast<uint16_t>(v);
    }
  }
  for (uint16_t v : image.pixels) {
    if (v > max_value) {
      result.error = path + ": pixel value exceeds maxval";
      return result;
    }
  }
  return result;
}

LoadResult<MapMetadata> ReadMapMetadata(const std::string& yaml_path) {
  LoadResult<MapMetadata> result;
  MapMetadata& m = result.value;
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    result.error = yaml_path + ": cannot open map YAML";
    return result;
  } catch (const YAML::Exception& e) {
    result.error = yaml_path + ": YAML syntax error: " + e.what();
    return result;
  }
  if (!root.IsMap()) {
    result.error = yaml_path + ": expected a YAML map with image, resolution, origin, ...";
    return result;
  }
  auto fail = [&](const std::string& key, const std::string& what) {
    result.error = yaml_path + ": " + key + ": " + what;
    return result;
  };
  try {
    for (const char* key : {"image", "resolution", "origin", "occupied_thresh", "free_thresh",
                            "negate"}) {
      if (!root[key]) return fail(key, "missing (required by the map_server format)");
    }
    const std::string image = root["image"].as<std::string>();
    if (image.empty()) return fail("image", "empty");
    std::filesystem::path image_path(image);
    if (image_path.is_relative()) {
      image_path = std::filesystem::path(yaml_path).parent_path() / image_path;
    }
    m.image_path = image_path.string();
    m.resolution_m = root["resolution"].as<double>();
    if (!(m.resolution_m > 0.0) || !std::isfinite(m.resolution_m)) {
      return fail("resolution", "must be a positive number of metres per cell");
    }
    const YAML::Node origin = root["origin"];
    if (!origin.IsSequence() || origin.size() != 3) {
      return fail("origin", "expected [x, y, yaw]");
    }
    m.origin = {origin[0].as<double>(), origin[1].as<double>(), origin[2].as<double>()};
    if (!IsFinite(m.origin)) return fail("origin", "not finite");
    // negate is 0/1 in most files, true/false in some.
    const std::string negate = root["negate"].as<std::string>();
    if (negate == "0" || negate == "false") {
      m.negate = false;
    } else if (negate == "1" || negate == "true") {
      m.negate = true;
    } else {
      return fail("negate", "'" + negate + "' is not 0/1");
    }
    m.occupied_thresh = root["occupied_thresh"].as<double>();
    m.free_thresh = root["free_thresh"].as<double>();
    if (!(m.occupied_thresh >= 0.0 && m.occupied_thresh <= 1.0)) {
      return fail("occupied_thresh", "must be in [0, 1]");
    }
    if (!(m.free_thresh >= 0.0 && m.free_thresh <= 1.0)) {
      return fail("free_thresh", "must be in [0, 1]");
    }
    if (m.free_thresh >= m.occupied_thresh) {
      return fail("free_thresh", "must be below occupied_thresh");
    }
    if (root["mode"]) {
      const std::string mode = root["mode"].as<std::string>();
      if (mode == "trinary") {
        m.mode = MapMode::kTrinary;
      } else if (mode == "scale") {
        m.mode = MapMode::kScale;
      } else if (mode == "raw") {
        m.mode = MapMode::kRaw;
      } else {
        return fail("mode", "'" + mode + "' is not one of {trinary, scale, raw}");
      }
    }
  } catch (const YAML::Exception& e) {
    result.error = yaml_path + ": bad value: " + e.what();
    return result;
  }
  return result;
}

OccupancyGridMsg ImageToOccupancyGrid(const GrayImage& image, const MapMetadata& metadata) {
  OccupancyGridMsg grid;
  grid.header.frame_id = "map";
  grid.resolution_m = static_cast<float>(metadata.resolution_m);
  grid.width = image.width;
  grid.height = image.height;
  grid.origin = metadata.origin;
  grid.data.resize(static_cast<size_t>(image.width) * image.height);
  const double max_value = static_cast<double>(image.max_value);
  for (uint32_t row = 0; row < image.height; ++row) {
    const uint32_t grid_row = image.height - 1 - row;  // image top row is the map's far edge
    for (uint32_t col = 0; col < image.width; ++col) {
      const uint16_t v = image.pixels[static_cast<size_t>(row) * image.width + col];
      int8_t value = -1;
      if (metadata.mode == MapMode::kRaw) {
        value = v <= 100 ? static_cast<int8_t>(v) : int8_t{-1};
      } else {
        const double occ = metadata.negate ? v / max_value : (max_value - v) / max_value;
        if (occ > metadata.occupied_thresh) {
          value = 100;
        } else if (occ < metadata.free_thresh) {
          value = 0;
        } else if (metadata.mode == MapMode::kTrinary) {
          value = -1;
        } else {
          const double ratio =
              (occ - metadata.free_thresh) / (metadata.occupied_thresh - metadata.free_thresh);
          value = static_cast<int8_t>(1 + std::lround(98.0 * ratio));
        }
      }
      grid.data[static_cast<size_t>(grid_row) * image.width + col] = value;
    }
  }
  return grid;
}

LoadResult<OccupancyGridMsg> LoadMap(const std::string& yaml_path) {
  LoadResult<OccupancyGridMsg> result;
  const LoadResult<MapMetadata> metadata = ReadMapMetadata(yaml_path);
  if (!metadata.ok()) {
    result.error = metadata.error;
    return result;
  }
  const LoadResult<GrayImage> image = ReadPgm(metadata.value.image_path);
  if (!image.ok()) {
    result.error = yaml_path + ": image: " + image.error;
    return result;
  }
  result.value = ImageToOccupancyGrid(image.value, metadata.value);
  return result;
}

}  // namespace coopnav::global
