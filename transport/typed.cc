#include "transport/typed.h"

#include <atomic>
#include <cstring>
#include <condition_variable>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <thread>

#include "coopnav_msgs/msg/CooperativePlanPubSubTypes.h"
#include "coopnav_msgs/msg/PlannerStatusPubSubTypes.h"
#include "coopnav_msgs/msg/TrackedHumansPubSubTypes.h"
#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "geometry_msgs/msg/TwistStampedPubSubTypes.h"
#include "nav_msgs/msg/OccupancyGridPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "nav_msgs/msg/PathPubSubTypes.h"
#include "sensor_msgs/msg/LaserScanPubSubTypes.h"
#include "transport/convert.h"
#include "transport/participant_core.h"

namespace coopnav::transport {

namespace dds = eprosima::fastdds::dds;

namespace {

// Which generated type carries each of our value types.
template <typename Msg>
struct IdlOf;
#define COOPNAV_IDL_OF(Msg, Idl)            \
  template <>                               \
  struct IdlOf<Msg> {                       \
    using Type = Idl;                       \
    using PubSub = Idl##PubSubType;         \
  }
COOPNAV_IDL_OF(TrackedHumansMsg, coopnav_msgs::msg::TrackedHumans);
COOPNAV_IDL_OF(LaserScanMsg, sensor_msgs::msg::LaserScan);
COOPNAV_IDL_OF(OdometryMsg, nav_msgs::msg::Odometry);
COOPNAV_IDL_OF(PoseStampedMsg, geometry_msgs::msg::PoseStamped);
COOPNAV_IDL_OF(PathMsg, nav_msgs::msg::Path);
COOPNAV_IDL_OF(TwistMsg, geometry_msgs::msg::Twist);
COOPNAV_IDL_OF(TwistStampedMsg, geometry_msgs::msg::TwistStamped);
COOPNAV_IDL_OF(OccupancyGridMsg, nav_msgs::msg::OccupancyGrid);
COOPNAV_IDL_OF(CooperativePlanMsg, coopnav_msgs::msg::CooperativePlan);
COOPNAV_IDL_OF(PlannerStatusMsg, coopnav_msgs::msg::PlannerStatus);
#undef COOPNAV_IDL_OF

struct KindQos {
  dds::ReliabilityQosPolicyKind reliability;
  dds::DurabilityQosPolicyKind durability;
  int32_t depth;
};

KindQos QosOf(TopicKind kind) {
  switch (kind) {
    case TopicKind::kSensor:
      return {dds::BEST_EFFORT_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 5};
    case TopicKind::kReliableStream:
      return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 100};
    case TopicKind::kCommand:
      return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 1};
    case TopicKind::kEvent:
      return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 10};
    case TopicKind::kLatched:
      return {dds::RELIABLE_RELIABILITY_QOS, dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1};
  }
  return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 1};
}

template <typename Qos>
void ApplyKind(TopicKind kind, Qos* qos) {
  const KindQos k = QosOf(kind);
  qos->reliability().kind = k.reliability;
  qos->durability().kind = k.durability;
  qos->history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos->history().depth = k.depth;
  // Unbounded sequences (scans, tracks, maps): keep the reallocating mode, since the
  // preallocated mode silently drops samples larger than its initial guess.
  qos->endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
}

template <typename Pred>
bool PollUntil(Duration timeout, Pred pred) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::nanoseconds(timeout.ns);
  while (!pred()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

const SteadyClock kSteadyClock;

}  // namespace

template <typename Msg>
std::string RegisteredTypeName() {
  typename IdlOf<Msg>::PubSub pubsub;
  return pubsub.getName();
}

template <typename Msg>
bool SerializeCdr(const Msg& msg, std::vector<uint8_t>* out) {
  typename IdlOf<Msg>::Type idl;
  ToIdl(msg, &idl);
  typename IdlOf<Msg>::PubSub pubsub;
  const uint32_t size = pubsub.getSerializedSizeProvider(&idl)();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(size);
  if (!pubsub.serialize(&idl, &payload)) return false;
  out->assign(payload.data, payload.data + payload.length);
  return true;
}

template <typename Msg>
bool DeserializeCdr(const uint8_t* data, size_t size, Msg* out) {
  // Below the 4-byte encapsulation header there is nothing to decode; above 2^31 the payload
  // length field overflows.
  if (size < 4 || size > (1u << 31)) return false;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<uint32_t>(size);
  typename IdlOf<Msg>::Type idl;
  typename IdlOf<Msg>::PubSub pubsub;
  try {
    if (!pubsub.deserialize(&payload, &idl)) return false;
  } catch (...) {
    return false;
  }
  FromIdl(idl, out);
  return true;
}

// ---------------------------------------------------------------------------------------------
// Writer

template <typename Msg>
struct Writer<Msg>::Impl {
  std::shared_ptr<internal::ParticipantCore> core;
  dds::Topic* topic = nullptr;
  dds::DataWriter* writer = nullptr;
  typename IdlOf<Msg>::Type sample;  // reused for every write
  std::string error;
};

template <typename Msg>
Writer<Msg>::Writer(const Participant& participant, const std::string& topic, TopicKind kind)
    : impl_(std::make_unique<Impl>()) {
  impl_->core = participant.core();
  impl_->topic = impl_->core->AcquireTopic(
      topic, dds::TypeSupport(new typename IdlOf<Msg>::PubSub()), &impl_->error);
  if (impl_->topic == nullptr) return;
  dds::DataWriterQos qos = impl_->core->publisher()->get_default_datawriter_qos();
  ApplyKind(kind, &qos);
  impl_->writer = impl_->core->publisher()->create_datawriter(impl_->topic, qos);
  if (impl_->writer == nullptr) impl_->error = "cannot create DDS writer on " + topic;
}

template <typename Msg>
Writer<Msg>::~Writer() {
  if (impl_->writer != nullptr) impl_->core->publisher()->delete_datawriter(impl_->writer);
  if (impl_->topic != nullptr) impl_->core->ReleaseTopic(impl_->topic);
}

template <typename Msg>
bool Writer<Msg>::ok() const {
  return impl_->writer != nullptr;
}

template <typename Msg>
const std::string& Writer<Msg>::error() const {
  return impl_->error;
}

template <typename Msg>
bool Writer<Msg>::Write(const Msg& msg) {
  if (impl_->writer == nullptr) return false;
  ToIdl(msg, &impl_->sample);
  return impl_->writer->write(&impl_->sample);
}

template <typename Msg>
int Writer<Msg>::matched_readers() const {
  if (impl_->writer == nullptr) return 0;
  dds::PublicationMatchedStatus status;
  impl_->writer->get_publication_matched_status(status);
  return status.current_count;
}

template <typename Msg>
bool Writer<Msg>::WaitForReaders(int count, Duration timeout) const {
  return PollUntil(timeout, [&] { return matched_readers() >= count; });
}

template <typename Msg>
bool Writer<Msg>::WaitForAcknowledgments(Duration timeout) const {
  if (impl_->writer == nullptr) return false;
  eprosima::fastrtps::Duration_t t(static_cast<int32_t>(timeout.ns / 1'000'000'000),
                                   static_cast<uint32_t>(timeout.ns % 1'000'000'000));
  return impl_->writer->wait_for_acknowledgments(t) == ReturnCode_t::RETCODE_OK;
}

// ---------------------------------------------------------------------------------------------
// Reader

template <typename Msg>
struct Reader<Msg>::Impl {
  explicit Impl(size_t capacity) : queue(capacity) {}

  std::shared_ptr<internal::ParticipantCore> core;
  dds::Topic* topic = nullptr;
  dds::DataReader* reader = nullptr;
  ReaderOptions options;
  std::string error;

  LatestValueMailbox<Received<Msg>> latest;
  BoundedQueue<Received<Msg>> queue;

  dds::GuardCondition stop;
  dds::WaitSet waitset;
  std::thread thread;

  std::atomic<uint64_t> received{0};
  mutable std::mutex count_mutex;
  mutable std::condition_variable count_cv;

  // Reused between samples by the reader thread only.
  typename IdlOf<Msg>::Type sample;
  Received<Msg> converted;

  void Run() {
    dds::ConditionSeq active;
    while (true) {
      active.clear();
      waitset.wait(active, eprosima::fastrtps::c_TimeInfinite);
      if (stop.get_trigger_value()) return;
      Drain();
    }
  }

  void Drain() {
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;  // disposal / unregistration notices
      FromIdl(sample, &converted.msg);
      converted.arrival = options.clock->Now();
      if (options.delivery == Delivery::kLatest) {
        latest.Put(converted);
      } else {
        queue.Push(converted);
      }
      {
        std::lock_guard<std::mutex> lock(count_mutex);
        received.fetch_add(1, std::memory_order_release);
      }
      count_cv.notify_all();
    }
  }
};

template <typename Msg>
Reader<Msg>::Reader(const Participant& participant, const std::string& topic,
                    const ReaderOptions& options)
    : impl_(std::make_unique<Impl>(options.queue_capacity)) {
  impl_->options = options;
  if (impl_->options.clock == nullptr) impl_->options.clock = &kSteadyClock;
  impl_->core = participant.core();
  impl_->topic = impl_->core->AcquireTopic(
      topic, dds::TypeSupport(new typename IdlOf<Msg>::PubSub()), &impl_->error);
  if (impl_->topic == nullptr) return;
  dds::DataReaderQos qos = impl_->core->subscriber()->get_default_datareader_qos();
  ApplyKind(options.kind, &qos);
  impl_->reader = impl_->core->subscriber()->create_datareader(impl_->topic, qos);
  if (impl_->reader == nullptr) {
    impl_->error = "cannot create DDS reader on " + topic;
    return;
  }
  dds::StatusCondition& condition = impl_->reader->get_statuscondition();
  condition.set_enabled_statuses(dds::StatusMask::data_available());
  impl_->waitset.attach_condition(condition);
  impl_->waitset.attach_condition(impl_->stop);
  impl_->thread = std::thread([impl = impl_.get()] { impl->Run(); });
}

template <typename Msg>
Reader<Msg>::~Reader() {
  if (impl_->thread.joinable()) {
    impl_->stop.set_trigger_value(true);
    impl_->thread.join();
  }
  if (impl_->reader != nullptr) {
    impl_->waitset.detach_condition(impl_->reader->get_statuscondition());
    impl_->waitset.detach_condition(impl_->stop);
    impl_->core->subscriber()->delete_datareader(impl_->reader);
  }
  if (impl_->topic != nullptr) impl_->core->ReleaseTopic(impl_->topic);
}

template <typename Msg>
bool Reader<Msg>::ok() const {
  return impl_->reader != nullptr;
}

template <typename Msg>
const std::string& Reader<Msg>::error() const {
  return impl_->error;
}

template <typename Msg>
const LatestValueMailbox<Received<Msg>>& Reader<Msg>::latest() const {
  return impl_->latest;
}

template <typename Msg>
BoundedQueue<Received<Msg>>& Reader<Msg>::queue() {
  return impl_->queue;
}

template <typename Msg>
uint64_t Reader<Msg>::received_count() const {
  return impl_->received.load(std::memory_order_acquire);
}

template <typename Msg>
int Reader<Msg>::matched_writers() const {
  if (impl_->reader == nullptr) return 0;
  dds::SubscriptionMatchedStatus status;
  impl_->reader->get_subscription_matched_status(status);
  return status.current_count;
}

template <typename Msg>
bool Reader<Msg>::WaitForSamples(uint64_t after, Duration timeout) const {
  std::unique_lock<std::mutex> lock(impl_->count_mutex);
  return impl_->count_cv.wait_for(lock, std::chrono::nanoseconds(timeout.ns), [&] {
    return impl_->received.load(std::memory_order_acquire) > after;
  });
}

template <typename Msg>
bool Reader<Msg>::WaitForWriters(int count, Duration timeout) const {
  return PollUntil(timeout, [&] { return matched_writers() >= count; });
}

#define COOPNAV_INSTANTIATE(Msg)                   \
  template std::string RegisteredTypeName<Msg>(); \
  template bool SerializeCdr<Msg>(const Msg&, std::vector<uint8_t>*); \
  template bool DeserializeCdr<Msg>(const uint8_t*, size_t, Msg*); \
  template class Writer<Msg>;                      \
  template class Reader<Msg>
COOPNAV_INSTANTIATE(TrackedHumansMsg);
COOPNAV_INSTANTIATE(LaserScanMsg);
COOPNAV_INSTANTIATE(OdometryMsg);
COOPNAV_INSTANTIATE(PoseStampedMsg);
COOPNAV_INSTANTIATE(PathMsg);
COOPNAV_INSTANTIATE(TwistMsg);
COOPNAV_INSTANTIATE(TwistStampedMsg);
COOPNAV_INSTANTIATE(OccupancyGridMsg);
COOPNAV_INSTANTIATE(CooperativePlanMsg);
COOPNAV_INSTANTIATE(PlannerStatusMsg);
#undef COOPNAV_INSTANTIATE

}  // namespace coopnav::transport
