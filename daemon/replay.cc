#include "daemon/replay.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <thread>
#include <vector>

#include "daemon/navigator.h"
#include "recording/mcap_reader.h"
#include "recording/mcap_writer.h"
#include "recording/ros2_schemas.h"
#include "transport/qos.h"
#include "transport/typed.h"

namespace coopnav::daemon {
namespace {

enum class Input { kOdom, kScan, kTracks, kHumanPaths, kMap, kGoal, kCancel };

template <typename Msg>
struct Timed {
  Msg msg;
  Time arrival;
};

// What the daemon's mailboxes would hold at a tick: the newest map and odometry, every queued
// scan, track message, cancel and goal.
struct Pending {
  std::optional<OccupancyGridMsg> map;
  std::optional<Timed<OdometryMsg>> odom;
  std::vector<Timed<LaserScanMsg>> scans;
  std::vector<Timed<TrackedHumansMsg>> tracks;
  std::vector<Timed<CooperativePlanMsg>> human_paths;
  int cancels = 0;
  std::vector<PoseStampedMsg> goals;
};

class OutputFile {
 public:
  bool Open(const std::string& path, std::string* error) {
    recording::McapWriterOptions o;
    o.library = "coopnavd --replay";
    if (!writer_.Open(path, o)) {
      *error = writer_.error();
      return false;
    }
    return true;
  }

  template <typename Msg>
  uint16_t AddChannel(const std::string& topic, transport::TopicKind kind, std::string* error) {
    const std::string type =
        recording::Ros2TypeFromDdsTypeName(transport::RegisteredTypeName<Msg>());
    std::string text;
    if (!recording::Ros2MsgDefinition(type, &text, error)) return 0;
    const uint16_t schema = writer_.AddSchema(type, recording::kRos2MsgSchemaEncoding, text);
    const uint16_t channel =
        schema == 0
            ? 0
            : writer_.AddChannel(schema, topic, recording::kCdrMessageEncoding,
                                 {{"coopnav_qos_kind", std::string(transport::ToString(kind))}});
    if (channel == 0) *error = writer_.error();
    sequences_[channel] = 0;
    return channel;
  }

  template <typename Msg>
  bool Write(uint16_t channel, const Msg& msg, Time stamp, std::string* error) {
    if (!transport::SerializeCdr(msg, &buffer_)) {
      *error = "cannot serialise an output message";
      return false;
    }
    const auto t = static_cast<uint64_t>(stamp.ns);
    if (!writer_.WriteMessage(channel, sequences_[channel]++, t, t, buffer_.data(),
                              buffer_.size())) {
      *error = writer_.error();
      return false;
    }
    ++written_;
    return true;
  }

  bool Close(std::string* error) {
    if (!writer_.Close()) {
      *error = writer_.error();
      return false;
    }
    return true;
  }
  uint64_t written() const { return written_; }

 private:
  recording::McapWriter writer_;
  std::map<uint16_t, uint32_t> sequences_;
  std::vector<uint8_t> buffer_;
  uint64_t written_ = 0;
};

}  // namespace

global::GlobalPlannerOptions DeterministicOptions(global::GlobalPlannerOptions o) {
  if (o.planner.max_evaluations == 0) o.planner.max_evaluations = 40000;
  return global::Deterministic(o);
}

bool RunReplay(const NavigatorOptions& options_in, const ReplayOptions& replay,
               const std::atomic<bool>* stop, ReplaySummary* summary, std::string* error) {
  *summary = ReplaySummary{};
  recording::McapReader reader;
  if (!reader.Open(replay.input_path)) {
    *error = replay.input_path + ": " + reader.error();
    return false;
  }
  const TopicNames& topics = options_in.daemon.topics;
  std::map<uint16_t, Input> inputs;
  const std::vector<std::pair<const std::string*, Input>> wanted = {
      {&topics.odom, Input::kOdom},
      {&topics.scan, Input::kScan},
      {&topics.human_tracks, Input::kTracks},
      {&topics.human_paths, Input::kHumanPaths},
      {&topics.map, Input::kMap},
      {&topics.goal_pose, Input::kGoal},
      {&topics.cancel, Input::kCancel}};
  for (const auto& [id, channel] : reader.channels()) {
    for (const auto& [name, kind] : wanted) {
      if (channel.topic == *name && channel.message_encoding == recording::kCdrMessageEncoding) {
        inputs[id] = kind;
      }
    }
  }
  if (inputs.empty()) {
    *error = replay.input_path + ": no input topic (" + topics.odom + ", " + topics.scan + ", " +
             topics.human_tracks + ", " + topics.map + ", " + topics.goal_pose + ", " +
             topics.cancel + ") in the recording";
    return false;
  }

  NavigatorOptions options = options_in;
  options.global_planner = DeterministicOptions(options.global_planner);
  const uint64_t first_ns = reader.statistics().message_start_time;
  const uint64_t last_ns = reader.statistics().message_end_time;
  ManualClock clock(Time{static_cast<int64_t>(first_ns)});
  Navigator nav(options, &clock, /*worker_threaded=*/false);

  OutputFile out;
  uint16_t ch_cmd = 0, ch_status = 0, ch_local = 0, ch_global = 0;
  const bool writing = !replay.output_path.empty();
  if (writing) {
    if (!out.Open(replay.output_path, error)) return false;
    ch_cmd =
        topics.cmd_vel_stamped
            ? out.AddChannel<TwistStampedMsg>(topics.cmd_vel, transport::TopicKind::kCommand, error)
            : out.AddChannel<TwistMsg>(topics.cmd_vel, transport::TopicKind::kCommand, error);
    ch_status =
        out.AddChannel<PlannerStatusMsg>(topics.status, transport::TopicKind::kLatched, error);
    ch_local =
        out.AddChannel<CooperativePlanMsg>(topics.local_plan, transport::TopicKind::kEvent, error);
    ch_global = out.AddChannel<PathMsg>(topics.global_plan, transport::TopicKind::kEvent, error);
    if (ch_cmd == 0 || ch_status == 0 || ch_local == 0 || ch_global == 0) return false;
  }

  const Duration period = Duration::FromSeconds(1.0 / options.daemon.loop.rate_hz);
  Time next_tick{static_cast<int64_t>(first_ns)};
  const auto wall_start = std::chrono::steady_clock::now();
  Pending pending;
  bool ok = true;

  auto tick = [&](Time now) {
    if (!replay.rate_free) {
      std::this_thread::sleep_until(
          wall_start + std::chrono::nanoseconds((now.ns - static_cast<int64_t>(first_ns))));
    }
    clock.Set(now);
    // The daemon's order: map, odometry, scans, tracks, human paths, cancels, goals.
    if (pending.map) nav.OnMap(*pending.map);
    if (pending.odom) nav.OnOdometry(pending.odom->msg, pending.odom->arrival);
    for (const auto& s : pending.scans) nav.OnScan(s.msg, s.arrival);
    for (const auto& t : pending.tracks) nav.OnTrackedHumans(t.msg, t.arrival);
    for (const auto& h : pending.human_paths) nav.OnHumanPaths(h.msg, h.arrival);
    for (int k = 0; k < pending.cancels; ++k) nav.OnCancel();
    for (const auto& g : pending.goals) nav.OnGoal(g);
    pending.map.reset();
    pending.odom.reset();
    pending.scans.clear();
    pending.tracks.clear();
    pending.human_paths.clear();
    pending.cancels = 0;
    pending.goals.clear();

    const TickOutput& o = nav.Tick(now);
    ++summary->ticks;
    if (!writing) return;
    ok = ok &&
         (topics.cmd_vel_stamped
              ? out.Write(ch_cmd, TwistStampedMsg{Header{now, "base_link"}, o.command}, now, error)
              : out.Write(ch_cmd, TwistMsg{o.command}, now, error));
    if (o.publish_local_plan) ok = ok && out.Write(ch_local, o.local_plan, now, error);
    if (o.publish_global_plan) ok = ok && out.Write(ch_global, o.global_plan, now, error);
    if (o.publish_status) ok = ok && out.Write(ch_status, o.status, now, error);
  };

  auto stopped = [&] { return stop != nullptr && stop->load(std::memory_order_acquire); };
  const bool read_ok = reader.ReadMessages([&](const recording::McapMessageView& m) {
    const auto it = inputs.find(m.channel->id);
    if (it == inputs.end()) {
      ++summary->skipped_messages;
      return true;
    }
    const Time at{static_cast<int64_t>(m.log_time)};
    while (next_tick < at && ok && !stopped()) {
      tick(next_tick);
      next_tick = next_tick + period;
    }
    if (!ok || stopped()) return false;
    const uint8_t* d = m.data.data();
    const size_t n = m.data.size();
    bool decoded = false;
    switch (it->second) {
      case Input::kOdom: {
        Timed<OdometryMsg> v{{}, at};
        decoded = transport::DeserializeCdr(d, n, &v.msg);
        if (decoded) pending.odom = std::move(v);
        break;
      }
      case Input::kScan: {
        Timed<LaserScanMsg> v{{}, at};
        decoded = transport::DeserializeCdr(d, n, &v.msg);
        if (decoded) pending.scans.push_back(std::move(v));
        break;
      }
      case Input::kTracks: {
        Timed<TrackedHumansMsg> v{{}, at};
        decoded = transport::DeserializeCdr(d, n, &v.msg);
        if (decoded) pending.tracks.push_back(std::move(v));
        break;
      }
      case Input::kHumanPaths: {
        Timed<CooperativePlanMsg> v{{}, at};
        decoded = transport::DeserializeCdr(d, n, &v.msg);
        if (decoded) pending.human_paths.push_back(std::move(v));
        break;
      }
      case Input::kMap: {
        OccupancyGridMsg v;
        decoded = transport::DeserializeCdr(d, n, &v);
        if (decoded) pending.map = std::move(v);
        break;
      }
      case Input::kGoal: {
        PoseStampedMsg v;
        decoded = transport::DeserializeCdr(d, n, &v);
        if (decoded) pending.goals.push_back(v);
        break;
      }
      case Input::kCancel: {
        PoseStampedMsg v;
        decoded = transport::DeserializeCdr(d, n, &v);
        if (decoded) ++pending.cancels;
        break;
      }
    }
    ++(decoded ? summary->input_messages : summary->skipped_messages);
    return true;
  });
  if (!read_ok) {
    *error = replay.input_path + ": " + reader.error();
    ok = false;
  }
  // The ticks up to and including the last message's time.
  while (ok && !stopped() && next_tick.ns <= static_cast<int64_t>(last_ns)) {
    tick(next_tick);
    next_tick = next_tick + period;
  }
  summary->duration_s = static_cast<double>(last_ns - first_ns) * 1e-9;
  summary->output_messages = out.written();
  if (writing) {
    std::string close_error;
    if (!out.Close(&close_error) && ok) {
      *error = close_error;
      ok = false;
    }
  }
  return ok;
}

}  // namespace coopnav::daemon
