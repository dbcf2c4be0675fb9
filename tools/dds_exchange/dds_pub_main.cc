// coopnav_dds_pub: publishes TrackedHumans and LaserScan at fixed rates with deterministic
// contents (see exchange_payloads.h), for coopnav_dds_sub in another process to verify.
#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "tools/dds_exchange/exchange_payloads.h"
#include "transport/participant.h"
#include "transport/topics.h"
#include "transport/typed.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  using namespace coopnav;
  CLI::App app{"Publishes TrackedHumans and LaserScan samples with checkable contents."};
  transport::ParticipantOptions po;
  double duration_s = 3.0, tracks_hz = 100.0, scan_hz = 40.0, wait_s = 10.0;
  int humans = 20, beams = 720, wait_subscribers = 0;
  bool reliable = false;
  std::string tracks_topic = transport::topics::kHumanTracks;
  std::string scan_topic = transport::topics::kScan;
  app.add_option("--domain", po.domain_id, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--profiles-file", po.profiles_file, "Fast DDS XML profiles file");
  app.add_option("--profile", po.profile_name, "participant profile in that file");
  app.add_option("--duration", duration_s, "seconds to publish")->check(CLI::Range(0.0, 3600.0));
  app.add_option("--tracks-hz", tracks_hz, "TrackedHumans rate (0 = off)")->check(CLI::Range(0.0, 2000.0));
  app.add_option("--scan-hz", scan_hz, "LaserScan rate (0 = off)")->check(CLI::Range(0.0, 2000.0));
  app.add_option("--humans", humans, "humans per TrackedHumans")->check(CLI::Range(0, 10000));
  app.add_option("--beams", beams, "beams per LaserScan")->check(CLI::Range(1, 1000000));
  app.add_option("--tracks-topic", tracks_topic, "topic for TrackedHumans");
  app.add_option("--scan-topic", scan_topic, "topic for LaserScan");
  app.add_flag("--reliable", reliable, "reliable QoS (loss-free) instead of sensor best effort");
  app.add_option("--wait-subscribers", wait_subscribers, "wait until this many readers matched")
      ->check(CLI::Range(0, 100));
  app.add_option("--wait-timeout", wait_s, "seconds to wait for readers");
  CLI11_PARSE(app, argc, argv);
  po.name = "coopnav_dds_pub";

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::string error;
  auto participant = transport::Participant::Create(po, &error);
  if (!participant) {
    std::fprintf(stderr, "coopnav_dds_pub: %s\n", error.c_str());
    return 2;
  }
  const auto kind = reliable ? transport::TopicKind::kReliableStream : transport::TopicKind::kSensor;
  transport::Writer<TrackedHumansMsg> tracks_writer(*participant, tracks_topic, kind);
  transport::Writer<LaserScanMsg> scan_writer(*participant, scan_topic, kind);
  if (!tracks_writer.ok() || !scan_writer.ok()) {
    std::fprintf(stderr, "coopnav_dds_pub: %s %s\n", tracks_writer.error().c_str(),
                 scan_writer.error().c_str());
    return 2;
  }
  if (wait_subscribers > 0) {
    const Duration timeout = Duration::FromSeconds(wait_s);
    if ((tracks_hz > 0 && !tracks_writer.WaitForReaders(wait_subscribers, timeout)) ||
        (scan_hz > 0 && !scan_writer.WaitForReaders(wait_subscribers, timeout))) {
      std::fprintf(stderr, "coopnav_dds_pub: no subscriber matched within %.1f s\n", wait_s);
      return 3;
    }
  }

  const SystemClock stamp_clock;
  TrackedHumansMsg tracks;
  LaserScanMsg scan;
  uint64_t n_tracks = 0, n_scans = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(duration_s));
  const auto period = [](double hz) {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / hz));
  };
  auto next_tracks = start, next_scan = start, next_progress = start + std::chrono::seconds(1);
  while (!g_stop) {
    const auto now = std::chrono::steady_clock::now();
    // Deadlines are absolute (start + n * period): the rate does not drift with send time.
    if (tracks_hz > 0 && now >= next_tracks && next_tracks < end) {
      tools::FillTracks(n_tracks, humans, stamp_clock.Now(), &tracks);
      if (tracks_writer.Write(tracks)) ++n_tracks;
      next_tracks = start + period(tracks_hz) * static_cast<int64_t>(n_tracks);
    }
    if (scan_hz > 0 && now >= next_scan && next_scan < end) {
      tools::FillScan(n_scans, beams, stamp_clock.Now(), &scan);
      if (scan_writer.Write(scan)) ++n_scans;
      next_scan = start + period(scan_hz) * static_cast<int64_t>(n_scans);
    }
    if (now >= next_progress) {
      std::fprintf(stderr, "coopnav_dds_pub: %.0f s, sent %llu tracks, %llu scans\n",
                   std::chrono::duration<double>(now - start).count(),
                   static_cast<unsigned long long>(n_tracks), static_cast<unsigned long long>(n_scans));
      next_progress += std::chrono::seconds(1);
    }
    const bool tracks_done = tracks_hz <= 0 || next_tracks >= end;
    const bool scans_done = scan_hz <= 0 || next_scan >= end;
    if (tracks_done && scans_done) break;
    auto wake = end;
    if (!tracks_done) wake = std::min(wake, next_tracks);
    if (!scans_done) wake = std::min(wake, next_scan);
    std::this_thread::sleep_until(wake);
  }
  if (reliable) {
    tracks_writer.WaitForAcknowledgments(Duration::FromSeconds(5));
    scan_writer.WaitForAcknowledgments(Duration::FromSeconds(5));
  }
  std::printf("sent tracks=%llu scans=%llu\n", static_cast<unsigned long long>(n_tracks),
              static_cast<unsigned long long>(n_scans));
  return 0;
}
