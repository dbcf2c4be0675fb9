#include "transport/topic_discovery.h"

#include <fastdds/rtps/builtin/data/WriterProxyData.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <mutex>
#include <set>

namespace coopnav::transport {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// The reader kind that matches what a writer offers and loses the least: transient-local
// writers (maps, status) need transient-local readers to get the last sample, reliable ones a
// reliable reader with a deep history, best-effort ones the sensor kind.
TopicKind KindFor(const rtps::WriterProxyData& w) {
  if (w.m_qos.m_durability.kind != dds::VOLATILE_DURABILITY_QOS &&
      w.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS) {
    return TopicKind::kLatched;
  }
  if (w.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS) {
    return TopicKind::kReliableStream;
  }
  return TopicKind::kSensor;
}

}  // namespace

struct TopicDiscovery::Impl : public dds::DomainParticipantListener {
  dds::DomainParticipant* participant = nullptr;
  std::mutex mutex;
  std::set<std::string> seen;          // guarded by mutex
  std::vector<DiscoveredTopic> fresh;  // guarded by mutex

  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    std::lock_guard<std::mutex> lock(mutex);
    const std::string topic = info.info.topicName().to_string();
    if (!seen.insert(topic).second) return;
    fresh.push_back({topic, info.info.typeName().to_string(), KindFor(info.info)});
  }
};

std::unique_ptr<TopicDiscovery> TopicDiscovery::Create(const ParticipantOptions& options,
                                                       std::string* error) {
  auto impl = std::make_unique<Impl>();
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (!options.profiles_file.empty() &&
      factory->load_XML_profiles_file(options.profiles_file) != ReturnCode_t::RETCODE_OK) {
    *error = "cannot load DDS profiles file " + options.profiles_file;
    return nullptr;
  }
  factory->load_profiles();
  // The listener is installed at creation, so no writer can be discovered before it is there.
  const auto mask = dds::StatusMask::none();
  if (!options.profile_name.empty()) {
    impl->participant = factory->create_participant_with_profile(
        static_cast<dds::DomainId_t>(options.domain_id), options.profile_name, impl.get(), mask);
  } else {
    dds::DomainParticipantQos qos = factory->get_default_participant_qos();
    qos.name(options.name + "_discovery");
    impl->participant = factory->create_participant(static_cast<dds::DomainId_t>(options.domain_id),
                                                    qos, impl.get(), mask);
  }
  if (impl->participant == nullptr) {
    *error = "cannot create the DDS discovery participant on domain " +
             std::to_string(options.domain_id);
    return nullptr;
  }
  return std::unique_ptr<TopicDiscovery>(new TopicDiscovery(std::move(impl)));
}

TopicDiscovery::TopicDiscovery(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

TopicDiscovery::~TopicDiscovery() {
  // Remove the listener first so no callback runs into a half-destroyed object.
  impl_->participant->set_listener(nullptr);
  impl_->participant->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(impl_->participant);
}

std::vector<DiscoveredTopic> TopicDiscovery::TakeNew() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<DiscoveredTopic> out;
  out.swap(impl_->fresh);
  return out;
}

}  // namespace coopnav::transport
