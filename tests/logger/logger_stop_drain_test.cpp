// The real grindid-logger stopped while its readers still hold rows it has not taken and its
// queue still holds rows its store thread has not written: the stop drains both, so every sample
// and estimate the readers acknowledged is in the closed run.
#include <gtest/gtest.h>

#include <csignal>

#include "grindid/dds/batches.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "grindid/store/store_reader.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

constexpr int kDomain = 220;
// Enough rows that the stop surely meets some still in a reader and some in the queue, few
// enough to be written in well under a second.
constexpr std::uint64_t kRows = 3000;

dds::ContactSampleMsg sample(std::uint64_t seq) {
  dds::ContactSampleMsg s;
  s.source_id("drain-1");
  s.epoch(1766250000000001ULL);
  s.seq(seq);
  s.in_contact(true);
  return s;
}

dds::EstimateMsg estimate(std::uint64_t seq) {
  dds::EstimateMsg e;
  e.estimator_id("ukf-drain");
  e.algorithm("ukf");
  e.source_id("drain-1");
  e.epoch(1766250000000001ULL);
  e.seq(seq);
  e.stiffness(1e4);
  return e;
}

TEST_F(PipelineTest, AStopWritesEverythingTheReadersAndTheQueueStillHold) {
  dds::load_qos_profiles(std::string(GRINDID_BIN_DIR) + "/../etc/grindid/qos.xml");
  dds::Participant participant(dds::ParticipantOptions{kDomain, dds::kParticipantProfile, "drain"});
  dds::TypedWriter<dds::ContactBatchMsg> samples(participant, dds::kSamplesWriterProfile);
  dds::TypedWriter<dds::EstimateBatchMsg> estimates(participant, dds::kEstimatesWriterProfile);
  const std::string db = scratch("drain.db");
  auto& logger = start_logger(kDomain, db);
  ASSERT_TRUE(samples.wait_for_readers(1, 20s)) << logger.log();
  ASSERT_TRUE(estimates.wait_for_readers(1, 20s)) << logger.log();
  for (std::uint64_t seq = 0; seq < kRows; ++seq) {
    ASSERT_TRUE(samples.write(dds::batch_of(sample(seq))));
    ASSERT_TRUE(estimates.write(dds::batch_of(estimate(seq))));
  }
  // Acknowledged: every row is in the logger's readers (taken or not) before the stop.
  ASSERT_TRUE(samples.wait_for_acknowledgments(20s)) << logger.log();
  ASSERT_TRUE(estimates.wait_for_acknowledgments(20s)) << logger.log();
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(20s), 0) << logger.log();

  const auto runs = store::open_store_reader(db)->list_runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_TRUE(runs[0].ended_utc);
  EXPECT_EQ(runs[0].samples_stored, static_cast<std::int64_t>(kRows)) << logger.log();
  EXPECT_EQ(runs[0].estimates_stored, static_cast<std::int64_t>(kRows)) << logger.log();
  EXPECT_EQ(runs[0].duplicates_ignored, 0);
}

}  // namespace
}  // namespace grindid::pipeline_test
