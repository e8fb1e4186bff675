// The history a writer keeps, set in code from a config (the profile's numbers are defaults for
// other programs): the samples and estimates writers size theirs from a time or an estimate count.
#pragma once
#include <cstddef>

#include "grindid/dds/checked.hpp"

namespace grindid::dds {

// A history of `samples` samples (batches, for the batched topics), allocated whole up front:
// Fast DDS sizes each matched reader's bookkeeping from allocated_samples and grows it one entry
// at a time otherwise (configs/qos.xml). depth matters for a KEEP_LAST profile, where the oldest
// sample is overwritten; a KEEP_ALL one ignores it.
WriterQosAdjustment whole_history(std::size_t samples);

}  // namespace grindid::dds
