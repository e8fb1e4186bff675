// One domain participant per process, created from the XML profile, with the publisher,
// subscriber and topics every writer and reader of the process shares.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "grindid/dds/checked.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/topics.hpp"

namespace grindid::dds {

struct ParticipantOptions {
  ParticipantOptions(int domain = 0, std::string participant_profile = kParticipantProfile,
                     std::string participant_name = {})
      : domain_id(domain),
        profile(std::move(participant_profile)),
        name(std::move(participant_name)) {}

  int domain_id;
  std::string profile;
  std::string name;  // shown by discovery tools; empty keeps the profile's name
};

class Participant {
 public:
  // The QoS profiles must be loaded first (load_qos_profiles). Throws DdsError.
  explicit Participant(const ParticipantOptions& options);
  // Deletes every entity the participant contains. Writers and readers that wrap its entities
  // (TypedWriter, TypedReader) must be destroyed before it.
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  fdds::DomainParticipant* get() const { return participant_; }
  int domain_id() const { return domain_id_; }

  // The topic of message type Msg (registering its type on first use).
  template <class Msg>
  fdds::Topic* topic(const std::string& name = MessageTraits<Msg>::topic) {
    return topic(name, fdds::TypeSupport(new typename MessageTraits<Msg>::PubSubType()));
  }
  fdds::Topic* topic(const std::string& name, fdds::TypeSupport type);

  // Created on first use, one each per participant.
  fdds::Publisher* publisher();
  fdds::Subscriber* subscriber();

 private:
  int domain_id_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, fdds::Topic*> topics_;
  std::mutex mutex_;
};

}  // namespace grindid::dds
