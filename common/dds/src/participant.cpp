#include "grindid/dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

namespace grindid::dds {

Participant::Participant(const ParticipantOptions& options)
    : domain_id_(options.domain_id),
      participant_(create_participant_checked(options.domain_id, options.profile, options.name)) {}

Participant::~Participant() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic(const std::string& name, fdds::TypeSupport type) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = topics_.find(name);
  if (found != topics_.end()) return found->second;
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty()) register_type_checked(participant_, type);
  auto* created = create_topic_checked(participant_, name, type_name);
  topics_.emplace(name, created);
  return created;
}

fdds::Publisher* Participant::publisher() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (publisher_ == nullptr) publisher_ = create_publisher_checked(participant_);
  return publisher_;
}

fdds::Subscriber* Participant::subscriber() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (subscriber_ == nullptr) subscriber_ = create_subscriber_checked(participant_);
  return subscriber_;
}

}  // namespace grindid::dds
