#include "held_epoch.hpp"

#include <utility>

namespace grindid::estimator {

bool HeldEpoch::hold(const dds::ContactSampleMsg& sample, const dds::WriterId& writer,
                     bool from_history) {
  if (!samples_.empty() &&
      (sample.epoch() != epoch() || sample.source_id().to_string() != source_id_)) {
    return false;
  }
  if (samples_.size() >= capacity_) {
    ++dropped_;
    return false;
  }
  if (samples_.empty()) source_id_ = sample.source_id().to_string();
  samples_.push_back(Sample{sample, writer, from_history});
  return true;
}

std::vector<HeldEpoch::Sample> HeldEpoch::release() {
  std::vector<Sample> out;
  out.swap(samples_);
  return out;
}

}  // namespace grindid::estimator
