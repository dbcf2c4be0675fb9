// Fuzzes what a DDS peer controls: CDR payloads of every message type coopnav reads or writes,
// decoded by transport::DeserializeCdr (the same generated code the readers run), and then the
// decoded inputs fed in sequence to the perception bridge (odometry, tracks, scans, static map,
// external human paths) and to the navigation state machine (goals, cancels, robot poses), as
// the daemon's loop does. One input is a sequence of records [type][length][CDR payload]
// (fuzz/fuzz_input.h), so a run can build up state: odometry, then a scan placed with it.
//
// Oracle: no crash, no sanitizer report, no exception; every value that decodes can be encoded
// again and that encoding decodes (the recorder re-publishes what it read). Bytes are not
// compared: yaw <-> quaternion conversion is not bit exact.
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "common/messages.h"
#include "common/options.h"
#include "daemon/nav_state_machine.h"
#include "fuzz/fuzz_input.h"
#include "perception_bridge/perception_bridge.h"
#include "transport/typed.h"

namespace coopnav::fuzz {
namespace {

enum Tag : uint8_t {
  kOdometry,
  kScan,
  kTracks,
  kGoal,
  kCancel,
  kMap,
  kPath,
  kTwist,
  kTwistStamped,
  kPlan,
  kStatus,
  kTagCount
};

const perception::PerceptionOptions& Options() {
  // The shipped defaults: the configuration a deployed daemon runs with.
  static const perception::PerceptionOptions options = [] {
    OptionsReader root = OptionsReader::FromFile(COOPNAV_SOURCE_DIR "/config/coopnavd.yaml");
    root.SkipAllExcept("perception");
    OptionsReader section = root.Child("perception");
    perception::PerceptionOptions o = perception::ReadPerceptionOptions(section);
    root.Finish();
    return o;
  }();
  return options;
}

// Decodes; if it decodes, checks that it encodes again into something that decodes.
template <typename Msg>
bool Decode(std::span<const uint8_t> payload, Msg* msg) {
  if (!transport::DeserializeCdr(payload.data(), payload.size(), msg)) return false;
  std::vector<uint8_t> encoded;
  if (!transport::SerializeCdr(*msg, &encoded)) std::abort();
  Msg again;
  if (!transport::DeserializeCdr(encoded.data(), encoded.size(), &again)) std::abort();
  return true;
}

}  // namespace
}  // namespace coopnav::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace coopnav;
  using namespace coopnav::fuzz;
  perception::PerceptionBridge bridge(Options());
  daemon::NavStateMachine nav(daemon::NavStateOptions{});
  RecordReader records(data, size);
  uint8_t tag = 0;
  std::span<const uint8_t> payload;
  Time now;
  Pose2D robot;
  while (records.Next(&tag, &payload)) {
    switch (tag % kTagCount) {
      case kOdometry: {
        OdometryMsg m;
        if (!Decode(payload, &m)) break;
        bridge.OnOdometry(m);
        now = m.header.stamp;
        if (const auto pose = bridge.odometry().Newest()) {
          robot = *pose;
          nav.OnRobotPose(robot, now);
        }
        break;
      }
      case kScan: {
        LaserScanMsg m;
        if (Decode(payload, &m)) bridge.OnScan(m);
        break;
      }
      case kTracks: {
        TrackedHumansMsg m;
        if (Decode(payload, &m)) bridge.OnTrackedHumans(m);
        break;
      }
      case kGoal: {
        PoseStampedMsg m;
        // As Navigator::OnGoal: a goal with a non-finite pose is ignored.
        if (Decode(payload, &m) && IsFinite(m.pose)) nav.OnGoal(m.pose, now);
        break;
      }
      case kCancel: {
        PoseStampedMsg m;
        if (Decode(payload, &m)) nav.OnCancel();
        break;
      }
      case kMap: {
        OccupancyGridMsg m;
        if (Decode(payload, &m)) bridge.OnStaticMap(m);
        break;
      }
      case kPath: {
        PathMsg m;
        if (Decode(payload, &m)) bridge.OnExternalPath(1, m, m.header.stamp);
        break;
      }
      case kTwist: {
        TwistMsg m;
        Decode(payload, &m);
        break;
      }
      case kTwistStamped: {
        TwistStampedMsg m;
        Decode(payload, &m);
        break;
      }
      case kPlan: {
        CooperativePlanMsg m;
        Decode(payload, &m);
        break;
      }
      case kStatus: {
        PlannerStatusMsg m;
        Decode(payload, &m);
        break;
      }
      default:
        break;
    }
  }
  bridge.Expire(now);
  std::vector<perception::HumanPrediction> predictions;
  bridge.Predict(now, robot, predictions);
  return 0;
}
