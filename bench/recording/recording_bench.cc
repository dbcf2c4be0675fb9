// MCAP write and read throughput (payload MB/s) for each chunk compression, over 10 s of a
// robot's traffic: 720-beam scans at 40 Hz (smooth ranges plus noise, like a real room),
// 20-person tracks at 100 Hz and odometry at 50 Hz. Files go to the temp directory (page cache:
// this measures the library, not the disk).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "recording/mcap_reader.h"
#include "recording/mcap_writer.h"

namespace coopnav::recording {
namespace {

struct Traffic {
  struct Msg {
    int channel;
    uint64_t log_time;
    std::vector<uint8_t> data;
  };
  std::vector<Msg> messages;
  uint64_t payload_bytes = 0;
};

template <typename T>
void Append(std::vector<uint8_t>* out, T v) {
  const auto* p = reinterpret_cast<const uint8_t*>(&v);
  out->insert(out->end(), p, p + sizeof(T));
}

const Traffic& MakeTraffic() {
  static const Traffic traffic = [] {
    Traffic t;
    std::mt19937 rng(1);
    std::normal_distribution<float> noise(0.0f, 0.01f);
    const uint64_t t0 = 1'700'000'000'000'000'000ull;
    for (uint64_t ms = 0; ms < 10'000; ms += 5) {
      const uint64_t now = t0 + ms * 1'000'000ull;
      if (ms % 25 == 0) {  // scan, 40 Hz
        std::vector<uint8_t> d = {0, 1, 0, 0};
        for (int i = 0; i < 720; ++i) {
          const double a = i * M_PI / 360.0;
          Append(&d, static_cast<float>(3.0 + std::sin(a * 3 + ms * 1e-3) + noise(rng)));
        }
        t.messages.push_back({0, now, std::move(d)});
      }
      if (ms % 10 == 0) {  // tracks, 100 Hz: 20 people x (id, pose, twist, radius, conf, cov)
        std::vector<uint8_t> d = {0, 1, 0, 0};
        for (int h = 0; h < 20; ++h) {
          Append<uint64_t>(&d, h);
          for (int f = 0; f < 13; ++f) Append(&d, std::sin(h + f + ms * 1e-3) * 5.0);
          for (int f = 0; f < 9; ++f) Append(&d, 0.0);
        }
        t.messages.push_back({1, now, std::move(d)});
      }
      if (ms % 20 == 0) {  // odometry, 50 Hz
        std::vector<uint8_t> d = {0, 1, 0, 0};
        for (int f = 0; f < 85; ++f) Append(&d, f < 13 ? std::cos(f + ms * 1e-3) : 0.0);
        t.messages.push_back({2, now, std::move(d)});
      }
    }
    for (const auto& m : t.messages) t.payload_bytes += m.data.size();
    return t;
  }();
  return traffic;
}

std::string BenchPath(Compression c) {
  return (std::filesystem::temp_directory_path() /
          ("coopnav_bench_recording_" +
           std::string(c == Compression::kNone ? "none" : CompressionName(c)) + ".mcap"))
      .string();
}

bool WriteTraffic(const std::string& path, Compression c) {
  const Traffic& t = MakeTraffic();
  McapWriter w;
  McapWriterOptions o;
  o.compression = c;
  if (!w.Open(path, o)) return false;
  const uint16_t s = w.AddSchema("x/msg/Y", "ros2msg", "uint8[] data\n");
  const uint16_t ch[3] = {w.AddChannel(s, "rt/scan", "cdr"),
                          w.AddChannel(s, "rt/humans/tracks", "cdr"),
                          w.AddChannel(s, "rt/odom", "cdr")};
  uint32_t seq = 0;
  for (const auto& m : t.messages) {
    if (!w.WriteMessage(ch[m.channel], seq++, m.log_time, m.log_time, m.data.data(), m.data.size()))
      return false;
  }
  return w.Close();
}

void BM_Write(benchmark::State& state) {
  const auto c = static_cast<Compression>(state.range(0));
  const std::string path = BenchPath(c);
  for (auto _ : state) {
    if (!WriteTraffic(path, c)) state.SkipWithError("write failed");
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * MakeTraffic().payload_bytes));
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  state.counters["payload_MB"] = static_cast<double>(MakeTraffic().payload_bytes) / 1e6;
  state.SetLabel(c == Compression::kNone ? "none" : std::string(CompressionName(c)));
}

void BM_Read(benchmark::State& state) {
  const auto c = static_cast<Compression>(state.range(0));
  const std::string path = BenchPath(c);
  if (!WriteTraffic(path, c)) state.SkipWithError("write failed");
  for (auto _ : state) {
    McapReader r;
    if (!r.Open(path)) state.SkipWithError(r.error().c_str());
    uint64_t bytes = 0;
    if (!r.ReadMessages([&](const McapMessageView& m) {
          bytes += m.data.size();
          return true;
        })) {
      state.SkipWithError(r.error().c_str());
    }
    benchmark::DoNotOptimize(bytes);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * MakeTraffic().payload_bytes));
  state.SetLabel(c == Compression::kNone ? "none" : std::string(CompressionName(c)));
}

// One topic out of three over 2 s of the 10: what the indexes save a ranged read.
void BM_ReadOneTopicTwoSeconds(benchmark::State& state) {
  const std::string path = BenchPath(Compression::kZstd);
  if (!WriteTraffic(path, Compression::kZstd)) state.SkipWithError("write failed");
  McapReadRange range;
  range.topics = {"rt/humans/tracks"};
  range.start_time = 1'700'000'004'000'000'000ull;
  range.end_time = 1'700'000'006'000'000'000ull;
  uint64_t n = 0;
  for (auto _ : state) {
    McapReader r;
    if (!r.Open(path)) state.SkipWithError(r.error().c_str());
    n = 0;
    r.ReadMessages(range, [&](const McapMessageView&) { return ++n > 0; });
  }
  state.counters["messages"] = static_cast<double>(n);
}

#define COOPNAV_COMPRESSIONS                      \
  Arg(static_cast<int>(Compression::kNone))       \
      ->Arg(static_cast<int>(Compression::kZstd)) \
      ->Arg(static_cast<int>(Compression::kLz4))
BENCHMARK(BM_Write)->COOPNAV_COMPRESSIONS->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Read)->COOPNAV_COMPRESSIONS->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadOneTopicTwoSeconds)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace coopnav::recording

BENCHMARK_MAIN();
