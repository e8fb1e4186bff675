// Samples and estimates travel in batches (ContactBatch_, EstimateBatch_: idl/grindid.idl), the
// services handle them one at a time: these turn one form into the other, and check what a
// batch from the wire claims before anything of it is used.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "grindid/dds/messages.hpp"
#include "grindid/dds/stream_origin.hpp"  // kMaxSeq

namespace grindid::dds {

// The bound of every batch sequence in the IDL (sequence<..., 256>).
inline constexpr std::size_t kMaxBatchPoints = 256;

// --- samples ---

// Why batch cannot be taken as it is (its seqs would pass kMaxSeq, or it is empty); nullopt
// when it can.
std::optional<std::string> batch_problem(const ContactBatchMsg& batch);

// Sample i of batch (i < points().size()) into out, reusing out's storage.
void sample_at(const ContactBatchMsg& batch, std::size_t i, ContactSampleMsg& out);
// The same without the stream's ids: out already has the batch's source_id and epoch.
void set_point(const ContactBatchMsg& batch, std::size_t i, ContactSampleMsg& out);

// Calls on_sample(const ContactSampleMsg&) for every sample of batch, in seq order.
template <class OnSample>
void for_each_sample(const ContactBatchMsg& batch, OnSample&& on_sample) {
  ContactSampleMsg sample;
  for (std::size_t i = 0; i < batch.points().size(); ++i) {
    sample_at(batch, i, sample);
    on_sample(static_cast<const ContactSampleMsg&>(sample));
  }
}

ContactPointMsg to_point(const ContactSampleMsg& sample);
// A batch of that one sample (tools and tests that publish samples one by one).
ContactBatchMsg batch_of(const ContactSampleMsg& sample);

// --- estimates ---

// Whether an estimate says nothing the previous one did not: the core left its state untouched
// because the sample was out of contact. A run of those travels as one SkippedRun_.
bool is_skip(const EstimateMsg& estimate);

// Why batch cannot be taken as it is (a run of no samples or past kMaxSeq, estimates and runs
// that overlap or are out of seq order); nullopt when it can.
std::optional<std::string> batch_problem(const EstimateBatchMsg& batch);

// Calls on_estimate(const EstimateMsg&) for every estimate and on_skipped(const SkippedRunMsg&)
// for every skipped run of batch, together in seq order.
template <class OnEstimate, class OnSkipped>
void for_each_answer(const EstimateBatchMsg& batch, OnEstimate&& on_estimate,
                     OnSkipped&& on_skipped);

void estimate_at(const EstimateBatchMsg& batch, std::size_t i, EstimateMsg& out);
// A batch of that one estimate, as a point even when it is a skip.
EstimateBatchMsg batch_of(const EstimateMsg& estimate);

// Collects the answers of one estimator to one stream into an EstimateBatch_, in seq order:
// estimates as points, consecutive skips with the same flags as one run.
class EstimateBatcher {
 public:
  enum class Skips {
    kAsRuns,       // consecutive skips as one SkippedRun_
    kAsEstimates,  // every answer a point (for readers that cannot record runs)
  };

  explicit EstimateBatcher(std::size_t capacity = kMaxBatchPoints, Skips skips = Skips::kAsRuns);

  // Adds estimate; false (nothing added) when it does not belong to this batch (another stream
  // or estimator) or the batch is full: publish and clear() it, then add again.
  bool add(const EstimateMsg& estimate);

  bool empty() const { return answered_ == 0; }
  // Whether the batch holds one skipped run and nothing else (a run that may still grow).
  bool only_a_skipped_run() const {
    return batch_.estimates().empty() && batch_.skipped().size() == 1;
  }
  // Samples answered by the batch (estimates plus the samples of its runs).
  std::uint64_t answered() const { return answered_; }
  const EstimateBatchMsg& batch() const { return batch_; }
  void clear();

 private:
  bool extends_last_run(const EstimateMsg& estimate) const;

  std::size_t capacity_;
  Skips skips_;
  EstimateBatchMsg batch_;
  std::uint64_t answered_ = 0;
  std::uint64_t next_seq_ = 0;  // seq after the last one added
};

template <class OnEstimate, class OnSkipped>
void for_each_answer(const EstimateBatchMsg& batch, OnEstimate&& on_estimate,
                     OnSkipped&& on_skipped) {
  const auto& estimates = batch.estimates();
  const auto& runs = batch.skipped();
  EstimateMsg estimate;
  std::size_t e = 0;
  std::size_t r = 0;
  while (e < estimates.size() || r < runs.size()) {
    if (r == runs.size() || (e < estimates.size() && estimates[e].seq() < runs[r].first_seq())) {
      estimate_at(batch, e++, estimate);
      on_estimate(static_cast<const EstimateMsg&>(estimate));
    } else {
      on_skipped(runs[r++]);
    }
  }
}

}  // namespace grindid::dds
