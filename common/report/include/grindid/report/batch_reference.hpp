// The batch reference of a contact segment: the batch least-squares fit (grindid_analysis'
// batch_fit) of the Hunt-Crossley model to all of the segment's recorded in-contact samples,
// with its sds: what the whole segment's data say, next to which the recursive estimators'
// settled values are read.
#pragma once

#include <optional>
#include <vector>

#include "grindid/analysis/batch_fit.hpp"
#include "grindid/report/segments.hpp"
#include "grindid/store/rows.hpp"

namespace grindid::report {

// The segment's samples as the fit sees them: in contact (flag set) with x > 0, seq in the
// segment.
std::vector<estimation::ContactMeasurement> segment_measurements(
    const std::vector<store::SampleRow>& samples, const ContactSegment& segment);

// None when the segment has fewer than 4 such samples (or none were recorded). n is fitted
// when estimate_exponent, else fixed at fixed_exponent.
std::optional<analysis::BatchFit> batch_reference(const std::vector<store::SampleRow>& samples,
                                                  const ContactSegment& segment,
                                                  bool estimate_exponent, double fixed_exponent);

}  // namespace grindid::report
