// Turns one received sample into the EstimateV2_ that answers it, running the core estimator.
#pragma once

#include <memory>

#include "grindid/dds/messages.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::estimator {

class SampleAnswerer {
 public:
  // skip_no_contact: in_contact=false samples are answered as skipped without an update.
  SampleAnswerer(std::unique_ptr<estimation::Estimator> estimator, bool skip_no_contact);

  // from_history: the sample was published before this process started (the durable history).
  dds::EstimateMsg answer(const dds::ContactSampleMsg& sample, bool from_history = false);
  // Continues from a checkpointed state (throws estimation::StateMismatch, then nothing
  // changed). kResumed then marks the next estimate and every one answered from the history:
  // the samples after the checkpoint that the previous process may already have answered are
  // answered again (bit for bit the same: the logger keeps the first), so the first estimate the
  // database does not hold yet is one of them, and it shows the resume.
  void resume(const estimation::EstimatorState& state);

  const estimation::Estimator& estimator() const { return *estimator_; }
  std::uint64_t skipped_outside_contact() const { return skipped_outside_contact_; }
  const estimation::Estimate& last() const { return last_; }
  // Estimates flagged kResumed so far.
  std::uint64_t resumed_estimates() const { return resumed_estimates_; }

 private:
  std::unique_ptr<estimation::Estimator> estimator_;
  bool skip_no_contact_;
  std::uint64_t skipped_outside_contact_ = 0;
  bool resumed_ = false;
  bool mark_next_ = false;
  std::uint64_t resumed_estimates_ = 0;
  estimation::Estimate last_;
};

}  // namespace grindid::estimator
