// A hostile publisher on the domain (another participant, built here from the project's own
// types, as a foreign tool would be from idl/) joins a real-time run and, under the real
// source's id and epoch:
//  - publishes NaN samples with the seqs the real source is about to use (stored first, they
//    used to win over the real rows: INSERT OR IGNORE keeps the first),
//  - publishes a sample with seq UINT64_MAX (it used to wrap the gap count and be stored as -1),
//  - publishes FINISHED with samples_published 100 (it used to end the estimators mid-run).
// The database must hold exactly the real stream, the estimator must answer all of it and end
// only at the real FINISHED, and both must say they refused something.
#include <cmath>
#include <csignal>
#include <limits>
#include <optional>
#include <thread>

#include "db_checks.hpp"
#include "grindid/dds/batch_readers.hpp"
#include "grindid/dds/batches.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/topics.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "pipeline_fixture.hpp"
#include "stop_timing.hpp"

namespace grindid::faults_test {
namespace {

using namespace std::chrono_literals;
using pipeline_test::number_after;
using pipeline_test::PipelineTest;

TEST_F(PipelineTest, AHostilePublisherCanNeitherForgeRowsNorEndTheStream) {
  constexpr int kDomain = 177;
  const std::string source = "sim-7";
  const auto expected = short_sim_samples();
  const auto db_path = scratch("hostile.db");

  dds::load_qos_profiles(dds::default_qos_file());
  dds::Participant hostile(dds::ParticipantOptions{kDomain, dds::kParticipantProfile, "hostile"});
  // The hostile side listens first, to learn the stream's epoch and where it stands.
  std::optional<std::uint64_t> epoch;
  std::uint64_t last_real_seq = 0;
  dds::ContactSampleReader spy(hostile, dds::kSamplesReaderProfile);
  dds::TypedWriter<dds::ContactBatchMsg> forged_samples(hostile, dds::kSamplesWriterProfile);
  dds::TypedWriter<dds::SourceStatusMsg> forged_status(hostile, dds::kSourceStatusWriterProfile);

  auto& logger = start_logger(kDomain, db_path);
  auto& ukf = start_estimator(kDomain, "estimator_ukf.yaml");
  // The logger, the estimator and the spy.
  auto& acquisition = start_sim(kDomain, 3, "1");

  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (last_real_seq < 300 && std::chrono::steady_clock::now() < deadline) {
    spy.take([&](const dds::ContactSampleMsg& m, const auto&) {
      if (m.source_id().to_string() != source) return;
      epoch = m.epoch();
      last_real_seq = std::max<std::uint64_t>(last_real_seq, m.seq());
    });
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_TRUE(epoch.has_value()) << "the spy heard nothing of " << source;
  ASSERT_GE(last_real_seq, 300u);
  ASSERT_LT(last_real_seq + 800, expected) << "the stream is nearly over: nothing left to forge";

  dds::ContactSampleMsg forged;
  forged.source_id(source);
  forged.epoch(*epoch);
  forged.penetration_m(1e-3);
  forged.velocity_mps(0.0);
  forged.force_n(std::numeric_limits<double>::quiet_NaN());
  forged.power_setpoint_w(500.0);
  forged.in_contact(true);
  // Seqs the real source will publish in 0.2-1.2 s.
  for (std::uint64_t seq = last_real_seq + 100; seq < last_real_seq + 600; ++seq) {
    forged.seq(seq);
    forged.stamp_s(static_cast<double>(seq) / 512.0);
    ASSERT_TRUE(forged_samples.write(dds::batch_of(forged)));
  }
  forged.seq(std::numeric_limits<std::uint64_t>::max());
  ASSERT_TRUE(forged_samples.write(dds::batch_of(forged)));
  dds::SourceStatusMsg finished;
  finished.source_id(source);
  finished.source_kind("sim");
  finished.epoch(*epoch);
  finished.state(dds::msg::SOURCE_FINISHED);
  finished.samples_published(100);
  forged_status.write(finished);

  // The estimator ends at the real FINISHED, not at the forged one.
  EXPECT_EQ(acquisition.wait_or_kill(60s), 0) << acquisition.log();
  EXPECT_EQ(ukf.wait_or_kill(60s), 0) << ukf.log();
  const auto ukf_log = ukf.log();
  EXPECT_EQ(number_after(ukf_log, "stream complete sim-7: "), static_cast<long long>(expected))
      << ukf_log;
  EXPECT_NE(ukf_log.find("refused"), std::string::npos) << ukf_log;

  EXPECT_TRUE(wait_for_recorded_samples(db_path, static_cast<std::int64_t>(expected), 20s));
  EXPECT_TRUE(exited_cleanly_in_time(stop_and_time(logger, SIGTERM))) << "the logger";
  const auto logger_log = logger.log();
  EXPECT_NE(logger_log.find("refused"), std::string::npos) << logger_log;

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto seqs = pipeline_test::sample_seqs(db, source);
  EXPECT_EQ(seqs.size(), expected) << "forged rows stored, or real ones dropped";
  ASSERT_FALSE(seqs.empty());
  EXPECT_EQ(seqs.front(), 0u);
  EXPECT_EQ(seqs.back(), expected - 1);
  EXPECT_TRUE(pipeline_test::contiguous(seqs));
  const auto count = [&db](const std::string& sql) {
    auto query = db.prepare(sql);
    return query.step() ? query.column_int64(0) : -1;
  };
  // The store binds NaN as NULL; no real sample has a NULL force.
  EXPECT_EQ(count("SELECT count(*) FROM samples WHERE force_n IS NULL"), 0)
      << "a NaN force was stored";
  EXPECT_EQ(count("SELECT count(*) FROM source_status WHERE samples_published = 100"), 0)
      << "the forged FINISHED was recorded";
  EXPECT_EQ(pipeline_test::unanswered_in_contact(db, "ukf", source), 0);
}

}  // namespace
}  // namespace grindid::faults_test
