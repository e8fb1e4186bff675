// The generated wire types under short aliases. The rest of the code names a type only through
// its alias (ContactSampleMsg, not msg::ContactSampleV3_), so the next versioned rename of a
// type (idl/grindid.idl) is one line here.
#pragma once

#include <cstddef>

#include "grindid/msg/grindid.h"
#include "grindid/msg/grindidPubSubTypes.h"

namespace grindid::dds {

namespace msg = ::grindid::msg::dds_;

using ContactSampleMsg = msg::ContactSampleV3_;  // one sample, as the services handle it
using ContactPointMsg = msg::ContactPoint_;
using ContactBatchMsg = msg::ContactBatch_;  // on the wire
using EstimateMsg = msg::EstimateV2_;        // one estimate, as the services handle it
using EstimatePointMsg = msg::EstimatePoint_;
using SkippedRunMsg = msg::SkippedRun_;
using EstimateBatchMsg = msg::EstimateBatch_;  // on the wire
using EstimatorStatusMsg = msg::EstimatorStatusV3_;
using SourceStatusMsg = msg::SourceStatusV3_;
using SimTruthMsg = msg::SimTruthV2_;
using ContactModelMsg = msg::ContactModel_;
using AdvisoryMsg = msg::Advisory_;

// The bounds of the IDL's strings (string<64>, string<256>): a longer string cannot be
// serialised, and a reader refuses one when it deserialises.
inline constexpr std::size_t kMaxIdLength = 64;
inline constexpr std::size_t kMaxConfigSummaryLength = 256;

}  // namespace grindid::dds
