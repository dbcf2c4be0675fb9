#include "transport/participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <filesystem>

#include "transport/participant_core.h"

namespace coopnav::transport {

namespace dds = eprosima::fastdds::dds;

namespace internal {

ParticipantCore::~ParticipantCore() {
  // Deleting the contained entities first is required before delete_participant succeeds; it
  // also unlinks the participant's shared-memory segments.
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* ParticipantCore::AcquireTopic(const std::string& name, dds::TypeSupport type,
                                          std::string* error) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string type_name = type.get_type_name();
  if (!registered_types_.contains(type_name)) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      *error = "cannot register type " + type_name;
      return nullptr;
    }
    registered_types_.insert(type_name);
  }
  auto it = topics_.find(name);
  if (it != topics_.end()) {
    if (it->second.topic->get_type_name() != type_name) {
      *error = "topic " + name + " already has type " + it->second.topic->get_type_name() +
               ", not " + type_name;
      return nullptr;
    }
    ++it->second.users;
    return it->second.topic;
  }
  dds::Topic* topic = participant_->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    *error = "cannot create topic " + name;
    return nullptr;
  }
  topics_[name] = {topic, 1};
  return topic;
}

void ParticipantCore::ReleaseTopic(dds::Topic* topic) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = topics_.begin(); it != topics_.end(); ++it) {
    if (it->second.topic == topic) {
      if (--it->second.users == 0) {
        participant_->delete_topic(topic);
        topics_.erase(it);
      }
      return;
    }
  }
}

}  // namespace internal

std::unique_ptr<Participant> Participant::Create(const ParticipantOptions& options,
                                                 std::string* error) {
  if (options.domain_id < 0 || options.domain_id > 232) {
    *error = "domain id " + std::to_string(options.domain_id) + " is outside [0, 232]";
    return nullptr;
  }
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (!options.profiles_file.empty()) {
    if (!std::filesystem::exists(options.profiles_file)) {
      *error = "DDS profiles file " + options.profiles_file + " does not exist";
      return nullptr;
    }
    if (factory->load_XML_profiles_file(options.profiles_file) != ReturnCode_t::RETCODE_OK) {
      *error = "cannot load DDS profiles file " + options.profiles_file;
      return nullptr;
    }
  }
  // Must run before reading default QoS, or XML defaults are ignored.
  factory->load_profiles();

  dds::DomainParticipant* participant = nullptr;
  if (options.security.enabled) {
    // Security is added as properties to the profile's QoS, so every profile works with it.
    if (std::string e = CheckSecurityFiles(options.security); !e.empty()) {
      *error = e;
      return nullptr;
    }
    dds::DomainParticipantQos qos = factory->get_default_participant_qos();
    if (!options.profile_name.empty()) {
      if (factory->get_participant_qos_from_profile(options.profile_name, qos) !=
          ReturnCode_t::RETCODE_OK) {
        *error = "no participant profile '" + options.profile_name + "'" +
                 (options.profiles_file.empty() ? "" : " in " + options.profiles_file);
        return nullptr;
      }
    } else {
      qos.name(options.name);
    }
    for (const auto& [name, value] : SecurityProperties(options.security)) {
      qos.properties().properties().emplace_back(name, value);
    }
    participant =
        factory->create_participant(static_cast<dds::DomainId_t>(options.domain_id), qos);
    if (participant == nullptr) {
      // The files passed CheckSecurityFiles, so this is a content problem Fast DDS found (its
      // log above says which): e.g. a grant's subject not matching the certificate.
      *error = "cannot create a secure DDS participant on domain " +
               std::to_string(options.domain_id) +
               ": Fast DDS rejected the security configuration (governance " +
               options.security.governance + ", permissions " + options.security.permissions +
               "; see the log above)";
      return nullptr;
    }
  } else if (!options.profile_name.empty()) {
    participant = factory->create_participant_with_profile(
        static_cast<dds::DomainId_t>(options.domain_id), options.profile_name);
    if (participant == nullptr) {
      *error = "cannot create participant from profile '" + options.profile_name + "'" +
               (options.profiles_file.empty() ? "" : " in " + options.profiles_file);
      return nullptr;
    }
  } else {
    dds::DomainParticipantQos qos = factory->get_default_participant_qos();
    qos.name(options.name);
    participant =
        factory->create_participant(static_cast<dds::DomainId_t>(options.domain_id), qos);
    if (participant == nullptr) {
      *error = "cannot create DDS participant on domain " + std::to_string(options.domain_id);
      return nullptr;
    }
  }
  dds::Publisher* publisher = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::Subscriber* subscriber = participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher == nullptr || subscriber == nullptr) {
    participant->delete_contained_entities();
    factory->delete_participant(participant);
    *error = "cannot create DDS publisher/subscriber";
    return nullptr;
  }
  return std::unique_ptr<Participant>(new Participant(
      std::make_shared<internal::ParticipantCore>(participant, publisher, subscriber)));
}

Participant::Participant(std::shared_ptr<internal::ParticipantCore> core)
    : core_(std::move(core)) {}

Participant::~Participant() = default;

int Participant::domain_id() const {
  return static_cast<int>(core_->participant()->get_domain_id());
}

}  // namespace coopnav::transport
