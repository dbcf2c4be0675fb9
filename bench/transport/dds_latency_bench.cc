// DDS latency of our two hot input types through the real transport layer: TrackedHumans with
// 20 humans and LaserScan with 720 beams, publisher and subscriber in two participants of this
// process (shared-memory transport, as between two processes on the robot's computer).
// Arg 0: Fast DDS intra-process delivery (both ends in one process, the daemon's own topics);
// Arg 1: intra-process delivery off, so samples cross the shared-memory transport exactly as
// between two processes on one host.
// Each iteration is one sample from Write() to its arrival in the reader's queue, i.e. it
// includes serialisation, transport, deserialisation and our conversion and hand-over.
// Reported counters: p50_us and p99_us over all iterations.
#include <benchmark/benchmark.h>

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "tools/dds_exchange/exchange_payloads.h"
#include "transport/participant.h"
#include "transport/typed.h"

namespace coopnav {
namespace {

int BenchDomain() {
  const char* env = std::getenv("COOPNAV_BENCH_DOMAIN_ID");
  return env != nullptr ? std::atoi(env) : 200;
}

void ReportPercentiles(benchmark::State& state, std::vector<double>* us) {
  if (us->empty()) return;
  std::sort(us->begin(), us->end());
  state.counters["p50_us"] = (*us)[us->size() / 2];
  state.counters["p99_us"] = (*us)[std::min(us->size() - 1, us->size() * 99 / 100)];
}

template <typename Msg, typename Fill>
void RunLatency(benchmark::State& state, const char* topic, Fill fill) {
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = state.range(0) == 0 ? eprosima::fastrtps::INTRAPROCESS_FULL
                                                      : eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  std::string error;
  transport::ParticipantOptions po;
  po.domain_id = BenchDomain();
  auto pub = transport::Participant::Create(po, &error);
  auto sub = transport::Participant::Create(po, &error);
  if (!pub || !sub) {
    state.SkipWithError(error.c_str());
    return;
  }
  transport::Writer<Msg> writer(*pub, topic, transport::TopicKind::kReliableStream);
  transport::ReaderOptions ro;
  ro.kind = transport::TopicKind::kReliableStream;
  ro.delivery = transport::Delivery::kQueue;
  transport::Reader<Msg> reader(*sub, topic, ro);
  if (!writer.WaitForReaders(1, Duration::FromSeconds(10))) {
    state.SkipWithError("no discovery");
    return;
  }
  const SteadyClock clock;
  Msg msg;
  uint64_t n = 0;
  std::vector<double> us;
  for (auto _ : state) {
    fill(n, &msg);
    const uint64_t before = reader.received_count();
    const Time t0 = clock.Now();
    writer.Write(msg);
    if (!reader.WaitForSamples(before, Duration::FromSeconds(1))) {
      state.SkipWithError("sample lost");
      return;
    }
    const auto got = reader.queue().TryPop();
    us.push_back((got->arrival - t0).Seconds() * 1e6);
    ++n;
  }
  ReportPercentiles(state, &us);
}

void BM_DdsLatencyTrackedHumans20(benchmark::State& state) {
  RunLatency<TrackedHumansMsg>(state, "rt/bench/tracks", [](uint64_t n, TrackedHumansMsg* m) {
    tools::FillTracks(n, 20, Time{}, m);
  });
}
BENCHMARK(BM_DdsLatencyTrackedHumans20)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->Iterations(2000);

void BM_DdsLatencyLaserScan720(benchmark::State& state) {
  RunLatency<LaserScanMsg>(state, "rt/bench/scan", [](uint64_t n, LaserScanMsg* m) {
    tools::FillScan(n, 720, Time{}, m);
  });
}
BENCHMARK(BM_DdsLatencyLaserScan720)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->Iterations(2000);

}  // namespace
}  // namespace coopnav

BENCHMARK_MAIN();
