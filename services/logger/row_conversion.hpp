// Wire message -> database row, field for field (no unit or value changes).
#pragma once

#include "grindid/dds/messages.hpp"
#include "grindid/store/rows.hpp"

namespace grindid::logger {

store::SampleRow to_row(const dds::msg::ContactSampleV2_& sample);
store::EstimateRow to_row(const dds::msg::Estimate_& estimate);
store::StatusRow to_row(const dds::msg::EstimatorStatusV2_& status);
store::TruthRow to_row(const dds::msg::SimTruth_& truth);

}  // namespace grindid::logger
