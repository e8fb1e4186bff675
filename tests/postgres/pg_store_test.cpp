// The PostgreSQL store against a real server the test binary starts itself (support/pg_server.hpp):
// the same rows as from SQLite, several recorders in one database, a server restart mid-run, and
// clear errors at start.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "grindid/store/record_writer.hpp"
#include "grindid/store/store_reader.hpp"
#include "support/pg_server.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::store {
namespace {

using namespace std::chrono_literals;

std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

SampleRow sample(const std::string& source, std::uint64_t seq, bool in_contact) {
  SampleRow s;
  s.source_id = source;
  s.epoch = 1766250000123456ULL;
  s.seq = seq;
  s.stamp_s = 0.0005 * static_cast<double>(seq);
  s.penetration_m = in_contact ? 1e-4 * static_cast<double>(seq % 7) : kMissing;
  s.velocity_mps = -0.01;
  s.force_n = 20.0 + 1.0 / 3.0;
  s.power_setpoint_w = 500;
  s.in_contact = in_contact;
  s.utc_s = 1766250000.000123 + static_cast<double>(seq) * 0.0005;
  return s;
}

EstimateRow estimate(const std::string& estimator, const std::string& source, std::uint64_t seq) {
  EstimateRow e;
  e.estimator_id = estimator;
  e.algorithm = estimator == "ukf" ? "ukf" : "rls";
  e.source_id = source;
  e.epoch = 1766250000123456ULL;
  e.seq = seq;
  e.stamp_s = 0.0005 * static_cast<double>(seq);
  e.stiffness = 1.64e4 + static_cast<double>(seq);
  e.damping = 222.2;
  e.exponent = 1.0;
  e.stiffness_sd = seq % 2 ? kMissing : 12.5;
  e.nis = 0.7;
  e.flags = 3;
  e.update_ns = 4100;
  return e;
}

// One recording with every table, NULLs, and a duplicate sample and estimate.
void record(RecordWriter& writer, const std::string& source) {
  for (std::uint64_t seq = 0; seq < 600; ++seq) {
    writer.add(sample(source, seq, seq >= 100 && seq < 500));
    writer.add(estimate("ukf", source, seq));
    writer.add(estimate("rls", source, seq));
  }
  writer.add(sample(source, 42, true));
  writer.add(estimate("ukf", source, 42));
  TruthRow truth;
  truth.source_id = source;
  truth.epoch = 1766250000123456ULL;
  truth.seq_begin = 100;
  truth.stamp_s = 0.05;
  truth.power_setpoint_w = 500;
  truth.stiffness = 1.64e4;
  truth.damping = 222.2;
  truth.exponent = 1.0;
  writer.add(truth);
  StatusRow status;
  status.received_utc = "2026-12-20T10:00:00.000Z";
  status.estimator_id = "ukf";
  status.algorithm = "ukf";
  status.updates = 600;
  status.samples_received = 600;
  status.config_summary = "q=1e-3";
  status.finished = true;
  status.reopened = 2;
  writer.add(status);
  status.estimator_id = "rls";
  status.reopened.reset();
  writer.add(status);
  SourceStatusRow state;
  state.received_utc = "2026-12-20T10:00:01.000Z";
  state.source_id = source;
  state.epoch = 1766250000123456ULL;
  state.source_kind = "sim";
  state.state = "running";
  state.origin = "status";
  state.samples_published = 0;
  writer.add(state);
  state.state = "lost";
  state.origin = "watchdog";
  state.quiet_s = 2.5;
  state.queue_overflows = 1;
  writer.add(state);
  // Advisories: about the source and about an estimator, a NULL value, one resent (a duplicate),
  // and sample times whose decimal text is long (the key must still match exactly).
  AdvisoryRow advisory;
  advisory.source_id = source;
  advisory.epoch = 1766250000123456ULL;
  advisory.stamp_s = 0.05 + 1.0 / 3.0;
  advisory.severity = "warning";
  advisory.code = "power_above_limit";
  advisory.message = "power 2500 W above the\tlimit";
  advisory.value = 2500;
  advisory.reference = 0;
  advisory.limit = 2000;
  writer.add(advisory);
  writer.add(advisory);
  advisory.estimator_id = "ukf";
  advisory.code = "stiffness_drift";
  advisory.severity = "alarm";
  advisory.stamp_s = 1e-7 / 3.0;
  advisory.value = kMissing;
  writer.add(advisory);
  // Skipped runs of a third estimator, one resent (a duplicate).
  SkipRow skip;
  skip.estimator_id = "kf";
  skip.algorithm = "kf";
  skip.source_id = source;
  skip.epoch = 1766250000123456ULL;
  skip.first_seq = 0;
  skip.count = 100;
  skip.flags = 2;
  writer.add(skip);
  writer.add(skip);
  skip.first_seq = 500;
  skip.count = 100;
  writer.add(skip);
}

// Every query's answer as text, all columns, doubles exactly; runs without their clock times.
std::string dump(StoreReader& db) {
  std::string text;
  for (const auto& r : db.list_runs()) {
    text += "run " + std::to_string(r.run_id) + " " + r.host + " " + r.logger_config + " " +
            std::to_string(r.samples_stored.value_or(-1)) + " " +
            std::to_string(r.estimates_stored.value_or(-1)) + " " +
            std::to_string(r.duplicates_ignored.value_or(-1)) + " " + r.end_state.value_or("-") +
            " " + std::to_string(r.domain_id.value_or(-1)) + " " +
            std::to_string(r.advisories_stored.value_or(-1)) + " " +
            std::to_string(r.skips_stored.value_or(-1)) + "\n";
  }
  const RowFilter all;
  for (const auto& a : db.read_advisories(all)) {
    text += "advisory " + std::to_string(a.run_id) + " " + a.source_id + " " +
            std::to_string(a.epoch) + " " + a.estimator_id + " " + number(a.stamp_s) + " " +
            a.severity + " " + a.code + " " + a.message + " " + number(a.value) + " " +
            number(a.reference) + " " + number(a.limit) + "\n";
  }
  for (const auto& k : db.read_skips(all)) {
    text += "skip " + std::to_string(k.run_id) + " " + k.estimator_id + " " + k.algorithm + " " +
            k.source_id + " " + std::to_string(k.epoch) + " " + std::to_string(k.first_seq) + " " +
            std::to_string(k.count) + " " + std::to_string(k.flags) + "\n";
  }
  for (const auto& s : db.read_samples(all)) {
    text += "sample " + s.source_id + " " + std::to_string(s.epoch) + " " + std::to_string(s.seq) +
            " " + number(s.stamp_s) + " " + number(s.penetration_m) + " " + number(s.velocity_mps) +
            " " + number(s.force_n) + " " + number(s.power_setpoint_w) + " " +
            std::to_string(s.in_contact) + " " + number(s.utc_s) + "\n";
  }
  for (const auto& e : db.read_estimates(all)) {
    text += "estimate " + e.estimator_id + " " + e.algorithm + " " + e.source_id + " " +
            std::to_string(e.seq) + " " + number(e.stiffness) + " " + number(e.stiffness_sd) + " " +
            number(e.damping_sd) + " " + number(e.nis) + " " + std::to_string(e.flags) + " " +
            std::to_string(e.update_ns) + "\n";
  }
  for (const auto& s : db.read_status(all)) {
    text += "status " + s.received_utc + " " + s.estimator_id + " " + std::to_string(s.updates) +
            " " + s.config_summary + " " + std::to_string(s.finished) + " " +
            std::to_string(s.reopened.value_or(999)) + "\n";
  }
  for (const auto& t : db.read_truth(all)) {
    text += "truth " + t.source_id + " " + std::to_string(t.seq_begin) + " " + number(t.stiffness) +
            "\n";
  }
  for (const auto& s : db.read_source_status(all)) {
    text += "source_status " + s.state + " " + s.origin + " " +
            std::to_string(s.samples_published.value_or(999)) + " " + number(s.quiet_s) + " " +
            std::to_string(s.queue_overflows.value_or(999)) + "\n";
  }
  for (const auto& s : db.truncated_sources(all)) text += "truncated " + s.source_id + "\n";
  for (const auto& s : db.list_streams(all)) {
    text += "stream " + s.source_id + " " + std::to_string(s.epoch) + "\n";
  }
  for (const auto& e : db.list_estimators(all)) {
    text += "estimator " + e.estimator_id + " " + e.algorithm + " " + std::to_string(e.estimates) +
            " " + std::to_string(e.skipped_samples) + "\n";
  }
  for (const auto& p : db.read_estimate_series("ukf", "sim-7", 1, std::nullopt)) {
    text += "series " + std::to_string(p.estimate.seq) + " " + number(p.power_setpoint_w) + " " +
            std::to_string(p.in_contact) + std::to_string(p.has_sample) + "\n";
  }
  RowFilter filter;
  filter.source_id = "sim-7";
  filter.estimator_id = "rls";
  text += "counts " + std::to_string(db.count_samples(filter)) + " " +
          std::to_string(db.count_in_contact_samples(filter)) + " " +
          std::to_string(db.count_estimates(filter)) + "\n";
  filter.estimator_id = "kf";
  text += "answered " + std::to_string(db.count_skipped_samples(filter)) + " " +
          std::to_string(db.count_answered(filter)) + "\n";
  return text;
}

class PgStore : public ::testing::Test {
 protected:
  void SetUp() override {
    GRINDID_REQUIRE_PG();
    server_ = test::shared_pg_server();
    static int databases = 0;
    uri_ = server_->create_database("store_test_" + std::to_string(++databases));
  }

  test::PgTestServer* server_ = nullptr;
  std::string uri_;
};

TEST_F(PgStore, EveryQueryGivesTheSameRowsAsFromSqlite) {
  const test::ScratchDir dir("pg-store");
  const std::string file = dir.file("run.db");
  WriterCounters counted[2];
  int i = 0;
  for (const auto& target : {file, uri_}) {
    RecordWriter writer(target, RunStart{115, "cell-3", "logger.yaml"});
    record(writer, "sim-7");
    writer.close();
    counted[i++] = writer.counters();
  }
  EXPECT_EQ(counted[1].samples_stored, 600u);
  EXPECT_EQ(counted[1].sample_duplicates, 1u);
  EXPECT_EQ(counted[1].estimate_duplicates, 1u);
  EXPECT_EQ(counted[1].advisories_stored, 2u);
  EXPECT_EQ(counted[1].advisory_duplicates, 1u);
  EXPECT_EQ(counted[1].skips_stored, 2u);
  EXPECT_EQ(counted[1].skip_duplicates, 1u);
  EXPECT_EQ(counted[1].rows_stored(), counted[0].rows_stored());
  EXPECT_EQ(counted[1].duplicates(), counted[0].duplicates());

  const auto sqlite = open_store_reader(file);
  const auto pg = open_store_reader(uri_);
  EXPECT_EQ(pg->location(), uri_);
  const auto expected = dump(*sqlite);
  EXPECT_NE(expected.find("sample sim-7 1766250000123456 599"), std::string::npos);
  EXPECT_NE(expected.find("advisory 1 sim-7 1766250000123456 ukf "), std::string::npos) << expected;
  EXPECT_NE(expected.find("answered 200 200"), std::string::npos) << expected;
  EXPECT_EQ(dump(*pg), expected);
}

TEST_F(PgStore, AVersion1DatabaseReadsAsWithoutAdvisoriesAndGainsThemWhenRecordedInto) {
  {
    RecordWriter writer(uri_, RunStart{116, "cell-4", ""});
    writer.close();
  }
  // Back to version 1, as the release before the advisories left it.
  server_->psql(uri_,
                "DROP TABLE estimate_skips; ALTER TABLE runs DROP COLUMN skips_stored; "
                "DROP TABLE advisories; ALTER TABLE runs DROP COLUMN advisories_stored; "
                "DELETE FROM schema_version WHERE version >= 2;");
  {
    const auto db = open_store_reader(uri_);
    EXPECT_TRUE(db->read_advisories({}).empty());
    EXPECT_TRUE(db->read_skips({}).empty());
    ASSERT_EQ(db->list_runs().size(), 1u);
    EXPECT_FALSE(db->list_runs()[0].advisories_stored.has_value());
  }
  {
    RecordWriter writer(uri_, RunStart{116, "cell-4", ""});
    record(writer, "sim-9");
    writer.close();
  }
  const auto db = open_store_reader(uri_);
  const auto runs = db->list_runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_FALSE(runs[0].advisories_stored.has_value());
  EXPECT_EQ(runs[1].advisories_stored, 2);
  EXPECT_EQ(db->read_advisories({}).size(), 2u);
  EXPECT_EQ(runs[1].skips_stored, 2);
}

TEST_F(PgStore, AVersion2DatabaseReadsAsWithoutSkipsAndGainsThemWhenRecordedInto) {
  {
    RecordWriter writer(uri_, RunStart{117, "cell-5", ""});
    writer.close();
  }
  // Back to version 2, as the release before the estimate skips left it.
  server_->psql(uri_,
                "DROP TABLE estimate_skips; ALTER TABLE runs DROP COLUMN skips_stored; "
                "DELETE FROM schema_version WHERE version = 3;");
  {
    const auto db = open_store_reader(uri_);
    EXPECT_TRUE(db->read_skips({}).empty());
    EXPECT_EQ(db->count_skipped_samples({}), 0);
    ASSERT_EQ(db->list_runs().size(), 1u);
    EXPECT_EQ(db->list_runs()[0].advisories_stored, 0);
    EXPECT_FALSE(db->list_runs()[0].skips_stored.has_value());
  }
  {
    RecordWriter writer(uri_, RunStart{117, "cell-5", ""});
    record(writer, "sim-9");
    writer.close();
  }
  const auto db = open_store_reader(uri_);
  const auto runs = db->list_runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_FALSE(runs[0].skips_stored.has_value());
  EXPECT_EQ(runs[1].skips_stored, 2);
  EXPECT_EQ(db->count_skipped_samples({}), 200);
}

TEST_F(PgStore, TwoRecordersWriteIntoOneDatabaseAtOnce) {
  RecordWriter cell1(uri_, RunStart{111, "host-a", "cell1.yaml"});
  RecordWriter cell2(uri_, RunStart{112, "host-b", "cell2.yaml"});
  // A third recorder starting meanwhile leaves the two live runs alone.
  EXPECT_EQ(RecordWriter(uri_, RunStart{113, "host-c", ""}).crashed_runs_closed(), 0);
  std::thread second([&] { record(cell2, "sim-8"); });
  record(cell1, "sim-7");
  second.join();
  cell1.close();
  cell2.close();

  const auto db = open_store_reader(uri_);
  const auto runs = db->list_runs();
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].host, "host-a");
  EXPECT_EQ(runs[1].host, "host-b");
  for (const auto& run : runs) EXPECT_EQ(run.end_state, std::string(kRunStopped));
  for (const auto& [run_id, source] :
       {std::pair<std::int64_t, std::string>{runs[0].run_id, "sim-7"}, {runs[1].run_id, "sim-8"}}) {
    RowFilter filter;
    filter.run_id = run_id;
    const auto samples = db->read_samples(filter);
    ASSERT_EQ(samples.size(), 600u);
    for (const auto& s : samples) ASSERT_EQ(s.source_id, source);
    EXPECT_EQ(db->count_estimates(filter), 1200);
  }
  EXPECT_EQ(runs[0].duplicates_ignored, 4);  // a sample, an estimate, an advisory, a skip
}

TEST_F(PgStore, AServerRestartMidRunLosesNothing) {
  std::vector<StorageFault::Kind> faults;
  WriterOptions options;
  options.batch_rows = 200;
  options.retry_initial = 20ms;
  options.retry_max = 200ms;
  RecordWriter writer(uri_, RunStart{114, "", ""}, options, {},
                      [&](const StorageFault& f) { faults.push_back(f.kind); });
  std::uint64_t seq = 0;
  auto add_samples = [&](int count) {
    for (int i = 0; i < count; ++i) writer.add(sample("sim-7", seq++, true));
  };
  add_samples(1000);
  ASSERT_TRUE(writer.flush());
  server_->stop();
  add_samples(1000);  // batches fail while the server is down: kept in memory
  EXPECT_FALSE(writer.flush());
  EXPECT_TRUE(writer.failing());
  EXPECT_GT(writer.pending_rows(), 0u);
  server_->start();
  add_samples(1000);
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (writer.failing() && std::chrono::steady_clock::now() < deadline) {
    writer.flush_if_due();
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_FALSE(writer.failing()) << server_->log();
  writer.close();

  EXPECT_GT(writer.counters().failed_writes, 0u);
  EXPECT_EQ(writer.counters().rows_dropped(), 0u);
  ASSERT_FALSE(faults.empty());
  EXPECT_EQ(faults.front(), StorageFault::Kind::kWriteFailed);
  EXPECT_EQ(faults.back(), StorageFault::Kind::kRecovered);
  const auto db = open_store_reader(uri_);
  const auto samples = db->read_samples({});
  ASSERT_EQ(samples.size(), 3000u);
  for (std::uint64_t i = 0; i < samples.size(); ++i) ASSERT_EQ(samples[i].seq, i);
  EXPECT_EQ(db->list_runs().at(0).samples_stored, 3000);
}

std::string start_error(const std::string& uri) {
  try {
    RecordWriter writer(uri, RunStart{});
  } catch (const StoreError& error) {
    return error.what();
  }
  return "(started)";
}

TEST_F(PgStore, AWrongDatabaseOrUserOrAServerOutOfReachFailsAtStartSayingSo) {
  const std::string base = "postgresql://postgres@127.0.0.1:" + std::to_string(server_->port());
  const auto no_db = start_error(base + "/no_such_db");
  EXPECT_NE(no_db.find("cannot connect to PostgreSQL"), std::string::npos) << no_db;
  EXPECT_NE(no_db.find("no_such_db"), std::string::npos) << no_db;
  const auto no_user = start_error(
      "postgresql://intruder@127.0.0.1:" + std::to_string(server_->port()) + "/postgres");
  EXPECT_NE(no_user.find("intruder"), std::string::npos) << no_user;
  const auto away = start_error("postgresql://postgres@127.0.0.1:1/postgres");
  EXPECT_NE(away.find("postgresql://postgres@127.0.0.1:1/postgres: cannot connect"),
            std::string::npos)
      << away;
  EXPECT_THROW(open_store_reader(base + "/no_such_db"), StoreError);
}

}  // namespace
}  // namespace grindid::store
