// Internal: the DDS-Security participant properties of one identity.
#pragma once

#include "grindid/dds/deployment.hpp"

namespace grindid::dds {

void add_security_properties(const SecurityIdentity& identity, fdds::DomainParticipantQos& qos);

}  // namespace grindid::dds
