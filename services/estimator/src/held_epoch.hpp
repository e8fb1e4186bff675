// The samples of a new epoch of the followed source that arrive while the current stream's
// writer is still matched. A source killed and restarted within the lease (1.5 s, qos.xml) is a
// new participant whose predecessor has not been dropped yet; the tracker does not let another
// participant start an epoch while the stream's writer lives (a forger could otherwise end a
// real stream), so without a hold those samples, taken from the reader, were lost for good. Held
// here, they are answered from the first once the predecessor is gone (EstimatorApp), or never
// if it stays (a forger's epoch while the source still publishes). One epoch at a time, bounded:
// what does not fit is counted and left to the tracker, which ignores and counts it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "grindid/dds/messages.hpp"
#include "grindid/dds/stream_origin.hpp"

namespace grindid::estimator {

class HeldEpoch {
 public:
  // 16384 samples: the lease at the highest rate a source has here (Net F/T at 7 kHz: 10.5 k),
  // a few MB at most.
  static constexpr std::size_t kDefaultCapacity = 16384;

  struct Sample {
    dds::ContactSampleMsg sample;
    dds::WriterId writer;
    bool from_history = false;
  };

  explicit HeldEpoch(std::size_t capacity = kDefaultCapacity) : capacity_(capacity) {}

  // Holds the sample: true when it is of the epoch held (or nothing is held yet) and there is
  // room; false otherwise (a full hold counts it as dropped).
  bool hold(const dds::ContactSampleMsg& sample, const dds::WriterId& writer, bool from_history);

  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  // Of the first sample held; only while not empty().
  const std::string& source_id() const { return source_id_; }
  std::uint64_t epoch() const { return samples_.front().sample.epoch(); }
  const dds::WriterId& writer() const { return samples_.front().writer; }
  // Samples that did not fit, since the start.
  std::uint64_t dropped() const { return dropped_; }

  // The samples held, in arrival order; the hold is empty afterwards.
  std::vector<Sample> release();

 private:
  std::size_t capacity_;
  std::string source_id_;
  std::vector<Sample> samples_;
  std::uint64_t dropped_ = 0;
};

}  // namespace grindid::estimator
