// The estimate_skips table: skipped runs stored and read back field for field, a resent run
// stored once and counted as a duplicate, counted in the run row (closed and crashed runs), the
// answered count (estimates plus the samples of the runs), and a file of the previous schema (no
// estimate_skips, no runs.skips_stored) read as having none and migrated when a recorder opens it.
#include <gtest/gtest.h>

#include "grindid/store/database.hpp"
#include "grindid/store/queries.hpp"
#include "grindid/store/record_writer.hpp"
#include "grindid/store/schema.hpp"
#include "grindid/store/store_reader.hpp"
#include "temp_db.hpp"

namespace grindid::store {
namespace {

constexpr std::uint64_t kEpoch = 1766250000123456ULL;

SkipRow skip(const std::string& estimator, std::uint64_t first_seq, std::uint64_t count) {
  SkipRow k;
  k.estimator_id = estimator;
  k.algorithm = estimator.substr(0, 3);
  k.source_id = "sim-3";
  k.epoch = kEpoch;
  k.first_seq = first_seq;
  k.count = count;
  k.flags = 0x2u;
  return k;
}

EstimateRow estimate(const std::string& estimator, std::uint64_t seq) {
  EstimateRow e;
  e.estimator_id = estimator;
  e.algorithm = estimator.substr(0, 3);
  e.source_id = "sim-3";
  e.epoch = kEpoch;
  e.seq = seq;
  return e;
}

TEST(EstimateSkips, AreStoredAndReadBackFieldForFieldAndCountAsAnswers) {
  testing::TempDb temp;
  std::int64_t run_id = 0;
  {
    RecordWriter writer(temp.path(), RunStart{});
    writer.add(skip("ukf-1", 0, 100));
    writer.add(estimate("ukf-1", 100));
    writer.add(estimate("ukf-1", 101));
    writer.add(skip("ukf-1", 102, 7));
    writer.add(skip("rls-1", 0, 109));
    writer.close();
    run_id = writer.run_id();
    EXPECT_EQ(writer.counters().skips_stored, 3u);
  }
  const auto db = open_store_reader(temp.path());
  RowFilter filter;
  filter.run_id = run_id;
  const auto rows = db->read_skips(filter);
  ASSERT_EQ(rows.size(), 3u);
  // Ordered by estimator, stream, first seq.
  EXPECT_EQ(rows[0].estimator_id, "rls-1");
  const SkipRow& first = rows[1];
  EXPECT_EQ(first.run_id, run_id);
  EXPECT_EQ(first.estimator_id, "ukf-1");
  EXPECT_EQ(first.algorithm, "ukf");
  EXPECT_EQ(first.source_id, "sim-3");
  EXPECT_EQ(first.epoch, kEpoch);
  EXPECT_EQ(first.first_seq, 0u);
  EXPECT_EQ(first.count, 100u);
  EXPECT_EQ(first.flags, 0x2u);
  EXPECT_EQ(rows[2].first_seq, 102u);
  EXPECT_EQ(db->find_run(run_id)->skips_stored, 3);

  filter.estimator_id = "ukf-1";
  EXPECT_EQ(db->read_skips(filter).size(), 2u);
  EXPECT_EQ(db->count_estimates(filter), 2);
  EXPECT_EQ(db->count_skipped_samples(filter), 107);
  EXPECT_EQ(db->count_answered(filter), 109);  // every sample 0..108
  Database sqlite(temp.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(count_answered(sqlite, filter), 109);
  filter.epoch = kEpoch + 1;
  EXPECT_EQ(db->count_answered(filter), 0);

  // Per estimator, the samples skipped as runs; rls-1 has skip rows only.
  const auto estimators = db->list_estimators({});
  ASSERT_EQ(estimators.size(), 2u);
  EXPECT_EQ(estimators[0].estimator_id, "rls-1");
  EXPECT_EQ(estimators[0].estimates, 0);
  EXPECT_EQ(estimators[0].skipped_samples, 109);
  EXPECT_EQ(estimators[1].estimator_id, "ukf-1");
  EXPECT_EQ(estimators[1].estimates, 2);
  EXPECT_EQ(estimators[1].skipped_samples, 107);
}

TEST(EstimateSkips, AResentRunIsStoredOnceAndCountedAsADuplicate) {
  testing::TempDb temp;
  {
    RecordWriter writer(temp.path(), RunStart{});
    writer.add(skip("ukf-1", 0, 100));
    writer.close();
  }
  // A restarted logger hearing the estimator's TRANSIENT_LOCAL history again.
  std::vector<Duplicate> reported;
  RecordWriter writer(temp.path(), RunStart{}, {},
                      [&](const Duplicate& d) { reported.push_back(d); });
  writer.add(skip("ukf-1", 0, 100));
  writer.add(skip("rls-1", 0, 100));  // another estimator's: no duplicate
  writer.close();
  EXPECT_EQ(writer.counters().skips_stored, 1u);
  EXPECT_EQ(writer.counters().skip_duplicates, 1u);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].table, "estimate_skips");
  EXPECT_NE(reported[0].key.find("estimator_id=ukf-1"), std::string::npos) << reported[0].key;
  EXPECT_NE(reported[0].key.find("first_seq=0"), std::string::npos) << reported[0].key;
  Database db(temp.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(read_skips(db).size(), 2u);
  const auto run = find_run(db, writer.run_id());
  EXPECT_EQ(run->skips_stored, 1);
  EXPECT_EQ(run->duplicates_ignored, 1);
}

TEST(EstimateSkips, RunsOfARestartedEstimatorThatOverlapCountTheirSamplesOnce) {
  testing::TempDb temp;
  {
    RecordWriter writer(temp.path(), RunStart{});
    writer.add(skip("ukf-1", 0, 100));
    // Resumed from a checkpoint at seq 39: the rest of the run again, and on beyond it.
    writer.add(skip("ukf-1", 40, 80));
    writer.add(skip("rls-1", 50, 10));
    // ... or from the same first seq in a longer run (its batches cut elsewhere): not a duplicate.
    writer.add(skip("rls-1", 50, 20));
    writer.close();
    EXPECT_EQ(writer.counters().skips_stored, 4u);
    EXPECT_EQ(writer.counters().skip_duplicates, 0u);
  }
  Database db(temp.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(count_skipped_samples(db), 140);  // ukf-1 0..119, rls-1 50..69
  RowFilter filter;
  filter.estimator_id = "ukf-1";
  EXPECT_EQ(count_answered(db, filter), 120);
  const auto estimators = list_estimators(db);
  ASSERT_EQ(estimators.size(), 2u);
  EXPECT_EQ(estimators[1].skipped_samples, 120);
  const auto held = skipped_estimates({estimate("ukf-1", 120)}, read_skips(db, filter));
  ASSERT_EQ(held.size(), 120u);
  EXPECT_EQ(held.front().seq, 0u);
  EXPECT_EQ(held.back().seq, 119u);
}

TEST(EstimateSkips, ARunLeftOpenIsClosedWithTheSkipsItCommitted) {
  testing::TempDb temp;
  {
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    create_schema(db);
    db.exec("INSERT INTO runs(started_utc) VALUES('2026-01-01T00:00:00.000Z')");
    db.exec(
        "INSERT INTO estimate_skips(run_id, estimator_id, source_id, first_seq, count) VALUES"
        "(1, 'ukf', 'sim-1', 0, 10), (1, 'ukf', 'sim-1', 20, 5)");
  }
  RecordWriter next(temp.path(), RunStart{});
  EXPECT_EQ(next.crashed_runs_closed(), 1);
  next.close();
  Database db(temp.path(), Database::Mode::kReadOnly);
  const auto runs = list_runs(db);
  EXPECT_EQ(runs.at(0).end_state, std::string(kRunCrashed));
  EXPECT_EQ(runs.at(0).skips_stored, 2);
  EXPECT_EQ(runs.at(1).skips_stored, 0);
}

TEST(EstimateSkips, AFileOfThePreviousSchemaReadsAsNoneAndGainsTheTableWhenRecordedInto) {
  testing::TempDb temp;
  {
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    create_schema(db);
    db.exec("DROP TABLE estimate_skips");
    db.exec("ALTER TABLE runs DROP COLUMN skips_stored");
    db.exec(
        "INSERT INTO runs(started_utc, ended_utc, samples_stored, end_state, advisories_stored) "
        "VALUES('2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z', 5, 'stopped', 0)");
  }
  {
    const auto db = open_store_reader(temp.path());
    EXPECT_TRUE(db->read_skips({}).empty());
    EXPECT_EQ(db->count_skipped_samples({}), 0);
    const auto runs = db->list_runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].advisories_stored, 0);
    EXPECT_FALSE(runs[0].skips_stored.has_value());
  }
  {
    RecordWriter writer(temp.path(), RunStart{});
    writer.add(skip("ukf-1", 0, 100));
    writer.close();
  }
  Database db(temp.path(), Database::Mode::kReadOnly);
  check_schema(db);  // every table in the current layout
  const auto runs = list_runs(db);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_FALSE(runs[0].skips_stored.has_value());  // the old run: not counted then
  EXPECT_EQ(runs[1].skips_stored, 1);
  EXPECT_EQ(count_skipped_samples(db), 100);
}

}  // namespace
}  // namespace grindid::store
