#include "tools/coopnav/message_types.h"

#include "common/messages.h"
#include "transport/topics.h"
#include "transport/typed.h"

namespace coopnav::tools {
namespace {

template <typename Msg>
class TypedTap final : public TopicTap {
 public:
  TypedTap(const transport::Participant& p, const std::string& topic, transport::TopicKind kind,
           const Clock* clock)
      : reader_(p, topic, Options(kind, clock)) {}
  bool ok() const override { return reader_.ok(); }
  const std::string& error() const override { return reader_.error(); }
  void Drain(std::vector<CdrSample>* out) override {
    while (auto r = reader_.queue().TryPop()) {
      CdrSample s;
      s.arrival = r->arrival;
      if (transport::SerializeCdr(r->msg, &s.cdr)) out->push_back(std::move(s));
    }
  }
  uint64_t dropped() const override { return reader_.queue().dropped(); }
  int matched_writers() const override { return reader_.matched_writers(); }

 private:
  static transport::ReaderOptions Options(transport::TopicKind kind, const Clock* clock) {
    transport::ReaderOptions o;
    o.kind = kind;
    o.delivery = transport::Delivery::kQueue;
    o.queue_capacity = 4096;  // the recorder drains every few ms; this is seconds of scans
    o.clock = clock;
    return o;
  }
  mutable transport::Reader<Msg> reader_;  // queue() is non-const; reading a counter is
};

template <typename Msg>
class TypedPublisher final : public TopicPublisher {
 public:
  TypedPublisher(const transport::Participant& p, const std::string& topic,
                 transport::TopicKind kind)
      : writer_(p, topic, kind) {}
  bool ok() const override { return writer_.ok(); }
  const std::string& error() const override { return writer_.error(); }
  bool Publish(const uint8_t* cdr, size_t size) override {
    return transport::DeserializeCdr(cdr, size, &msg_) && writer_.Write(msg_);
  }
  bool WaitForReaders(int count, Duration timeout) const override {
    return writer_.WaitForReaders(count, timeout);
  }
  bool WaitForAcknowledgments(Duration timeout) const override {
    return writer_.WaitForAcknowledgments(timeout);
  }

 private:
  transport::Writer<Msg> writer_;
  Msg msg_;  // reused
};

template <typename Msg>
std::unique_ptr<TopicTap> Subscribe(const transport::Participant& p, const std::string& topic,
                                    transport::TopicKind kind, const Clock* clock) {
  return std::make_unique<TypedTap<Msg>>(p, topic, kind, clock);
}

template <typename Msg>
std::unique_ptr<TopicPublisher> Advertise(const transport::Participant& p, const std::string& topic,
                                          transport::TopicKind kind) {
  return std::make_unique<TypedPublisher<Msg>>(p, topic, kind);
}

template <typename Msg>
MessageType Make(const char* ros2_name) {
  return {ros2_name, transport::RegisteredTypeName<Msg>(), &Subscribe<Msg>, &Advertise<Msg>};
}

}  // namespace

const std::vector<MessageType>& MessageTypes() {
  static const std::vector<MessageType> types = {
      Make<TrackedHumansMsg>("coopnav_msgs/msg/TrackedHumans"),
      Make<LaserScanMsg>("sensor_msgs/msg/LaserScan"),
      Make<OdometryMsg>("nav_msgs/msg/Odometry"),
      Make<PoseStampedMsg>("geometry_msgs/msg/PoseStamped"),
      Make<PathMsg>("nav_msgs/msg/Path"),
      Make<TwistMsg>("geometry_msgs/msg/Twist"),
      Make<TwistStampedMsg>("geometry_msgs/msg/TwistStamped"),
      Make<OccupancyGridMsg>("nav_msgs/msg/OccupancyGrid"),
      Make<CooperativePlanMsg>("coopnav_msgs/msg/CooperativePlan"),
      Make<PlannerStatusMsg>("coopnav_msgs/msg/PlannerStatus"),
  };
  return types;
}

const MessageType* FindMessageType(const std::string& name) {
  for (const auto& t : MessageTypes()) {
    if (t.ros2_name == name || t.dds_name == name) return &t;
  }
  return nullptr;
}

const std::vector<DefaultTopic>& DefaultTopics() {
  using transport::TopicKind;
  namespace t = transport::topics;
  static const std::vector<DefaultTopic> topics = {
      {t::kScan, "sensor_msgs/msg/LaserScan", TopicKind::kSensor},
      {t::kOdom, "nav_msgs/msg/Odometry", TopicKind::kSensor},
      {t::kHumanTracks, "coopnav_msgs/msg/TrackedHumans", TopicKind::kSensor},
      {t::kGoalPose, "geometry_msgs/msg/PoseStamped", TopicKind::kEvent},
      {t::kMap, "nav_msgs/msg/OccupancyGrid", TopicKind::kLatched},
      {t::kCmdVel, "geometry_msgs/msg/Twist", TopicKind::kCommand},
      {t::kGlobalPlan, "nav_msgs/msg/Path", TopicKind::kEvent},
      {t::kLocalPlan, "coopnav_msgs/msg/CooperativePlan", TopicKind::kEvent},
      {t::kStatus, "coopnav_msgs/msg/PlannerStatus", TopicKind::kLatched},
  };
  return topics;
}

const DefaultTopic* FindDefaultTopic(const std::string& topic) {
  for (const auto& d : DefaultTopics()) {
    if (d.topic == topic) return &d;
  }
  return nullptr;
}

std::optional<transport::TopicKind> ParseTopicKind(const std::string& name) {
  using transport::TopicKind;
  for (TopicKind k : {TopicKind::kSensor, TopicKind::kReliableStream, TopicKind::kCommand,
                      TopicKind::kEvent, TopicKind::kLatched}) {
    if (transport::ToString(k) == name) return k;
  }
  return std::nullopt;
}

}  // namespace coopnav::tools
