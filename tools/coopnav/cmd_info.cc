// coopnav info FILE.mcap: what a recording holds, like `ros2 bag info`.
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <string>

#include "recording/mcap_reader.h"
#include "tools/coopnav/common_options.h"
#include "tools/coopnav/subcommand.h"

namespace coopnav::tools {
namespace {

std::string FormatTime(uint64_t ns) {
  const std::time_t s = static_cast<std::time_t>(ns / 1'000'000'000ull);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[64];
  std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M:%S", &tm);
  char out[128];
  std::snprintf(out, sizeof(out), "%s.%03llu UTC (%llu.%09llu)", buf,
                static_cast<unsigned long long>(ns % 1'000'000'000ull / 1'000'000ull),
                static_cast<unsigned long long>(ns / 1'000'000'000ull),
                static_cast<unsigned long long>(ns % 1'000'000'000ull));
  return out;
}

struct InfoArgs {
  std::string file;
  bool verify = false;
};

int RunInfo(const InfoArgs& args) {
  auto reader = std::make_unique<recording::McapReader>();
  if (!reader->Open(args.file)) {
    std::fprintf(stderr, "coopnav info: %s\n", reader->error().c_str());
    // Show what is readable; the exit status still says the file is damaged.
    reader = std::make_unique<recording::McapReader>();
    if (!reader->Open(args.file, {.recover = true})) return 1;
    std::fprintf(stderr, "coopnav info: showing what is readable\n");
  }
  // Per-channel first/last log time for rates; counts from the summary when present.
  struct Span {
    uint64_t first = 0, last = 0, count = 0, bytes = 0;
  };
  std::map<uint16_t, Span> spans;
  if (!reader->ReadMessages([&](const recording::McapMessageView& m) {
        Span& s = spans[m.channel->id];
        if (s.count == 0) s.first = m.log_time;
        s.last = m.log_time;
        ++s.count;
        s.bytes += m.data.size();
        return true;
      })) {
    std::fprintf(stderr, "coopnav info: %s\n", reader->error().c_str());
    return 1;
  }
  const auto& st = reader->statistics();
  const double duration_s =
      st.message_count > 0 ? static_cast<double>(st.message_end_time - st.message_start_time) * 1e-9
                           : 0.0;
  std::string compressions;
  for (const auto& ci : reader->chunk_indexes()) {
    const std::string c = ci.compression.empty() ? "none" : ci.compression;
    if (compressions.find(c) == std::string::npos)
      compressions += (compressions.empty() ? "" : ", ") + c;
  }
  std::printf("File:              %s\n", args.file.c_str());
  std::printf("Size:              %s\n",
              HumanBytes(static_cast<double>(reader->file_size())).c_str());
  std::printf("Storage:           mcap, profile \"%s\", written by \"%s\"\n",
              reader->header().profile.c_str(), reader->header().library.c_str());
  if (reader->indexed()) {
    std::printf("Chunks:            %zu (%s), indexed\n", reader->chunk_indexes().size(),
                compressions.c_str());
  } else {
    std::printf("Chunks:            none indexed (read by scanning)\n");
  }
  if (reader->recovered()) std::printf("Damaged:           %s\n", reader->recovery_note().c_str());
  std::printf("Duration:          %.3f s\n", duration_s);
  if (st.message_count > 0) {
    std::printf("Start:             %s\n", FormatTime(st.message_start_time).c_str());
    std::printf("End:               %s\n", FormatTime(st.message_end_time).c_str());
  }
  std::printf("Messages:          %llu\n", static_cast<unsigned long long>(st.message_count));
  std::printf("Topic information:\n");
  for (const auto& [id, channel] : reader->channels()) {
    const auto* schema = reader->SchemaOf(channel);
    const Span& s = spans[id];
    const double span_s = static_cast<double>(s.last - s.first) * 1e-9;
    const double rate = s.count > 1 && span_s > 0 ? static_cast<double>(s.count - 1) / span_s : 0.0;
    std::printf(
        "  Topic: %s | Type: %s | Count: %llu | Rate: %.2f Hz | Size: %s | "
        "Serialization Format: %s\n",
        channel.topic.c_str(), schema != nullptr ? schema->name.c_str() : "(none)",
        static_cast<unsigned long long>(s.count), rate,
        HumanBytes(static_cast<double>(s.bytes)).c_str(), channel.message_encoding.c_str());
  }
  if (args.verify) {
    if (!reader->Verify()) {
      std::printf("Verify:            FAILED: %s\n", reader->error().c_str());
      return 1;
    }
    std::printf("Verify:            all CRCs and records valid\n");
  }
  return reader->recovered() ? 1 : 0;
}

RunFn SetupInfo(CLI::App* app) {
  auto args = std::make_shared<InfoArgs>();
  app->add_option("file", args->file, "MCAP recording")->required()->check(CLI::ExistingFile);
  app->add_flag("--verify", args->verify, "also check every record and CRC in the file");
  return [args] { return RunInfo(*args); };
}

}  // namespace

COOPNAV_SUBCOMMAND("info", "Topics, types, counts, duration and rates of an MCAP recording",
                   SetupInfo);

}  // namespace coopnav::tools
