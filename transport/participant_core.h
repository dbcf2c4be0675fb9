// Internal to transport/: the Fast DDS entities a Participant owns, shared by its readers and
// writers. Entity creation happens at start-up; the mutex only guards the topic/type tables.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>
#include <set>
#include <string>

namespace coopnav::transport::internal {

class ParticipantCore {
 public:
  ParticipantCore(eprosima::fastdds::dds::DomainParticipant* participant,
                  eprosima::fastdds::dds::Publisher* publisher,
                  eprosima::fastdds::dds::Subscriber* subscriber)
      : participant_(participant), publisher_(publisher), subscriber_(subscriber) {}
  ~ParticipantCore();

  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }

  // Registers the type (once) and returns the topic of that name, creating it on first use.
  // Returns null with *error set if the topic exists with another type.
  eprosima::fastdds::dds::Topic* AcquireTopic(const std::string& name,
                                              eprosima::fastdds::dds::TypeSupport type,
                                              std::string* error);
  void ReleaseTopic(eprosima::fastdds::dds::Topic* topic);

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_;
  eprosima::fastdds::dds::Publisher* publisher_;
  eprosima::fastdds::dds::Subscriber* subscriber_;
  std::mutex mutex_;
  std::set<std::string> registered_types_;  // guarded by mutex_
  struct TopicEntry {
    eprosima::fastdds::dds::Topic* topic;
    int users;
  };
  std::map<std::string, TopicEntry> topics_;  // guarded by mutex_
};

}  // namespace coopnav::transport::internal
