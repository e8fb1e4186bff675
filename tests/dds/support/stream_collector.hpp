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

class StreamCollector {
 public:
  explicit StreamCollector(int domain_id);

  // Seqs of the estimates of one estimator, in arrival order.
  std::vector<std::uint64_t> estimate_seqs(const std::string& estimator_id) const;
  std::vector<dds::msg::Estimate_> estimates(const std::string& estimator_id) const;
  std::vector<std::uint64_t> sample_seqs() const;
  std::vector<dds::msg::ContactSampleV2_> samples() const;
  // The FINISHED status of a source, once seen.
  std::optional<dds::msg::SourceStatusV2_> finished(const std::string& source_id) const;
  std::optional<dds::msg::EstimatorStatusV2_> last_status(const std::string& estimator_id) const;
  std::vector<dds::msg::SimTruth_> truths() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<dds::msg::Estimate_>> estimates_;
  std::vector<dds::msg::ContactSampleV2_> samples_;
  std::map<std::string, dds::msg::SourceStatusV2_> finished_;
  std::map<std::string, dds::msg::EstimatorStatusV2_> status_;
  std::vector<dds::msg::SimTruth_> truths_;

  // Declared last: destroyed first, so no callback runs into a destroyed container.
  dds::Participant participant_;
  dds::TypedReader<dds::msg::ContactSampleV2_> sample_reader_;
  dds::TypedReader<dds::msg::Estimate_> estimate_reader_;
  dds::TypedReader<dds::msg::SourceStatusV2_> source_reader_;
  dds::TypedReader<dds::msg::EstimatorStatusV2_> status_reader_;
  dds::TypedReader<dds::msg::SimTruth_> truth_reader_;
};

// True when seqs is exactly first, first+1, ..., last (each once, in order).
::testing::AssertionResult is_contiguous(const std::vector<std::uint64_t>& seqs,
                                         std::uint64_t first, std::uint64_t last);

}  // namespace grindid::test
