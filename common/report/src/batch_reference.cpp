#include "grindid/report/batch_reference.hpp"

namespace grindid::report {

std::vector<estimation::ContactMeasurement> segment_measurements(
    const std::vector<store::SampleRow>& samples, const ContactSegment& segment) {
  std::vector<estimation::ContactMeasurement> data;
  for (const auto& s : samples) {
    if (!s.in_contact || !segment.contains(s.seq) || !(s.penetration_m > 0.0)) continue;
    data.push_back({s.stamp_s, s.penetration_m, s.velocity_mps, s.force_n});
  }
  return data;
}

std::optional<analysis::BatchFit> batch_reference(const std::vector<store::SampleRow>& samples,
                                                  const ContactSegment& segment,
                                                  bool estimate_exponent, double fixed_exponent) {
  const auto data = segment_measurements(samples, segment);
  if (data.size() < 4) return std::nullopt;
  return analysis::batch_fit(data, estimate_exponent, fixed_exponent);
}

}  // namespace grindid::report
