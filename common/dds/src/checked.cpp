#include "grindid/dds/checked.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "grindid/app/domain_id.hpp"
#include "grindid/dds/deployment.hpp"
#include "grindid/dds/error.hpp"

namespace grindid::dds {
namespace {

// Fast DDS explains most failures in its own log (forwarded by FastDdsLogBridge).
const char* const kSeeLog = " (see the Fast DDS messages above)";

// With DDS-Security on, a refused writer or reader is most often the role's permissions.
std::string permissions_hint(const char* action) {
  const auto& security = current_deployment().security;
  if (!security) return "";
  return "; DDS-Security: the permissions of role '" + security->role + "' (" + security->dir +
         ") may not allow it to " + action + " this topic";
}

}  // namespace

fdds::DomainParticipant* create_participant_checked(int domain_id, const std::string& profile,
                                                    const std::string& name) {
  if (const auto problem = app::domain_id_problem(domain_id)) {
    throw DdsError("domain id " + std::to_string(domain_id) + ": " + *problem);
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode::RETCODE_OK) {
    throw DdsError("participant profile '" + profile +
                   "' not found in the loaded QoS profiles (check the qos file and "
                   "dds.participant_profile)");
  }
  if (!name.empty()) qos.name(name);
  const Deployment& deployment = current_deployment();
  apply_deployment(deployment, qos);
  auto* participant = factory->create_participant(domain_id, qos);
  if (participant == nullptr && deployment.security) {
    throw DdsError("DDS-Security refused the identity of role '" + deployment.security->role +
                   "' in " + deployment.security->dir +
                   ": a certificate, key, governance or permissions file is invalid, not signed "
                   "by its CA or does not match (see the Fast DDS messages above)");
  }
  if (participant == nullptr) {
    throw DdsError("create_participant failed for domain " + std::to_string(domain_id) +
                   " with profile '" + profile + "'" + kSeeLog);
  }
  return participant;
}

void register_type_checked(fdds::DomainParticipant* participant, fdds::TypeSupport type) {
  const std::string name = type.get_type_name();
  if (type.register_type(participant) != ReturnCode::RETCODE_OK) {
    throw DdsError("register_type failed for type '" + name + "'" + kSeeLog);
  }
}

fdds::Topic* create_topic_checked(fdds::DomainParticipant* participant, const std::string& topic,
                                  const std::string& type_name) {
  auto* created = participant->create_topic(topic, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) {
    throw DdsError("create_topic failed for topic '" + topic + "' of type '" + type_name + "'" +
                   kSeeLog);
  }
  return created;
}

fdds::Publisher* create_publisher_checked(fdds::DomainParticipant* participant) {
  auto* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  if (publisher == nullptr) throw DdsError(std::string("create_publisher failed") + kSeeLog);
  return publisher;
}

fdds::Subscriber* create_subscriber_checked(fdds::DomainParticipant* participant) {
  auto* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (subscriber == nullptr) throw DdsError(std::string("create_subscriber failed") + kSeeLog);
  return subscriber;
}

fdds::DataWriter* create_datawriter_checked(fdds::Publisher* publisher, fdds::Topic* topic,
                                            const std::string& profile,
                                            const WriterQosAdjustment& adjust,
                                            fdds::DataWriterListener* listener,
                                            const fdds::StatusMask& mask) {
  const std::string topic_name = topic->get_name();
  fdds::DataWriterQos qos;
  if (publisher->get_datawriter_qos_from_profile(profile, qos) != ReturnCode::RETCODE_OK) {
    throw DdsError("data_writer profile '" + profile + "' for topic '" + topic_name +
                   "' not found in the loaded QoS profiles");
  }
  if (adjust) adjust(qos);
  auto* writer = publisher->create_datawriter(topic, qos, listener, mask);
  if (writer == nullptr) {
    throw DdsError("create_datawriter failed for topic '" + topic_name + "' with profile '" +
                   profile + "'" + permissions_hint("publish on") + kSeeLog);
  }
  return writer;
}

fdds::DataReader* create_datareader_checked(fdds::Subscriber* subscriber, fdds::Topic* topic,
                                            const std::string& profile,
                                            fdds::DataReaderListener* listener,
                                            const fdds::StatusMask& mask) {
  const std::string topic_name = topic->get_name();
  fdds::DataReaderQos qos;
  if (subscriber->get_datareader_qos_from_profile(profile, qos) != ReturnCode::RETCODE_OK) {
    throw DdsError("data_reader profile '" + profile + "' for topic '" + topic_name +
                   "' not found in the loaded QoS profiles");
  }
  auto* reader = subscriber->create_datareader(topic, qos, listener, mask);
  if (reader == nullptr) {
    throw DdsError("create_datareader failed for topic '" + topic_name + "' with profile '" +
                   profile + "'" + permissions_hint("subscribe to") + kSeeLog);
  }
  return reader;
}

}  // namespace grindid::dds
