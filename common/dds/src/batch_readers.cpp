#include "grindid/dds/batch_readers.hpp"

namespace grindid::dds {
namespace {

// Batches per take: what one walk of the reader's history takes (TypedReader::take), so a round
// delivers at most this many batches past the caller's bound.
constexpr std::size_t kBatchesPerTake = 32;

}  // namespace

std::size_t ContactSampleReader::take(const Handler& on_sample, std::size_t max_samples) {
  std::size_t delivered = 0;
  while (delivered < max_samples) {
    const auto taken = reader_.take(
        [&](const ContactBatchMsg& batch, const fdds::SampleInfo& info) {
          if (!accept(batch)) return;
          // The stream's ids once per batch, the point's fields per sample.
          sample_.source_id(batch.source_id());
          sample_.epoch(batch.epoch());
          for (std::size_t i = 0; i < batch.points().size(); ++i) {
            set_point(batch, i, sample_);
            on_sample(sample_, info);
          }
          delivered += batch.points().size();
        },
        kBatchesPerTake);
    if (taken == 0) break;
  }
  return delivered;
}

std::size_t EstimateReader::take(const Handler& on_estimate, const SkippedHandler& on_skipped,
                                 std::size_t max_answers) {
  std::size_t delivered = 0;
  while (delivered < max_answers) {
    const auto taken = reader_.take(
        [&](const EstimateBatchMsg& batch, const fdds::SampleInfo& info) {
          if (!accept(batch)) return;
          for_each_answer(
              batch, [&](const EstimateMsg& estimate) { on_estimate(estimate, info); },
              [&](const SkippedRunMsg& run) {
                if (on_skipped) on_skipped(batch, run, info);
              });
          delivered += batch.estimates().size() + batch.skipped().size();
        },
        kBatchesPerTake);
    if (taken == 0) break;
  }
  return delivered;
}

}  // namespace grindid::dds
