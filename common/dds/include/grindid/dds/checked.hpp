// Fast DDS create_* calls that throw DdsError naming what failed instead of returning nullptr.
#pragma once

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <string>

namespace grindid::dds {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

// Participant from an XML profile, renamed to name (shown by discovery tools) when not empty.
// DdsError for a domain id outside app::domain_id_problem's range.
fdds::DomainParticipant* create_participant_checked(int domain_id, const std::string& profile,
                                                    const std::string& name);
void register_type_checked(fdds::DomainParticipant* participant, fdds::TypeSupport type);
fdds::Topic* create_topic_checked(fdds::DomainParticipant* participant, const std::string& topic,
                                  const std::string& type_name);
fdds::Publisher* create_publisher_checked(fdds::DomainParticipant* participant);
fdds::Subscriber* create_subscriber_checked(fdds::DomainParticipant* participant);
// adjust (when set) changes the profile's QoS before the writer is created, e.g. resource limits
// computed from a config.
using WriterQosAdjustment = std::function<void(fdds::DataWriterQos&)>;
fdds::DataWriter* create_datawriter_checked(fdds::Publisher* publisher, fdds::Topic* topic,
                                            const std::string& profile,
                                            const WriterQosAdjustment& adjust = {},
                                            fdds::DataWriterListener* listener = nullptr,
                                            const fdds::StatusMask& mask = fdds::StatusMask::all());
fdds::DataReader* create_datareader_checked(fdds::Subscriber* subscriber, fdds::Topic* topic,
                                            const std::string& profile,
                                            fdds::DataReaderListener* listener = nullptr,
                                            const fdds::StatusMask& mask = fdds::StatusMask::all());

}  // namespace grindid::dds
