// A reader that joins a writer whose TRANSIENT_LOCAL history is full (a logger or estimator
// restarted mid-run) is sent that whole history; meanwhile the writer must stay in touch with its
// other readers. Here the samples writer (configs/qos.xml's profile, 30720 samples) is filled,
// with a third reader matched from the start, then an estimator process joins. The third reader
// must never lose the writer, and the writer must keep both readers.
// With the profile's former allocated_samples of 1024, Fast DDS 2.9 grew the joining reader's
// per-sample bookkeeping one entry at a time while it queued the history for it (quadratic,
// seconds, under the writer's lock). The writer's participant stopped announcing itself and its
// other readers dropped it on the 1.5 s lease (tests/faults/bar_run.sh: rls never heard from the
// source again).
#include <algorithm>
#include <atomic>
#include <iostream>
#include <optional>
#include <thread>

#include "grindid/dds/batches.hpp"
#include "grindid/dds/messages.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::faults_test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using pipeline_test::PipelineTest;

// After the joining reader is matched, how long the third reader is watched: two leases, so a
// writer whose announcements stopped during the history's delivery would have been dropped.
constexpr auto kWatchAfterJoin = 3s;
// Writes while the history is sent: about 512 Hz, as the acquisition writes.
constexpr auto kWritePeriod = 2ms;

// One sample per batch, as the acquisition sends them in real time.
dds::ContactBatchMsg sample_with_seq(std::uint64_t seq) {
  dds::ContactSampleMsg sample;
  sample.source_id("history-burst");
  sample.seq(seq);
  return dds::batch_of(sample);
}

TEST_F(PipelineTest, AReaderJoiningAFullHistoryDoesNotCutTheWriterOffFromTheOthers) {
  constexpr int kDomain = 122;
  dds::load_qos_profiles(dds::default_qos_file());
  dds::Participant source(dds::ParticipantOptions{kDomain});
  dds::TypedWriter<dds::ContactBatchMsg> samples(source, dds::kSamplesWriterProfile);
  const auto history = static_cast<std::uint64_t>(samples.get()->get_qos().history().depth);

  dds::Participant other(dds::ParticipantOptions{kDomain});
  std::atomic<std::uint64_t> received{0};
  dds::TypedReader<dds::ContactBatchMsg> third(
      other, dds::kSamplesReaderProfile,
      [&](const dds::ContactBatchMsg&, const dds::fdds::SampleInfo&) { ++received; });
  ASSERT_TRUE(third.wait_for_writers(1, 20s));
  ASSERT_TRUE(samples.wait_for_readers(1, 20s));

  std::uint64_t written = 0;
  for (; written < history; ++written) ASSERT_TRUE(samples.write(sample_with_seq(written)));
  ASSERT_TRUE(samples.wait_for_acknowledgments(20s));

  std::atomic<bool> writing{true};
  std::atomic<std::int64_t> longest_write_ms{0};
  std::thread writer([&] {
    while (writing) {
      const auto started = Clock::now();
      samples.write(sample_with_seq(written++));
      const auto took =
          std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - started).count();
      longest_write_ms = std::max<std::int64_t>(longest_write_ms, took);
      std::this_thread::sleep_for(kWritePeriod);
    }
  });

  // The joining reader: an estimator, which receives the whole history at once.
  auto& joining = start_estimator(kDomain, "estimator_rls.yaml", {});
  std::size_t fewest_writers_seen = third.matched_writers();
  std::size_t fewest_readers_after_join = 2;
  std::optional<Clock::time_point> joined_at;
  const auto started = Clock::now();
  while (Clock::now() - started < 30s) {
    fewest_writers_seen = std::min(fewest_writers_seen, third.matched_writers());
    const auto readers = samples.matched_readers();
    if (!joined_at && readers >= 2) joined_at = Clock::now();
    if (joined_at) {
      fewest_readers_after_join = std::min(fewest_readers_after_join, readers);
      if (Clock::now() - *joined_at >= kWatchAfterJoin) break;
    }
    std::this_thread::sleep_for(5ms);
  }
  writing = false;
  writer.join();
  std::cout << "longest write while the history was sent: " << longest_write_ms << " ms\n";

  ASSERT_TRUE(joined_at) << "the estimator's reader never matched\n" << joining.log();
  EXPECT_EQ(fewest_writers_seen, 1u)
      << "the third reader lost the writer while the history was sent";
  EXPECT_EQ(fewest_readers_after_join, 2u) << "the writer lost a reader\n" << joining.log();
  // The third reader has every sample, the ones written during the join included.
  EXPECT_TRUE(samples.wait_for_acknowledgments(10s));
  const auto acknowledged_at = Clock::now();
  while (received < written && Clock::now() - acknowledged_at < 5s)
    std::this_thread::sleep_for(5ms);
  EXPECT_EQ(received.load(), written);
}

}  // namespace
}  // namespace grindid::faults_test
