// TypedWriter/TypedReader/DataWaiter and the batch readers in one process: matching, reliable
// in-order delivery of a burst, and both ways of consuming (poll and listener).
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

#include "grindid/dds/batch_readers.hpp"
#include "grindid/dds/batches.hpp"
#include "grindid/dds/data_waiter.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "test_domains.hpp"

namespace grindid::dds {
namespace {

using namespace std::chrono_literals;

// Samples, one batch each.
constexpr std::uint64_t kBurst = 20000;

ContactSampleMsg sample(std::uint64_t seq) {
  ContactSampleMsg s;
  s.source_id("test");
  s.seq(seq);
  s.stamp_s(seq / 512.0);
  s.force_n(static_cast<double>(seq));
  return s;
}

// Writers and readers in one process, but delivering as between the processes of a deployment
// (through the transport). Fast DDS 2.9.1's intraprocess delivery, the default within one
// process, sometimes stopped for good once a burst had filled a reader's 1024-sample history:
// 12-15 k of 20 000 samples in 3 of 10 runs of the polling test, 1024 of 3000 for the late
// reader, the writer's samples never acknowledged.
class TypedPubSub : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    load_qos_profiles(default_qos_file());
    using eprosima::fastrtps::xmlparser::XMLProfileManager;
    saved_ = XMLProfileManager::library_settings();
    auto settings = saved_;
    settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    XMLProfileManager::library_settings(settings);
  }
  static void TearDownTestSuite() {
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(saved_);
  }
  static inline eprosima::fastrtps::LibrarySettingsAttributes saved_;
};

TEST_F(TypedPubSub, PollingReaderGetsEveryReliableSampleInOrder) {
  Participant pub_side(ParticipantOptions{test::domains::kTypedPubSub, kParticipantProfile, "pub"});
  Participant sub_side(ParticipantOptions{test::domains::kTypedPubSub, kParticipantProfile, "sub"});
  TypedWriter<ContactBatchMsg> writer(pub_side, kSamplesWriterProfile);
  ContactSampleReader reader(sub_side, kSamplesReaderProfile);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));

  std::vector<std::uint64_t> received;
  std::thread consumer([&] {
    DataWaiter waiter;
    waiter.watch(reader.get());
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (received.size() < kBurst && std::chrono::steady_clock::now() < deadline) {
      waiter.wait(100ms);
      reader.take(
          [&](const ContactSampleMsg& s, const fdds::SampleInfo&) { received.push_back(s.seq()); });
    }
  });
  for (std::uint64_t seq = 0; seq < kBurst; ++seq) ASSERT_TRUE(writer.write(batch_of(sample(seq))));
  EXPECT_TRUE(writer.wait_for_acknowledgments(10s));
  consumer.join();

  ASSERT_EQ(received.size(), kBurst);
  for (std::uint64_t seq = 0; seq < kBurst; ++seq) ASSERT_EQ(received[seq], seq);
  EXPECT_EQ(reader.lost(), 0u);
}

TEST_F(TypedPubSub, ListenerReaderAndLateTransientLocalReader) {
  Participant pub_side(ParticipantOptions{test::domains::kListenerReader});
  Participant sub_side(ParticipantOptions{test::domains::kListenerReader});
  TypedWriter<EstimateBatchMsg> writer(pub_side, kEstimatesWriterProfile);

  std::mutex mutex;
  std::vector<std::uint64_t> live;
  TypedReader<EstimateBatchMsg> listener(
      sub_side, kEstimatesReaderProfile, [&](const EstimateBatchMsg& b, const fdds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(mutex);
        for_each_answer(
            b, [&](const EstimateMsg& e) { live.push_back(e.seq()); }, [](const auto&) {});
      });
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  constexpr std::uint64_t kCount = 3000;
  for (std::uint64_t seq = 0; seq < kCount; ++seq) {
    EstimateMsg e;
    e.estimator_id("ukf-1");
    e.seq(seq);
    ASSERT_TRUE(writer.write(batch_of(e)));
  }
  EXPECT_TRUE(writer.wait_for_acknowledgments(10s));

  // TRANSIENT_LOCAL: a reader created after the fact still receives the history.
  EstimateReader late(sub_side, kEstimatesReaderProfile);
  std::vector<std::uint64_t> history;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (history.size() < kCount && std::chrono::steady_clock::now() < deadline) {
    late.take([&](const EstimateMsg& e, const fdds::SampleInfo&) { history.push_back(e.seq()); });
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(history.size(), kCount);
  for (std::uint64_t seq = 0; seq < kCount; ++seq) ASSERT_EQ(history[seq], seq);
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(live.size(), kCount);
  for (std::uint64_t seq = 0; seq < kCount; ++seq) ASSERT_EQ(live[seq], seq);
}

TEST_F(TypedPubSub, WaitForReadersTimesOutWithoutReaders) {
  Participant participant(ParticipantOptions{test::domains::kNoReaders});
  TypedWriter<SourceStatusMsg> writer(participant, kSourceStatusWriterProfile);
  const auto started = std::chrono::steady_clock::now();
  EXPECT_FALSE(writer.wait_for_readers(1, 200ms));
  EXPECT_GE(std::chrono::steady_clock::now() - started, 200ms);
  EXPECT_EQ(writer.matched_readers(), 0u);
}

TEST_F(TypedPubSub, DataWaiterWakeReturnsEarly) {
  DataWaiter waiter;
  std::thread waker([&] {
    std::this_thread::sleep_for(50ms);
    waiter.wake();
  });
  const auto started = std::chrono::steady_clock::now();
  EXPECT_TRUE(waiter.wait(5s));
  EXPECT_LT(std::chrono::steady_clock::now() - started, 2s);
  waker.join();
  EXPECT_FALSE(waiter.wait(20ms));  // the wake was consumed
}

}  // namespace
}  // namespace grindid::dds
