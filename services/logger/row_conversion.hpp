// Wire message -> database row, field for field (no unit or value changes).
#pragma once

#include "grindid/dds/messages.hpp"
#include "grindid/store/rows.hpp"

namespace grindid::logger {

store::SampleRow to_row(const dds::ContactSampleMsg& sample);
store::EstimateRow to_row(const dds::EstimateMsg& estimate);
store::StatusRow to_row(const dds::EstimatorStatusMsg& status);
store::TruthRow to_row(const dds::SimTruthMsg& truth);
store::AdvisoryRow to_row(const dds::AdvisoryMsg& advisory);
// A skipped run with the ids of the batch it came in.
store::SkipRow to_row(const dds::EstimateBatchMsg& batch, const dds::SkippedRunMsg& run);

}  // namespace grindid::logger
