// coopnav import-crowd FILE.txt --out FILE.mcap: an ETH/UCY pedestrian file as a recording of
// rt/humans/tracks (coopnav_msgs/msg/TrackedHumans), for replays and planner evaluations.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "recording/mcap_writer.h"
#include "tools/coopnav/crowd_import.h"
#include "tools/coopnav/mcap_topics.h"
#include "tools/coopnav/subcommand.h"
#include "transport/topics.h"
#include "transport/typed.h"

namespace coopnav::tools {
namespace {

struct ImportArgs {
  std::string input;
  std::string out;
  double dt_s = 0.4;
  std::vector<double> offset{0.0, 0.0};
  double rotate_rad = 0.0;
  std::string frame = "map";
  double rate_hz = 10.0;
  double start_time_s = 1'700'000'000.0;
  double radius_m = 0.3;
  std::string topic = transport::topics::kHumanTracks;
  std::string compression = "zstd";
};

int RunImport(const ImportArgs& a) {
  CrowdTracks tracks;
  std::string error;
  if (!ParseCrowdFile(a.input, a.dt_s, &tracks, &error)) {
    std::fprintf(stderr, "coopnav import-crowd: %s\n", error.c_str());
    return 1;
  }
  CrowdImportOptions o;
  o.rate_hz = a.rate_hz;
  o.offset_x_m = a.offset[0];
  o.offset_y_m = a.offset[1];
  o.rotate_rad = a.rotate_rad;
  o.frame_id = a.frame;
  const double whole = std::floor(a.start_time_s);
  o.start_time_ns =
      static_cast<int64_t>(whole) * 1'000'000'000 + std::llround((a.start_time_s - whole) * 1e9);
  o.radius_m = a.radius_m;
  o.dt_s = a.dt_s;
  std::fprintf(stderr, "read %zu pedestrians from %s; interpolating at %.1f Hz\n", tracks.size(),
               a.input.c_str(), a.rate_hz);
  const std::vector<TrackedHumansMsg> messages = InterpolateCrowd(tracks, o);

  recording::McapWriter writer;
  recording::McapWriterOptions wo;
  wo.compression = *recording::ParseCompression(a.compression);
  if (!writer.Open(a.out, wo)) {
    std::fprintf(stderr, "coopnav import-crowd: %s\n", writer.error().c_str());
    return 1;
  }
  Ros2ChannelTable channels(&writer);
  const uint16_t channel = channels.Channel(a.topic, "coopnav_msgs/msg/TrackedHumans",
                                            transport::TopicKind::kSensor, &error);
  if (channel == 0) {
    std::fprintf(stderr, "coopnav import-crowd: %s\n", error.c_str());
    return 1;
  }
  std::vector<uint8_t> cdr;
  size_t humans = 0;
  for (size_t i = 0; i < messages.size(); ++i) {
    const auto& m = messages[i];
    if (!transport::SerializeCdr(m, &cdr)) {
      std::fprintf(stderr, "coopnav import-crowd: cannot serialise message %zu\n", i);
      return 1;
    }
    const auto t = static_cast<uint64_t>(m.header.stamp.ns);
    if (!writer.WriteMessage(channel, static_cast<uint32_t>(i), t, t, cdr.data(), cdr.size())) {
      std::fprintf(stderr, "coopnav import-crowd: %s\n", writer.error().c_str());
      return 1;
    }
    humans += m.humans.size();
    if (i % 500 == 0 || i + 1 == messages.size()) {
      std::fprintf(stderr, "\rwriting %zu/%zu messages", i + 1, messages.size());
    }
  }
  if (!writer.Close()) {
    std::fprintf(stderr, "\ncoopnav import-crowd: %s\n", writer.error().c_str());
    return 1;
  }
  const double duration =
      messages.empty() ? 0.0
                       : (messages.back().header.stamp - messages.front().header.stamp).Seconds();
  std::fprintf(stderr, "\nwrote %s: %zu messages over %.1f s, %zu pedestrians, %zu track samples\n",
               a.out.c_str(), messages.size(), duration, tracks.size(), humans);
  return 0;
}

RunFn SetupImport(CLI::App* app) {
  auto a = std::make_shared<ImportArgs>();
  app->add_option("file", a->input, "ETH/UCY annotation file (frame ped_id x y)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("--out", a->out, "MCAP file to write")->required();
  app->add_option("--dt", a->dt_s, "seconds per 10 annotation frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--rate", a->rate_hz, "output message rate [Hz]")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  app->add_option("--offset", a->offset, "X Y added to every position after rotation [m]")
      ->expected(2)
      ->capture_default_str();
  app->add_option("--rotate", a->rotate_rad, "rotation about the file's origin [rad]")
      ->capture_default_str();
  app->add_option("--frame", a->frame, "frame_id of the tracks")->capture_default_str();
  app->add_option("--start-time", a->start_time_s,
                  "stamp of the first frame, UNIX seconds (fixed default: reproducible files)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--radius", a->radius_m, "radius of each person [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--topic", a->topic, "topic name as on the wire")->capture_default_str();
  app->add_option("--compression", a->compression, "chunk compression")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}))
      ->capture_default_str();
  return [a] { return RunImport(*a); };
}

}  // namespace

COOPNAV_SUBCOMMAND("import-crowd", "Turn an ETH/UCY pedestrian file into a TrackedHumans recording",
                   SetupImport);

}  // namespace coopnav::tools
