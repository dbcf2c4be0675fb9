// coopnav replay FILE.mcap: republishes a recording over DDS with its original timing (scaled
// by --rate), from --start seconds in, optionally only some topics, optionally in a loop.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "recording/mcap_reader.h"
#include "tools/coopnav/common_options.h"
#include "tools/coopnav/message_types.h"
#include "tools/coopnav/subcommand.h"

namespace coopnav::tools {
namespace {

struct ReplayArgs {
  std::string file;
  double rate = 1.0;
  double start_s = 0.0;
  std::vector<std::string> topics;
  bool loop = false;
  double wait_subscribers_s = 0.0;
  std::string qos;
  transport::ParticipantOptions participant;
};

struct Publication {
  std::unique_ptr<TopicPublisher> publisher;
  uint64_t published = 0;
  uint64_t failed = 0;
};

int RunReplay(const ReplayArgs& a) {
  recording::McapReader reader;
  if (!reader.Open(a.file)) {
    std::fprintf(stderr, "coopnav replay: %s\n", reader.error().c_str());
    return 1;
  }
  const std::vector<std::string> wanted = SplitList(a.topics);
  std::string error;
  auto participant = transport::Participant::Create(a.participant, &error);
  if (!participant) {
    std::fprintf(stderr, "coopnav replay: %s\n", error.c_str());
    return 1;
  }
  std::map<uint16_t, Publication> pubs;
  std::vector<std::string> topics;
  for (const auto& [id, channel] : reader.channels()) {
    if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), channel.topic) == wanted.end())
      continue;
    const auto* schema = reader.SchemaOf(channel);
    const MessageType* type = schema != nullptr ? FindMessageType(schema->name) : nullptr;
    if (type == nullptr || channel.message_encoding != "cdr") {
      std::fprintf(stderr, "coopnav replay: skipping %s (type %s, encoding %s: not one of ours)\n",
                   channel.topic.c_str(), schema != nullptr ? schema->name.c_str() : "none",
                   channel.message_encoding.c_str());
      continue;
    }
    transport::TopicKind kind = transport::TopicKind::kSensor;
    if (auto it = channel.metadata.find("coopnav_qos_kind"); it != channel.metadata.end()) {
      if (auto k = ParseTopicKind(it->second)) kind = *k;
    } else if (const DefaultTopic* d = FindDefaultTopic(channel.topic)) {
      kind = d->kind;
    }
    if (!a.qos.empty()) kind = *ParseTopicKind(a.qos);
    Publication p;
    p.publisher = type->advertise(*participant, channel.topic, kind);
    if (!p.publisher->ok()) {
      std::fprintf(stderr, "coopnav replay: %s: %s\n", channel.topic.c_str(),
                   p.publisher->error().c_str());
      return 1;
    }
    topics.push_back(channel.topic);
    pubs[id] = std::move(p);
  }
  for (const auto& t : wanted) {
    if (std::find(topics.begin(), topics.end(), t) == topics.end()) {
      std::fprintf(stderr, "coopnav replay: %s is not in %s\n", t.c_str(), a.file.c_str());
      return 2;
    }
  }
  if (pubs.empty()) {
    std::fprintf(stderr, "coopnav replay: nothing to replay\n");
    return 1;
  }
  InstallStopHandlers();
  if (a.wait_subscribers_s > 0) {
    for (auto& [id, p] : pubs) {
      if (!p.publisher->WaitForReaders(1, Duration::FromSeconds(a.wait_subscribers_s))) {
        std::fprintf(stderr,
                     "coopnav replay: no subscriber for %s after %.1f s; publishing anyway\n",
                     reader.channels().at(id).topic.c_str(), a.wait_subscribers_s);
      }
    }
    // The writer sees the match before the reader does; a reliable sample written in between is
    // only delivered after a heartbeat round, which would shift the first messages' timing.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }

  const auto& st = reader.statistics();
  recording::McapReadRange range;
  range.topics = topics;
  range.start_time = st.message_start_time + static_cast<uint64_t>(std::llround(a.start_s * 1e9));
  const double total_s =
      static_cast<double>(st.message_end_time - std::min(range.start_time, st.message_end_time)) *
      1e-9;
  bool read_ok = true;
  do {
    const auto wall_start = std::chrono::steady_clock::now();
    auto next_progress = wall_start;
    bool first = true;
    uint64_t log_start = 0;
    read_ok = reader.ReadMessages(range, [&](const recording::McapMessageView& m) {
      if (first) log_start = m.log_time, first = false;
      const double offset_s = static_cast<double>(m.log_time - log_start) * 1e-9 / a.rate;
      const auto due = wall_start + std::chrono::nanoseconds(std::llround(offset_s * 1e9));
      // Sleep in short steps so Ctrl-C stays responsive during long gaps.
      while (!StopRequested()) {
        const auto now = std::chrono::steady_clock::now();
        if (now >= due) break;
        std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(
            due - now, std::chrono::milliseconds(50)));
      }
      if (StopRequested()) return false;
      Publication& p = pubs.at(m.channel->id);
      if (p.publisher->Publish(m.data.data(), m.data.size())) {
        ++p.published;
      } else {
        ++p.failed;
      }
      const auto now = std::chrono::steady_clock::now();
      if (now >= next_progress) {
        std::fprintf(stderr, "\rreplaying %.1f / %.1f s", offset_s * a.rate, total_s);
        next_progress = now + std::chrono::seconds(1);
      }
      return true;
    });
    if (!read_ok) break;
  } while (a.loop && !StopRequested());
  std::fprintf(stderr, "\n");
  if (!read_ok) std::fprintf(stderr, "coopnav replay: %s\n", reader.error().c_str());
  // Reliable readers get everything before we leave.
  for (auto& [id, p] : pubs) p.publisher->WaitForAcknowledgments(Duration::FromSeconds(5));
  uint64_t failed = 0;
  for (const auto& [id, p] : pubs) {
    std::fprintf(stderr, "  %-28s %8llu published\n", reader.channels().at(id).topic.c_str(),
                 static_cast<unsigned long long>(p.published));
    failed += p.failed;
  }
  if (failed > 0) {
    std::fprintf(stderr, "coopnav replay: %llu messages did not decode or publish\n",
                 static_cast<unsigned long long>(failed));
  }
  return read_ok && failed == 0 ? 0 : 1;
}

RunFn SetupReplay(CLI::App* app) {
  auto a = std::make_shared<ReplayArgs>();
  app->add_option("file", a->file, "MCAP recording")->required()->check(CLI::ExistingFile);
  app->add_option("--rate", a->rate, "playback speed factor")
      ->check(CLI::Range(0.001, 1000.0))
      ->capture_default_str();
  app->add_option("--start", a->start_s, "skip this many seconds from the recording's start")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--topics", a->topics, "comma-separated topics to replay (default: all)");
  app->add_flag("--loop", a->loop, "start over at the end until Ctrl-C");
  app->add_option("--wait-subscribers", a->wait_subscribers_s,
                  "wait up to this many seconds for a subscriber on every topic before starting")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--qos", a->qos, "QoS kind for every publisher instead of the recorded one")
      ->check(CLI::IsMember({"sensor", "reliable_stream", "command", "event", "latched"}));
  AddParticipantOptions(app, &a->participant);
  return [a] { return RunReplay(*a); };
}

}  // namespace

COOPNAV_SUBCOMMAND("replay", "Republish an MCAP recording over DDS with its original timing",
                   SetupReplay);

}  // namespace coopnav::tools
