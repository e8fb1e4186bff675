// Turns one received sample into the Estimate_ that answers it, running the core estimator.
#pragma once

#include <memory>

#include "grindid/dds/messages.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::estimator {

class SampleAnswerer {
 public:
  // skip_no_contact: in_contact=false samples are answered as skipped without an update.
  SampleAnswerer(std::unique_ptr<estimation::Estimator> estimator, bool skip_no_contact);

  dds::msg::Estimate_ answer(const dds::msg::ContactSampleV2_& sample);

  const estimation::Estimator& estimator() const { return *estimator_; }
  std::uint64_t skipped_outside_contact() const { return skipped_outside_contact_; }
  const estimation::Estimate& last() const { return last_; }

 private:
  std::unique_ptr<estimation::Estimator> estimator_;
  bool skip_no_contact_;
  std::uint64_t skipped_outside_contact_ = 0;
  estimation::Estimate last_;
};

}  // namespace grindid::estimator
