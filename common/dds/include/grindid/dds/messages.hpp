// The generated wire types, under a short alias: grindid::dds::msg::ContactSampleV2_ etc.
#pragma once

#include "grindid/msg/grindid.h"
#include "grindid/msg/grindidPubSubTypes.h"

namespace grindid::dds {

namespace msg = ::grindid::msg::dds_;

}  // namespace grindid::dds
