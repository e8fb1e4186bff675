// The advisor's plain values to and from the wire types (one place for each field).
#pragma once

#include "grindid/advisor/advisor_inputs.hpp"
#include "grindid/advisor/advisory.hpp"
#include "grindid/advisor/contact_model_feed.hpp"
#include "grindid/dds/messages.hpp"

namespace grindid::advisor_service {

advisor::SampleInput to_sample_input(const dds::ContactSampleMsg& sample);
advisor::EstimateInput to_estimate_input(const dds::EstimateMsg& estimate);
advisor::SourceStatusInput to_source_status_input(const dds::SourceStatusMsg& status);
// A skipped run as the answer to its last sample (advisor_inputs.hpp).
advisor::EstimateInput to_estimate_input(const dds::EstimateBatchMsg& batch,
                                         const dds::SkippedRunMsg& run);
dds::ContactModelMsg to_message(const advisor::ContactModel& model);
// Strings longer than the wire's bounds are cut (the message) or were refused already (ids).
dds::AdvisoryMsg to_message(const advisor::Advisory& advisory);

}  // namespace grindid::advisor_service
