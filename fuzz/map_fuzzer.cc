// Fuzzes the static map loader (global/map_io): a map_server YAML description and a PGM image
// (P5 8/16 bit or P2), loaded from files as the daemon and the tools load them. One input is two
// records (fuzz/fuzz_input.h): the YAML text, then the image bytes; the YAML is written as
// map.yaml and the image as map.pgm next to it (the seeds' `image: map.pgm` finds it).
//
// Oracle: LoadMap/ReadPgm/ReadMapMetadata return an error or a grid; never a crash, an exception
// or a sanitizer report; a grid that loads has width * height cells.
#include <cstdint>
#include <cstdlib>
#include <span>

#include "fuzz/fuzz_input.h"
#include "global/map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace coopnav;
  fuzz::RecordReader records(data, size);
  uint8_t tag = 0;
  std::span<const uint8_t> yaml, image;
  records.Next(&tag, &yaml);
  records.Next(&tag, &image);
  const std::string yaml_path = fuzz::WriteScratch("map.yaml", yaml);
  const std::string image_path = fuzz::WriteScratch("map.pgm", image);

  const auto pgm = global::ReadPgm(image_path);
  if (pgm.ok()) {
    if (pgm.value.pixels.size() != static_cast<size_t>(pgm.value.width) * pgm.value.height) {
      std::abort();
    }
    const OccupancyGridMsg grid = global::ImageToOccupancyGrid(pgm.value, global::MapMetadata{});
    if (grid.data.size() != static_cast<size_t>(grid.width) * grid.height) std::abort();
  }
  const auto map = global::LoadMap(yaml_path);
  if (map.ok() && map.value.data.size() != static_cast<size_t>(map.value.width) * map.value.height) {
    std::abort();
  }
  return 0;
}
