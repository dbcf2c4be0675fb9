// coopnav record: subscribes to DDS topics and writes what arrives to an MCAP file (ROS 2
// profile). SIGINT/SIGTERM or --duration end the recording; the file is always finalised.
#include <chrono>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "recording/mcap_writer.h"
#include "tools/coopnav/common_options.h"
#include "tools/coopnav/mcap_topics.h"
#include "tools/coopnav/message_types.h"
#include "tools/coopnav/subcommand.h"
#include "transport/topic_discovery.h"

namespace coopnav::tools {
namespace {

struct RecordArgs {
  std::vector<std::string> topics;
  bool all = false;
  std::string out;
  double duration_s = 0.0;
  std::string compression = "zstd";
  std::string qos;  // override of every topic's QoS kind
  transport::ParticipantOptions participant;
};

struct Subscription {
  std::string topic;
  const MessageType* type;
  transport::TopicKind kind;
  std::unique_ptr<TopicTap> tap;
  uint16_t channel = 0;
  uint32_t sequence = 0;
  uint64_t written = 0;
};

// "topic=pkg/msg/Type" (or the DDS type name), or a default topic's name. Any other bare name
// sets *needs_discovery: its type is learnt from the first publisher seen.
bool ResolveTopic(const std::string& entry, const std::string& qos_override, Subscription* out,
                  bool* needs_discovery, std::string* error) {
  const size_t eq = entry.find('=');
  out->topic = entry.substr(0, eq);
  const DefaultTopic* d = FindDefaultTopic(out->topic);
  std::string type_name;
  *needs_discovery = false;
  if (eq != std::string::npos) {
    type_name = entry.substr(eq + 1);
  } else if (d != nullptr) {
    type_name = d->ros2_type;
  } else {
    *needs_discovery = true;
    return true;
  }
  out->type = FindMessageType(type_name);
  if (out->type == nullptr) {
    *error = "unknown message type " + type_name + " for " + out->topic;
    return false;
  }
  out->kind = d != nullptr && d->ros2_type == out->type->ros2_name ? d->kind
                                                                   : transport::TopicKind::kSensor;
  if (!qos_override.empty()) out->kind = *ParseTopicKind(qos_override);
  return true;
}

int RunRecord(const RecordArgs& a) {
  const std::vector<std::string> entries = SplitList(a.topics);
  if (entries.empty() && !a.all) {
    std::fprintf(stderr, "coopnav record: nothing to record: give --topics or --all\n");
    return 2;
  }
  std::vector<Subscription> initial;
  std::set<std::string> awaited;  // bare topic names whose type discovery will tell
  for (const auto& e : entries) {
    Subscription s;
    bool needs_discovery = false;
    std::string error;
    if (!ResolveTopic(e, a.qos, &s, &needs_discovery, &error)) {
      std::fprintf(stderr, "coopnav record: %s\n", error.c_str());
      return 2;
    }
    if (needs_discovery) {
      awaited.insert(s.topic);
    } else {
      initial.push_back(std::move(s));
    }
  }

  std::string error;
  auto participant = transport::Participant::Create(a.participant, &error);
  if (!participant) {
    std::fprintf(stderr, "coopnav record: %s\n", error.c_str());
    return 1;
  }
  std::unique_ptr<transport::TopicDiscovery> discovery;
  if (a.all || !awaited.empty()) {
    discovery = transport::TopicDiscovery::Create(a.participant, &error);
    if (!discovery) {
      std::fprintf(stderr, "coopnav record: %s\n", error.c_str());
      return 1;
    }
  }
  recording::McapWriter writer;
  recording::McapWriterOptions wo;
  wo.compression = *recording::ParseCompression(a.compression);
  if (!writer.Open(a.out, wo)) {
    std::fprintf(stderr, "coopnav record: %s\n", writer.error().c_str());
    return 1;
  }
  Ros2ChannelTable channels(&writer);
  // Log times are UNIX-epoch arrival times, like rosbag2's.
  static const SystemClock system_clock;
  std::vector<Subscription> subs;
  std::set<std::string> subscribed, skipped;
  auto add = [&](Subscription s) -> bool {
    if (!subscribed.insert(s.topic).second) return true;
    s.channel = channels.Channel(s.topic, s.type->ros2_name, s.kind, &error);
    if (s.channel == 0) {
      std::fprintf(stderr, "coopnav record: %s\n", error.c_str());
      return false;
    }
    s.tap = s.type->subscribe(*participant, s.topic, s.kind, &system_clock);
    if (!s.tap->ok()) {
      std::fprintf(stderr, "coopnav record: %s: %s\n", s.topic.c_str(), s.tap->error().c_str());
      return false;
    }
    std::fprintf(stderr, "\rrecording %s (%s, %s QoS)          \n", s.topic.c_str(),
                 s.type->ros2_name.c_str(), std::string(transport::ToString(s.kind)).c_str());
    subs.push_back(std::move(s));
    return true;
  };
  for (auto& s : initial) {
    if (!add(std::move(s))) return 1;
  }
  // Subscribes to newly discovered topics that --all or a bare --topics name asks for.
  auto discover = [&]() -> bool {
    if (!discovery) return true;
    for (const auto& d : discovery->TakeNew()) {
      if (subscribed.contains(d.topic) || (!a.all && !awaited.contains(d.topic))) continue;
      Subscription s;
      s.topic = d.topic;
      s.type = FindMessageType(d.dds_type);
      if (s.type == nullptr) {
        if (skipped.insert(d.topic).second) {
          std::fprintf(stderr, "\nnot recording %s: type %s is not one of coopnav's\n",
                       d.topic.c_str(), d.dds_type.c_str());
        }
        continue;
      }
      s.kind = a.qos.empty() ? d.kind : *ParseTopicKind(a.qos);
      if (!add(std::move(s))) return false;
    }
    return true;
  };
  InstallStopHandlers();

  const auto start = std::chrono::steady_clock::now();
  auto next_progress = start;
  std::vector<CdrSample> batch;
  bool failed = false;
  auto drain = [&] {
    for (auto& s : subs) {
      batch.clear();
      s.tap->Drain(&batch);
      for (const auto& sample : batch) {
        const auto t = static_cast<uint64_t>(sample.arrival.ns);
        // No DDS source timestamp reaches us, so publish_time = log_time as the spec asks.
        if (!writer.WriteMessage(s.channel, s.sequence++, t, t, sample.cdr.data(),
                                 sample.cdr.size())) {
          std::fprintf(stderr, "\ncoopnav record: %s\n", writer.error().c_str());
          failed = true;
          return;
        }
        ++s.written;
      }
    }
  };
  while (!StopRequested() && !failed) {
    if (!discover()) {
      failed = true;
      break;
    }
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    if (a.duration_s > 0 && elapsed >= a.duration_s) break;
    drain();
    if (now >= next_progress) {
      std::fprintf(stderr, "\r%.1f s: %llu messages, %s   ", elapsed,
                   static_cast<unsigned long long>(writer.message_count()),
                   HumanBytes(static_cast<double>(writer.bytes_written())).c_str());
      next_progress = now + std::chrono::seconds(1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // Stop the readers first so nothing arrives after the last drain.
  if (!failed) drain();
  uint64_t dropped = 0;
  for (auto& s : subs) dropped += s.tap->dropped();
  for (auto& s : subs) s.tap.reset();
  const bool closed = writer.Close();
  std::fprintf(stderr, "\n");
  for (const auto& s : subs) {
    std::fprintf(stderr, "  %-28s %8llu messages\n", s.topic.c_str(),
                 static_cast<unsigned long long>(s.written));
  }
  if (dropped > 0) {
    std::fprintf(stderr, "coopnav record: %llu samples dropped by full hand-over queues\n",
                 static_cast<unsigned long long>(dropped));
  }
  if (!closed) {
    std::fprintf(stderr, "coopnav record: %s\n", writer.error().c_str());
    return 1;
  }
  std::fprintf(stderr, "wrote %s: %llu messages, %s\n", a.out.c_str(),
               static_cast<unsigned long long>(writer.message_count()),
               HumanBytes(static_cast<double>(writer.bytes_written())).c_str());
  return failed ? 1 : 0;
}

RunFn SetupRecord(CLI::App* app) {
  auto a = std::make_shared<RecordArgs>();
  auto* topics = app->add_option("--topics", a->topics,
                                 "comma-separated topics: topic=pkg/msg/Type, a default topic "
                                 "name (rt/scan), or any name whose type is learnt from its "
                                 "publisher");
  auto* all = app->add_flag("--all", a->all,
                            "every topic of a coopnav type that is published, discovered while "
                            "recording (QoS chosen to match each publisher)");
  topics->excludes(all);
  app->add_option("--out", a->out, "MCAP file to write")->required();
  app->add_option("--duration", a->duration_s, "stop after this many seconds (0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--compression", a->compression, "chunk compression")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}))
      ->capture_default_str();
  app->add_option("--qos", a->qos,
                  "QoS kind for every reader instead of each topic's own (reliable_stream: "
                  "loss-free, matches only reliable publishers)")
      ->check(CLI::IsMember({"sensor", "reliable_stream", "command", "event", "latched"}));
  AddParticipantOptions(app, &a->participant);
  return [a] { return RunRecord(*a); };
}

}  // namespace

COOPNAV_SUBCOMMAND("record", "Record DDS topics to an MCAP file (Ctrl-C to stop)", SetupRecord);

}  // namespace coopnav::tools
