// Readers of the batched topics (samples, estimates) that hand on one sample or estimate at a
// time, as the services handle them (batches.hpp). A batch whose contents cannot be right
// (batch_problem) is refused whole: nothing of it is delivered, it is counted and logged
// (rate-limited), never used in part.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include "grindid/app/rate_limited_log.hpp"
#include "grindid/dds/batches.hpp"
#include "grindid/dds/typed_reader.hpp"

namespace grindid::dds {

// What both readers share: the reader of the batch type and the refusals.
template <class Batch>
class BatchReaderBase {
 public:
  BatchReaderBase(Participant& participant, const std::string& profile)
      : reader_(participant, profile) {}

  std::uint64_t refused() const { return refused_; }
  std::size_t matched_writers() const { return reader_.matched_writers(); }
  bool wait_for_writers(std::size_t count, std::chrono::milliseconds timeout,
                        const KeepWaiting& keep_waiting = {}) const {
    return reader_.wait_for_writers(count, timeout, keep_waiting);
  }
  std::uint64_t lost() const { return reader_.lost(); }
  std::uint64_t rejected() const { return reader_.rejected(); }
  bool writer_matched(const WriterId& writer) const { return reader_.writer_matched(writer); }
  fdds::DataReader* get() const { return reader_.get(); }

 protected:
  // Whether batch may be used; counts and logs it when not.
  bool accept(const Batch& batch) {
    const auto problem = batch_problem(batch);
    if (!problem) return true;
    ++refused_;
    refusal_log_.warn("refused batch", "refused a batch on " +
                                           std::string(MessageTraits<Batch>::topic) + " from " +
                                           batch.source_id().to_string() + ": " + *problem + " (" +
                                           std::to_string(refused_) + " refused so far)");
    return false;
  }

  TypedReader<Batch> reader_;

 private:
  std::uint64_t refused_ = 0;
  app::RateLimitedLog refusal_log_;
};

class ContactSampleReader : public BatchReaderBase<ContactBatchMsg> {
 public:
  using Handler = std::function<void(const ContactSampleMsg& sample, const fdds::SampleInfo& info)>;

  ContactSampleReader(Participant& participant, const std::string& profile)
      : BatchReaderBase(participant, profile) {}

  // Takes batches, calling on_sample for each of their samples in order, until at least
  // max_samples were delivered (a few batches more at most) or nothing is left; returns how many
  // were delivered.
  std::size_t take(const Handler& on_sample,
                   std::size_t max_samples = std::numeric_limits<std::size_t>::max());

 private:
  ContactSampleMsg sample_;  // reused, so its strings keep their storage
};

class EstimateReader : public BatchReaderBase<EstimateBatchMsg> {
 public:
  using Handler = std::function<void(const EstimateMsg& estimate, const fdds::SampleInfo& info)>;
  // A run of samples the estimator answered without an update (its ids are the batch's).
  using SkippedHandler = std::function<void(const EstimateBatchMsg& batch, const SkippedRunMsg& run,
                                            const fdds::SampleInfo& info)>;

  EstimateReader(Participant& participant, const std::string& profile)
      : BatchReaderBase(participant, profile) {}

  // Takes batches, calling on_estimate and on_skipped (when set) for their answers in seq order,
  // until at least max_answers (estimates plus runs) were delivered or nothing is left; returns
  // how many were delivered.
  std::size_t take(const Handler& on_estimate, const SkippedHandler& on_skipped = {},
                   std::size_t max_answers = std::numeric_limits<std::size_t>::max());
};

}  // namespace grindid::dds
