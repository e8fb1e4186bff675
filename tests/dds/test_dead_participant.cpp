// A reader process killed with SIGKILL says nothing on its way out: its writers' peers must drop
// it on the participant lease (configs/qos.xml) within 2 s, so a KEEP_ALL writer stops keeping
// samples for it long before its history fills (20 s with Fast DDS's default lease).
#include <gtest/gtest.h>

#include <thread>

#include "grindid/dds/batches.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "support/logged_process.hpp"
#include "support/scratch_dir.hpp"
#include "test_domains.hpp"

namespace grindid::test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// The 2 s the design allows, plus room for a loaded 2-core machine (the lease timer fires on
// a middleware thread that may be late).
constexpr auto kDropBound = 2s + 1500ms;

TEST(DeadParticipant, AKilledReaderIsUnmatchedWithinTheLease) {
  dds::load_qos_profiles(dds::default_qos_file());
  const int domain = domains::kDeadParticipant;
  dds::Participant participant(dds::ParticipantOptions{domain});
  dds::TypedWriter<dds::ContactBatchMsg> samples(participant, dds::kSamplesWriterProfile);

  // The estimator's samples reader is the peer; it never sees a sample, it only has to exist.
  LoggedProcess reader(
      {GRINDID_ESTIMATOR_EXE, "--domain", std::to_string(domain), "--id", "lease-probe"},
      process_scratch_dir().file("lease_probe.log"));
  ASSERT_TRUE(samples.wait_for_readers(1, 20s)) << reader.log();
  // A little traffic first, so the peer is a live reliable reader, not only discovered.
  dds::ContactSampleMsg sample;
  sample.source_id("lease-test");
  for (std::uint64_t seq = 0; seq < 100; ++seq) {
    sample.seq(seq);
    ASSERT_TRUE(samples.write(dds::batch_of(sample)));
  }
  std::this_thread::sleep_for(300ms);

  reader.kill();
  const auto killed_at = Clock::now();
  ASSERT_TRUE(reader.wait(5s).has_value());
  while (samples.matched_readers() > 0 && Clock::now() - killed_at < 30s) {
    std::this_thread::sleep_for(10ms);
  }
  const auto dropped_after =
      std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - killed_at);
  clean_fastdds_shm();
  std::cout << "dead reader unmatched " << dropped_after.count() << " ms after SIGKILL\n";
  EXPECT_EQ(samples.matched_readers(), 0u);
  EXPECT_LE(dropped_after.count(), std::chrono::milliseconds(kDropBound).count())
      << "ms from SIGKILL until the writer dropped the dead reader";
}

}  // namespace
}  // namespace grindid::test
