#include "grindid/store/record_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "grindid/store/queries.hpp"
#include "grindid/store/schema.hpp"
#include "temp_db.hpp"

namespace grindid::store {
namespace {

SampleRow sample(const std::string& source, std::uint64_t seq) {
  SampleRow row;
  row.source_id = source;
  row.seq = seq;
  row.stamp_s = 0.001953125 * static_cast<double>(seq);
  row.penetration_m = 1.0e-3 + 1.0e-9 * static_cast<double>(seq);
  row.velocity_mps = -0.01;
  row.force_n = 20.5;
  row.power_setpoint_w = 1500.0;
  row.in_contact = seq % 2 == 0;
  row.utc_s = 1.8e9 + 0.001953125 * static_cast<double>(seq);
  return row;
}

EstimateRow estimate(const std::string& estimator, const std::string& source, std::uint64_t seq) {
  EstimateRow row;
  row.estimator_id = estimator;
  row.algorithm = "ukf";
  row.source_id = source;
  row.seq = seq;
  row.stamp_s = 0.5;
  row.stiffness = 1.64e4 + static_cast<double>(seq);
  row.damping = 222.2;
  row.exponent = 1.0;
  row.stiffness_sd = 10.0;
  row.damping_sd = 1.0;
  row.exponent_sd = 0.0;
  row.predicted_force_n = 20.0;
  row.innovation_n = 0.5;
  row.nis = 0.25;
  row.flags = 1u | 16u;
  row.update_ns = 12345;
  return row;
}

std::int64_t scalar(Database& db, const std::string& sql) {
  auto statement = db.prepare(sql);
  EXPECT_TRUE(statement.step());
  return statement.column_int64(0);
}

TEST(RecordWriter, StoresRowsAndReadsThemBackExactly) {
  testing::TempDb temp;
  const auto in = estimate("ukf-1", "sim-1", 7);
  {
    RecordWriter writer(temp.path(), RunStart{42, "host-a", "logger.yaml"});
    writer.add(sample("sim-1", 7));
    writer.add(in);
    writer.close();
  }
  Database db(temp.path(), Database::Mode::kReadOnly);
  const auto samples = read_samples(db);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].seq, 7u);
  EXPECT_EQ(samples[0].penetration_m, sample("sim-1", 7).penetration_m);  // bitwise
  EXPECT_FALSE(samples[0].in_contact);
  EXPECT_EQ(samples[0].utc_s, sample("sim-1", 7).utc_s);
  const auto estimates = read_estimates(db);
  ASSERT_EQ(estimates.size(), 1u);
  const auto& out = estimates[0];
  EXPECT_EQ(out.estimator_id, in.estimator_id);
  EXPECT_EQ(out.algorithm, in.algorithm);
  EXPECT_EQ(out.stiffness, in.stiffness);
  EXPECT_EQ(out.nis, in.nis);
  EXPECT_EQ(out.flags, in.flags);
  EXPECT_EQ(out.update_ns, in.update_ns);
  EXPECT_EQ(out.exponent_sd, 0.0);
}

TEST(RecordWriter, IgnoresAndCountsDuplicates) {
  testing::TempDb temp;
  std::vector<Duplicate> reported;
  RecordWriter writer(temp.path(), RunStart{}, WriterOptions{},
                      [&](const Duplicate& d) { reported.push_back(d); });
  for (std::uint64_t seq = 0; seq < 10; ++seq) writer.add(sample("sim-1", seq));
  writer.add(sample("sim-1", 3));
  writer.add(sample("sim-2", 3));  // another source: not a duplicate
  writer.add(estimate("ukf-1", "sim-1", 3));
  writer.add(estimate("ukf-1", "sim-1", 3));
  writer.add(estimate("rls-1", "sim-1", 3));
  TruthRow truth;
  truth.source_id = "sim-1";
  truth.seq_begin = 100;
  writer.add(truth);
  writer.add(truth);
  writer.close();

  EXPECT_EQ(writer.counters().samples_stored, 11u);
  EXPECT_EQ(writer.counters().sample_duplicates, 1u);
  EXPECT_EQ(writer.counters().estimates_stored, 2u);
  EXPECT_EQ(writer.counters().estimate_duplicates, 1u);
  EXPECT_EQ(writer.counters().truth_stored, 1u);
  EXPECT_EQ(writer.counters().truth_duplicates, 1u);
  EXPECT_EQ(writer.counters().duplicates(), 3u);
  ASSERT_EQ(reported.size(), 3u);
  EXPECT_EQ(reported[0].table, "samples");
  EXPECT_EQ(reported[0].key, "source_id=sim-1 epoch=0 seq=3");
  EXPECT_EQ(reported[1].table, "estimates");
  EXPECT_EQ(reported[2].table, "truth");
  EXPECT_EQ(reported[2].total, 3u);

  Database db(temp.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(count_samples(db), 11);
  EXPECT_EQ(count_estimates(db), 2);
  const auto run = find_run(db, writer.run_id());
  ASSERT_TRUE(run);
  EXPECT_EQ(run->duplicates_ignored, 3);
}

TEST(RecordWriter, StoresNanAsNull) {
  testing::TempDb temp;
  {
    RecordWriter writer(temp.path(), RunStart{});
    auto row = sample("sim-1", 0);
    row.power_setpoint_w = std::nan("");
    row.velocity_mps = INFINITY;
    writer.add(row);
    auto e = estimate("rls-1", "sim-1", 0);
    e.nis = std::nan("");
    writer.add(e);
  }
  Database db(temp.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(scalar(db, "SELECT COUNT(*) FROM samples WHERE power_setpoint_w IS NULL"), 1);
  EXPECT_EQ(scalar(db, "SELECT COUNT(*) FROM samples WHERE velocity_mps IS NULL"), 1);
  EXPECT_EQ(scalar(db, "SELECT COUNT(*) FROM samples WHERE force_n IS NULL"), 0);
  EXPECT_EQ(scalar(db, "SELECT COUNT(*) FROM estimates WHERE nis IS NULL"), 1);
  const auto samples = read_samples(db);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_TRUE(std::isnan(samples[0].power_setpoint_w));
  EXPECT_EQ(samples[0].force_n, 20.5);
}

TEST(RecordWriter, StoresStatusCountersIncludingReopened) {
  testing::TempDb temp;
  StatusRow with;
  with.estimator_id = "rls-1";
  with.algorithm = "rls";
  with.updates = 900;
  with.skipped = 80;
  with.rejected = 7;
  with.repaired = 2;
  with.reopened = 5;
  with.samples_received = 989;
  with.config_summary = "rls (n fixed = 1)";
  with.finished = true;
  StatusRow without = with;  // as read from a database recorded before the column existed
  without.estimator_id = "rls-2";
  without.reopened.reset();
  {
    RecordWriter writer(temp.path(), RunStart{});
    writer.add(with);
    writer.add(without);
    writer.close();
  }
  Database db(temp.path(), Database::Mode::kReadOnly);
  const auto rows = read_status(db);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].estimator_id, "rls-1");
  EXPECT_EQ(rows[0].updates, 900u);
  EXPECT_EQ(rows[0].repaired, 2u);
  ASSERT_TRUE(rows[0].reopened);
  EXPECT_EQ(*rows[0].reopened, 5u);
  EXPECT_EQ(rows[0].samples_received, 989u);
  EXPECT_TRUE(rows[0].finished);
  EXPECT_FALSE(rows[1].reopened);  // no value, not a count of 0
}

SourceStatusRow source_state(const std::string& source, const std::string& state,
                             const std::string& origin) {
  SourceStatusRow row;
  row.source_id = source;
  row.source_kind = "sim";
  row.state = state;
  row.origin = origin;
  return row;
}

TEST(RecordWriter, StoresTheSourceStatusHistoryAndTellsATruncatedStream) {
  testing::TempDb temp;
  {
    RecordWriter writer(temp.path(), RunStart{});
    auto running = source_state("cut", "running", "status");
    running.samples_published = 0;
    writer.add(running);
    auto silent = source_state("cut", "silent", "watchdog");
    silent.samples_published = 1200;
    silent.quiet_s = 0.85;
    writer.add(silent);
    writer.add(source_state("cut", "lost", "watchdog"));
    writer.add(source_state("done", "running", "status"));
    writer.add(source_state("done", "silent", "watchdog"));
    writer.add(source_state("done", "running", "watchdog"));  // it resumed
    writer.add(source_state("done", "finished", "status"));
    writer.close();
    EXPECT_EQ(writer.counters().source_status_stored, 7u);
  }
  Database db(temp.path(), Database::Mode::kReadOnly);
  const auto rows = read_source_status(db, RowFilter{std::nullopt, std::string("cut"), {}, {}});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].state, "running");
  EXPECT_EQ(rows[0].origin, "status");
  ASSERT_TRUE(rows[0].samples_published);
  EXPECT_EQ(*rows[0].samples_published, 0u);
  EXPECT_TRUE(std::isnan(rows[0].quiet_s));
  EXPECT_EQ(rows[1].state, "silent");
  EXPECT_DOUBLE_EQ(rows[1].quiet_s, 0.85);
  EXPECT_FALSE(rows[2].samples_published);
  EXPECT_FALSE(rows[2].received_utc.empty());  // stamped on arrival
  const auto truncated = truncated_sources(db);
  ASSERT_EQ(truncated.size(), 1u);
  EXPECT_EQ(truncated[0].source_id, "cut");
  EXPECT_EQ(truncated[0].state, "lost");
  EXPECT_EQ(describe_truncation(truncated[0]),
            "stream cut off: the source went lost without FINISHED");
  EXPECT_EQ(describe_truncation(rows[1]),
            "stream cut off: the source went silent without FINISHED (1200 published by its last "
            "status)");
}

TEST(RecordWriter, OpensAndClosesARunRow) {
  testing::TempDb temp;
  RecordWriter writer(temp.path(), RunStart{7, "", "cfg text"});
  writer.add(sample("sim-1", 0));
  writer.add(estimate("ukf-1", "sim-1", 0));
  writer.add(StatusRow{});
  {
    Database db(temp.path(), Database::Mode::kReadOnly);
    const auto open = find_run(db, writer.run_id());
    ASSERT_TRUE(open);
    EXPECT_FALSE(open->ended_utc);  // still recording
    EXPECT_FALSE(open->samples_stored);
    EXPECT_EQ(open->domain_id, 7);
    EXPECT_FALSE(open->host.empty());
    EXPECT_EQ(open->logger_config, "cfg text");
    EXPECT_EQ(open->started_utc.size(), 24u) << open->started_utc;
  }
  writer.close();
  writer.close();  // idempotent
  Database db(temp.path(), Database::Mode::kReadOnly);
  const auto closed = find_run(db, writer.run_id());
  ASSERT_TRUE(closed);
  ASSERT_TRUE(closed->ended_utc);
  EXPECT_GE(*closed->ended_utc, closed->started_utc);
  EXPECT_EQ(closed->samples_stored, 1);
  EXPECT_EQ(closed->estimates_stored, 1);
  EXPECT_EQ(closed->duplicates_ignored, 0);
  EXPECT_THROW(writer.add(sample("sim-1", 1)), StoreError);
}

TEST(RecordWriter, ARunLeftOpenIsClosedAsCrashedByTheNextWriter) {
  testing::TempDb temp;
  std::int64_t crashed_run = 0;
  {
    // A recorder that died: its committed rows are in the file, its run row is still open.
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    create_schema(db);
    db.exec("INSERT INTO runs(started_utc) VALUES('2026-01-01T00:00:00.000Z')");
    crashed_run = db.last_insert_rowid();
    for (int seq = 0; seq < 4; ++seq) {
      db.exec("INSERT INTO samples(run_id, source_id, seq) VALUES(" + std::to_string(crashed_run) +
              ", 'sim-1', " + std::to_string(seq) + ")");
    }
    db.exec("INSERT INTO estimates(run_id, estimator_id, source_id, seq) VALUES(" +
            std::to_string(crashed_run) + ", 'ukf', 'sim-1', 0)");
  }
  {
    RecordWriter writer(temp.path(), RunStart{});
    EXPECT_EQ(writer.crashed_runs_closed(), 1);
    for (std::uint64_t seq = 2; seq < 6; ++seq) writer.add(sample("sim-1", seq));
    writer.close();
    EXPECT_EQ(writer.counters().samples_stored, 2u);
    EXPECT_EQ(writer.counters().sample_duplicates, 2u);
  }
  // A third writer finds nothing left open: the second run was stopped, not crashed.
  RecordWriter third(temp.path(), RunStart{});
  EXPECT_EQ(third.crashed_runs_closed(), 0);
  third.close();

  Database db(temp.path(), Database::Mode::kReadOnly);
  const auto runs = list_runs(db);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].run_id, crashed_run);
  EXPECT_EQ(runs[0].end_state, std::string(kRunCrashed));
  EXPECT_FALSE(runs[0].ended_utc);  // when it died is unknown
  EXPECT_EQ(runs[0].samples_stored, 4);
  EXPECT_EQ(runs[0].estimates_stored, 1);
  EXPECT_EQ(runs[1].end_state, std::string(kRunStopped));
  EXPECT_TRUE(runs[1].ended_utc);
  EXPECT_EQ(runs[1].samples_stored, 2);
  EXPECT_EQ(runs[2].end_state, std::string(kRunStopped));
  EXPECT_EQ(count_samples(db), 6);
}

TEST(RecordWriter, ReopeningAnExistingDatabaseAddsARun) {
  testing::TempDb temp;
  std::int64_t first_run = 0;
  {
    RecordWriter writer(temp.path(), RunStart{});
    first_run = writer.run_id();
    for (std::uint64_t seq = 0; seq < 5; ++seq) writer.add(sample("sim-1", seq));
  }
  RecordWriter writer(temp.path(), RunStart{});
  EXPECT_GT(writer.run_id(), first_run);
  for (std::uint64_t seq = 3; seq < 8; ++seq) writer.add(sample("sim-1", seq));
  writer.close();
  EXPECT_EQ(writer.counters().samples_stored, 3u);
  EXPECT_EQ(writer.counters().sample_duplicates, 2u);

  Database db(temp.path(), Database::Mode::kReadOnly);
  const auto runs = list_runs(db);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_TRUE(runs[0].ended_utc);  // the destructor closed the first run
  EXPECT_EQ(runs[0].samples_stored, 5);
  EXPECT_EQ(runs[1].samples_stored, 3);
  EXPECT_EQ(count_samples(db, RowFilter{first_run, {}, {}, {}}), 5);
  EXPECT_EQ(count_samples(db, RowFilter{writer.run_id(), {}, {}, {}}), 3);
}

TEST(RecordWriter, CommitsWhenABatchIsFull) {
  testing::TempDb temp;
  RecordWriter writer(temp.path(), RunStart{}, WriterOptions{4, std::chrono::hours(1)});
  Database reader(temp.path(), Database::Mode::kReadOnly);
  for (std::uint64_t seq = 0; seq < 3; ++seq) writer.add(sample("sim-1", seq));
  EXPECT_EQ(writer.pending_rows(), 3u);
  EXPECT_EQ(count_samples(reader), 0);  // not committed yet: another connection sees nothing
  writer.add(sample("sim-1", 3));
  EXPECT_EQ(writer.pending_rows(), 0u);
  EXPECT_EQ(writer.counters().transactions, 1u);
  EXPECT_EQ(count_samples(reader), 4);
  writer.add(sample("sim-1", 4));
  EXPECT_EQ(count_samples(reader), 4);
  writer.flush();
  EXPECT_EQ(count_samples(reader), 5);
}

TEST(RecordWriter, CommitsWhenABatchIsOld) {
  testing::TempDb temp;
  RecordWriter writer(temp.path(), RunStart{},
                      WriterOptions{1000000, std::chrono::milliseconds(30)});
  Database reader(temp.path(), Database::Mode::kReadOnly);
  writer.add(sample("sim-1", 0));
  EXPECT_FALSE(writer.flush_if_due());
  EXPECT_EQ(count_samples(reader), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  EXPECT_TRUE(writer.flush_if_due());
  EXPECT_EQ(count_samples(reader), 1);
  EXPECT_FALSE(writer.flush_if_due());  // nothing pending
}

}  // namespace
}  // namespace grindid::store
