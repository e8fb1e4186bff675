#include "sample_answerer.hpp"

#include <chrono>

#include "grindid/dds/conversions.hpp"

namespace grindid::estimator {

SampleAnswerer::SampleAnswerer(std::unique_ptr<estimation::Estimator> estimator,
                               bool skip_no_contact)
    : estimator_(std::move(estimator)), skip_no_contact_(skip_no_contact) {
  last_ = estimator_->current();
}

void SampleAnswerer::resume(const estimation::EstimatorState& state) {
  estimator_->restore_state(state);
  last_ = estimator_->current();
  resumed_ = true;
  mark_next_ = true;
}

dds::EstimateMsg SampleAnswerer::answer(const dds::ContactSampleMsg& sample, bool from_history) {
  const auto started = std::chrono::steady_clock::now();
  if (skip_no_contact_ && !sample.in_contact()) {
    last_ = estimator_->current();
    last_.flags = estimation::kSkippedNoContact;
    last_.innovation_n = 0.0;
    last_.nis = 0.0;
    ++skipped_outside_contact_;
  } else {
    last_ = estimator_->update(dds::to_measurement(sample));
  }
  if (mark_next_ || (resumed_ && from_history)) {
    last_.flags |= estimation::kResumed;
    mark_next_ = false;
    ++resumed_estimates_;
  }
  const auto update_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::steady_clock::now() - started)
                             .count();
  const auto& config = estimator_->config();
  return dds::to_estimate_message(last_, config.id, config.algorithm, sample,
                                  static_cast<std::uint32_t>(update_ns));
}

}  // namespace grindid::estimator
