#include "stream_collector.hpp"

#include <gtest/gtest.h>

#include "grindid/dds/batches.hpp"

namespace grindid::test {

namespace msg = dds::msg;
using Info = eprosima::fastdds::dds::SampleInfo;

StreamCollector::StreamCollector(int domain_id)
    : participant_(dds::ParticipantOptions{domain_id, dds::kParticipantProfile, "test-collector"}),
      sample_reader_(participant_, dds::kSamplesReaderProfile,
                     [this](const dds::ContactBatchMsg& batch, const Info&) {
                       std::lock_guard<std::mutex> lock(mutex_);
                       dds::for_each_sample(
                           batch, [&](const ContactSampleMsg& s) { samples_.push_back(s); });
                       const std::string source_id = batch.source_id().to_string();
                       if (finished_.count(source_id) == 0) running_since_sample_[source_id] = 0;
                     }),
      estimate_reader_(participant_, dds::kEstimatesReaderProfile,
                       [this](const dds::EstimateBatchMsg& batch, const Info&) {
                         std::lock_guard<std::mutex> lock(mutex_);
                         auto& answered = answered_[batch.estimator_id().to_string()];
                         dds::for_each_answer(
                             batch,
                             [&](const EstimateMsg& e) {
                               estimates_[e.estimator_id().to_string()].push_back(e);
                               answered.push_back(e.seq());
                             },
                             [&](const dds::SkippedRunMsg& run) {
                               skipped_ += run.count();
                               for (std::uint64_t i = 0; i < run.count(); ++i) {
                                 answered.push_back(run.first_seq() + i);
                               }
                             });
                       }),
      source_reader_(participant_, dds::kSourceStatusReaderProfile,
                     [this](const SourceStatusMsg& s, const Info&) {
                       std::lock_guard<std::mutex> lock(mutex_);
                       const std::string source_id = s.source_id().to_string();
                       if (s.state() == msg::SOURCE_FINISHED) {
                         finished_[source_id] = s;
                       } else if (finished_.count(source_id) == 0) {
                         ++running_since_sample_[source_id];
                       }
                     }),
      status_reader_(participant_, dds::kEstimatorStatusReaderProfile,
                     [this](const EstimatorStatusMsg& s, const Info&) {
                       std::lock_guard<std::mutex> lock(mutex_);
                       status_[s.estimator_id().to_string()] = s;
                     }),
      truth_reader_(participant_, dds::kSimTruthReaderProfile,
                    [this](const SimTruthMsg& t, const Info&) {
                      std::lock_guard<std::mutex> lock(mutex_);
                      truths_.push_back(t);
                    }) {}

std::vector<EstimateMsg> StreamCollector::estimates(const std::string& estimator_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = estimates_.find(estimator_id);
  return found == estimates_.end() ? std::vector<EstimateMsg>{} : found->second;
}

std::vector<std::uint64_t> StreamCollector::answered_seqs(const std::string& estimator_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = answered_.find(estimator_id);
  return found == answered_.end() ? std::vector<std::uint64_t>{} : found->second;
}

std::vector<ContactSampleMsg> StreamCollector::samples() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return samples_;
}

std::vector<std::uint64_t> StreamCollector::sample_seqs() const {
  std::vector<std::uint64_t> seqs;
  for (const auto& s : samples()) seqs.push_back(s.seq());
  return seqs;
}

std::optional<SourceStatusMsg> StreamCollector::finished(const std::string& source_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = finished_.find(source_id);
  if (found == finished_.end()) return std::nullopt;
  return found->second;
}

std::size_t StreamCollector::running_between_last_sample_and_finished(
    const std::string& source_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_.count(source_id) == 0) return 0;
  const auto found = running_since_sample_.find(source_id);
  return found == running_since_sample_.end() ? 0 : found->second;
}

std::optional<EstimatorStatusMsg> StreamCollector::last_status(
    const std::string& estimator_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = status_.find(estimator_id);
  if (found == status_.end()) return std::nullopt;
  return found->second;
}

std::vector<SimTruthMsg> StreamCollector::truths() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return truths_;
}

::testing::AssertionResult is_contiguous(const std::vector<std::uint64_t>& seqs,
                                         std::uint64_t first, std::uint64_t last) {
  if (last < first) return ::testing::AssertionFailure() << "empty range " << first << ".." << last;
  if (seqs.size() != last - first + 1) {
    return ::testing::AssertionFailure() << seqs.size() << " seqs for the " << (last - first + 1)
                                         << " of " << first << ".." << last;
  }
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    if (seqs[i] != first + i) {
      return ::testing::AssertionFailure()
             << "position " << i << " holds seq " << seqs[i] << ", expected " << first + i;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace grindid::test
