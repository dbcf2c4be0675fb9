// coopnav_dds_sub: receives TrackedHumans and LaserScan from coopnav_dds_pub in another
// process, checks every sample's contents and order, reports loss and latency, and exits 0
// only if everything expected arrived intact.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <set>
#include <thread>
#include <vector>

#include "tools/dds_exchange/exchange_payloads.h"
#include "transport/participant.h"
#include "transport/topics.h"
#include "transport/typed.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

struct StreamStats {
  explicit StreamStats(const char* stream_name) : name(stream_name) {}
  const char* name;
  uint64_t received = 0;
  uint64_t bad_content = 0;
  uint64_t duplicates = 0;
  uint64_t out_of_order = 0;
  int64_t last_seq = -1;
  std::set<uint64_t> seen;
  std::vector<double> latency_ms;

  void Add(uint64_t seq, bool content_ok, double latency) {
    ++received;
    if (!content_ok) ++bad_content;
    if (!seen.insert(seq).second) ++duplicates;
    if (static_cast<int64_t>(seq) < last_seq) ++out_of_order;
    last_seq = std::max<int64_t>(last_seq, static_cast<int64_t>(seq));
    latency_ms.push_back(latency);
  }

  double Percentile(double p) const {
    if (latency_ms.empty()) return 0.0;
    std::vector<double> v = latency_ms;
    const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
  }

  // Loss counts sequence numbers 0..expected-1 that never arrived.
  bool Report(uint64_t expected) const {
    uint64_t missing = 0;
    for (uint64_t s = 0; s < expected; ++s) missing += seen.contains(s) ? 0 : 1;
    std::printf("%-6s received %llu", name, static_cast<unsigned long long>(received));
    if (expected > 0) std::printf("/%llu, lost %llu", static_cast<unsigned long long>(expected),
                                  static_cast<unsigned long long>(missing));
    std::printf(", bad content %llu, duplicates %llu, out of order %llu, latency p50 %.3f ms p99 %.3f ms\n",
                static_cast<unsigned long long>(bad_content), static_cast<unsigned long long>(duplicates),
                static_cast<unsigned long long>(out_of_order), Percentile(0.5), Percentile(0.99));
    return bad_content == 0 && duplicates == 0 && out_of_order == 0 && missing == 0;
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace coopnav;
  CLI::App app{"Receives and verifies what coopnav_dds_pub publishes."};
  transport::ParticipantOptions po;
  uint64_t expect_tracks = 0, expect_scans = 0;
  int humans = 20, beams = 720;
  double timeout_s = 10.0;
  bool reliable = false, verbose = false;
  std::string tracks_topic = transport::topics::kHumanTracks;
  std::string scan_topic = transport::topics::kScan;
  app.add_option("--domain", po.domain_id, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--profiles-file", po.profiles_file, "Fast DDS XML profiles file");
  app.add_option("--profile", po.profile_name, "participant profile in that file");
  app.add_option("--expect-tracks", expect_tracks, "TrackedHumans samples expected (0 = any)");
  app.add_option("--expect-scans", expect_scans, "LaserScan samples expected (0 = any)");
  app.add_option("--humans", humans, "humans per TrackedHumans the publisher sends");
  app.add_option("--beams", beams, "beams per LaserScan the publisher sends");
  app.add_option("--timeout", timeout_s, "seconds to wait in all")->check(CLI::Range(0.1, 3600.0));
  app.add_option("--tracks-topic", tracks_topic, "topic for TrackedHumans");
  app.add_option("--scan-topic", scan_topic, "topic for LaserScan");
  app.add_flag("--reliable", reliable, "reliable QoS (must match the publisher for loss-free)");
  app.add_flag("-v,--verbose", verbose, "print the first sample of each stream");
  CLI11_PARSE(app, argc, argv);
  po.name = "coopnav_dds_sub";

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::string error;
  auto participant = transport::Participant::Create(po, &error);
  if (!participant) {
    std::fprintf(stderr, "coopnav_dds_sub: %s\n", error.c_str());
    return 2;
  }
  const SystemClock arrival_clock;  // the publisher stamps with system time too
  transport::ReaderOptions ro;
  ro.kind = reliable ? transport::TopicKind::kReliableStream : transport::TopicKind::kSensor;
  ro.delivery = transport::Delivery::kQueue;
  ro.queue_capacity = 4096;
  ro.clock = &arrival_clock;
  transport::Reader<TrackedHumansMsg> tracks_reader(*participant, tracks_topic, ro);
  transport::Reader<LaserScanMsg> scan_reader(*participant, scan_topic, ro);
  if (!tracks_reader.ok() || !scan_reader.ok()) {
    std::fprintf(stderr, "coopnav_dds_sub: %s %s\n", tracks_reader.error().c_str(),
                 scan_reader.error().c_str());
    return 2;
  }
  std::fprintf(stderr, "coopnav_dds_sub: listening on %s and %s (domain %d)\n", tracks_topic.c_str(),
               scan_topic.c_str(), participant->domain_id());

  StreamStats tracks("tracks"), scans("scans");
  bool printed_tracks = false, printed_scan = false;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s));
  const auto done = [&] {
    return (expect_tracks > 0 || expect_scans > 0) && tracks.seen.size() >= expect_tracks &&
           scans.seen.size() >= expect_scans;
  };
  while (!g_stop && !done() && std::chrono::steady_clock::now() < deadline) {
    bool any = false;
    while (auto r = tracks_reader.queue().TryPop()) {
      any = true;
      const auto seq = tools::SequenceOf(r->msg.header);
      tracks.Add(seq.value_or(UINT64_MAX), tools::TracksMatch(r->msg, humans),
                 (r->arrival - r->msg.header.stamp).Milliseconds());
      if (verbose && !printed_tracks && !r->msg.humans.empty()) {
        const auto& h = r->msg.humans.front();
        std::printf("first TrackedHumans: %zu humans, human %llu at (%.2f, %.2f) m moving (%.2f, %.2f) m/s\n",
                    r->msg.humans.size(), static_cast<unsigned long long>(h.id), h.pose.x, h.pose.y,
                    h.velocity.vx, h.velocity.vy);
        printed_tracks = true;
      }
    }
    while (auto r = scan_reader.queue().TryPop()) {
      any = true;
      const auto seq = tools::SequenceOf(r->msg.header);
      scans.Add(seq.value_or(UINT64_MAX), tools::ScanMatches(r->msg, beams),
                (r->arrival - r->msg.header.stamp).Milliseconds());
      if (verbose && !printed_scan) {
        std::printf("first LaserScan: %zu beams over [%.2f, %.2f] rad, ranges %.2f..%.2f m\n",
                    r->msg.ranges_m.size(), r->msg.angle_min_rad, r->msg.angle_max_rad,
                    r->msg.range_min_m, r->msg.range_max_m);
        printed_scan = true;
      }
    }
    if (!any) {
      const uint64_t t = tracks_reader.received_count();
      tracks_reader.WaitForSamples(t, Duration::FromMilliseconds(5));
    }
  }
  const uint64_t dropped = tracks_reader.queue().dropped() + scan_reader.queue().dropped();
  const bool ok_tracks = tracks.Report(expect_tracks);
  const bool ok_scans = scans.Report(expect_scans);
  if (dropped > 0) std::printf("dropped from full queues: %llu\n", static_cast<unsigned long long>(dropped));
  return (ok_tracks && ok_scans && dropped == 0) ? 0 : 1;
}
