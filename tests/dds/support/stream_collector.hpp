// The test side of a blackbox run: subscribes to every grindid topic and keeps what arrives.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "grindid/dds/participant.hpp"
#include "grindid/dds/typed_reader.hpp"

namespace grindid::test {

using dds::ContactSampleMsg;
using dds::EstimateMsg;
using dds::EstimatorStatusMsg;
using dds::SimTruthMsg;
using dds::SourceStatusMsg;

class StreamCollector {
 public:
  explicit StreamCollector(int domain_id);

  // Seqs one estimator answered, in arrival order: its estimates and the samples of its skipped
  // runs.
  std::vector<std::uint64_t> answered_seqs(const std::string& estimator_id) const;
  std::vector<dds::EstimateMsg> estimates(const std::string& estimator_id) const;
  std::vector<std::uint64_t> sample_seqs() const;
  std::vector<dds::ContactSampleMsg> samples() const;
  // Samples answered by skipped runs, over every estimator.
  std::uint64_t skipped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return skipped_;
  }
  // The FINISHED status of a source, once seen.
  std::optional<dds::SourceStatusMsg> finished(const std::string& source_id) const;
  // RUNNING statuses of a source that came after its last sample and before its FINISHED (0
  // while no FINISHED came).
  std::size_t running_between_last_sample_and_finished(const std::string& source_id) const;
  std::optional<dds::EstimatorStatusMsg> last_status(const std::string& estimator_id) const;
  std::vector<dds::SimTruthMsg> truths() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<dds::EstimateMsg>> estimates_;
  std::map<std::string, std::vector<std::uint64_t>> answered_;  // per estimator, arrival order
  std::vector<dds::ContactSampleMsg> samples_;
  std::uint64_t skipped_ = 0;  // samples answered by skipped runs (not in estimates_)
  std::map<std::string, dds::SourceStatusMsg> finished_;
  std::map<std::string, std::size_t> running_since_sample_;  // until its FINISHED
  std::map<std::string, dds::EstimatorStatusMsg> status_;
  std::vector<dds::SimTruthMsg> truths_;

  // Declared last: destroyed first, so no callback runs into a destroyed container.
  dds::Participant participant_;
  dds::TypedReader<dds::ContactBatchMsg> sample_reader_;
  dds::TypedReader<dds::EstimateBatchMsg> estimate_reader_;
  dds::TypedReader<dds::SourceStatusMsg> source_reader_;
  dds::TypedReader<dds::EstimatorStatusMsg> status_reader_;
  dds::TypedReader<dds::SimTruthMsg> truth_reader_;
};

// True when seqs is exactly first, first+1, ..., last (each once, in order).
::testing::AssertionResult is_contiguous(const std::vector<std::uint64_t>& seqs,
                                         std::uint64_t first, std::uint64_t last);

}  // namespace grindid::test
