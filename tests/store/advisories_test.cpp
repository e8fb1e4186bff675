// The advisories table: stored and read back field for field, a resent advisory stored once and
// counted as a duplicate, counted in the run row, and a file of the previous schema (no
// advisories table, no runs.advisories_stored) read as having none and migrated when a recorder
// opens it.
#include <gtest/gtest.h>

#include <cmath>

#include "grindid/store/database.hpp"
#include "grindid/store/queries.hpp"
#include "grindid/store/record_writer.hpp"
#include "grindid/store/schema.hpp"
#include "grindid/store/store_reader.hpp"
#include "temp_db.hpp"

namespace grindid::store {
namespace {

AdvisoryRow advisory(const std::string& code, double stamp_s, const std::string& estimator = "") {
  AdvisoryRow a;
  a.source_id = "sim-3";
  a.epoch = 1766250000123456ULL;
  a.estimator_id = estimator;
  a.stamp_s = stamp_s;
  a.severity = "warning";
  a.code = code;
  a.message = "power 2500 W above the 2000 W limit";
  a.value = 2500.0;
  a.reference = 0.0;
  a.limit = 2000.0;
  return a;
}

TEST(Advisories, AreStoredAndReadBackFieldForFieldOrderedBySampleTime) {
  testing::TempDb temp;
  AdvisoryRow drift = advisory("stiffness_drift", 7.0 + 1.0 / 3.0, "ukf-1");
  drift.severity = "alarm";
  drift.value = 1.9e4;
  drift.reference = 1.64e4;
  drift.limit = kMissing;  // stored as NULL, read back as NaN
  std::int64_t run_id = 0;
  {
    RecordWriter writer(temp.path(), RunStart{});
    writer.add(advisory("power_above_limit", 12.25));
    writer.add(drift);
    writer.close();
    run_id = writer.run_id();
    EXPECT_EQ(writer.counters().advisories_stored, 2u);
  }
  const auto db = open_store_reader(temp.path());
  RowFilter filter;
  filter.run_id = run_id;
  const auto rows = db->read_advisories(filter);
  ASSERT_EQ(rows.size(), 2u);
  const AdvisoryRow& first = rows[0];  // the earlier sample time first
  EXPECT_EQ(first.run_id, run_id);
  EXPECT_FALSE(first.received_utc.empty());
  EXPECT_EQ(first.source_id, "sim-3");
  EXPECT_EQ(first.epoch, 1766250000123456ULL);
  EXPECT_EQ(first.estimator_id, "ukf-1");
  EXPECT_EQ(first.stamp_s, 7.0 + 1.0 / 3.0);
  EXPECT_EQ(first.severity, "alarm");
  EXPECT_EQ(first.code, "stiffness_drift");
  EXPECT_EQ(first.message, drift.message);
  EXPECT_EQ(first.value, 1.9e4);
  EXPECT_EQ(first.reference, 1.64e4);
  EXPECT_TRUE(std::isnan(first.limit));
  EXPECT_EQ(rows[1].code, "power_above_limit");
  EXPECT_EQ(rows[1].estimator_id, "");
  EXPECT_EQ(rows[1].limit, 2000.0);
  EXPECT_EQ(db->find_run(run_id)->advisories_stored, 2);
  filter.source_id = "another";
  EXPECT_TRUE(db->read_advisories(filter).empty());
}

TEST(Advisories, AResentAdvisoryIsStoredOnceAndCountedAsADuplicate) {
  testing::TempDb temp;
  {
    RecordWriter writer(temp.path(), RunStart{});
    writer.add(advisory("power_above_limit", 12.25));
    writer.add(advisory("power_above_limit", 14.5));
    writer.close();
  }
  // A restarted logger hearing a restarted advisor's TRANSIENT_LOCAL history again.
  std::vector<Duplicate> reported;
  RecordWriter writer(temp.path(), RunStart{}, {},
                      [&](const Duplicate& d) { reported.push_back(d); });
  writer.add(advisory("power_above_limit", 12.25));
  writer.add(advisory("power_above_limit", 14.5));
  // The same rule at the same time about an estimator, or another rule: not duplicates.
  writer.add(advisory("power_above_limit", 14.5, "rls-1"));
  writer.add(advisory("fit_degraded", 14.5));
  writer.close();
  EXPECT_EQ(writer.counters().advisories_stored, 2u);
  EXPECT_EQ(writer.counters().advisory_duplicates, 2u);
  ASSERT_EQ(reported.size(), 2u);
  EXPECT_EQ(reported[0].table, "advisories");
  EXPECT_NE(reported[0].key.find("code=power_above_limit"), std::string::npos) << reported[0].key;
  Database db(temp.path(), Database::Mode::kReadOnly);
  EXPECT_EQ(read_advisories(db).size(), 4u);
  const auto run = find_run(db, writer.run_id());
  EXPECT_EQ(run->advisories_stored, 2);
  EXPECT_EQ(run->duplicates_ignored, 2);
}

TEST(Advisories, ARunLeftOpenIsClosedWithTheAdvisoriesItCommitted) {
  testing::TempDb temp;
  {
    // A recorder that died: its committed rows are in the file, its run row is still open.
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    create_schema(db);
    db.exec("INSERT INTO runs(started_utc) VALUES('2026-01-01T00:00:00.000Z')");
    db.exec(
        "INSERT INTO advisories(run_id, source_id, stamp_s, severity, code) VALUES"
        "(1, 'sim-1', 1.5, 'warning', 'power_above_limit'), (1, 'sim-1', 2.5, 'warning', "
        "'power_above_limit')");
  }
  RecordWriter next(temp.path(), RunStart{});
  EXPECT_EQ(next.crashed_runs_closed(), 1);
  next.close();
  Database db(temp.path(), Database::Mode::kReadOnly);
  const auto runs = list_runs(db);
  EXPECT_EQ(runs.at(0).end_state, std::string(kRunCrashed));
  EXPECT_EQ(runs.at(0).advisories_stored, 2);
  EXPECT_EQ(runs.at(1).advisories_stored, 0);
}

TEST(Advisories, CountsPerCodeAndSeverityAreSortedByCodeThenSeverity) {
  AdvisoryRow alarm = advisory("stiffness_drift", 3.0, "ukf-1");
  alarm.severity = "alarm";
  const std::vector<AdvisoryRow> rows = {advisory("stiffness_drift", 1.0, "ukf-1"), alarm,
                                         advisory("power_above_limit", 2.0),
                                         advisory("power_above_limit", 4.0)};
  const auto counts = count_advisories(rows);
  ASSERT_EQ(counts.size(), 3u);
  EXPECT_EQ(counts[0].code, "power_above_limit");
  EXPECT_EQ(counts[0].count, 2);
  EXPECT_EQ(counts[1].severity, "warning");  // warning before alarm
  EXPECT_EQ(counts[2].severity, "alarm");
  EXPECT_EQ(counts[2].count, 1);
  EXPECT_TRUE(count_advisories({}).empty());
}

// The file as the release before the advisories wrote it: every other table, no advisories table
// and no runs.advisories_stored, nor what came after them (the estimate skips; SQLite 3.35+ drops
// a column).
void make_previous_schema(const std::string& path) {
  Database db(path, Database::Mode::kReadWriteCreate);
  create_schema(db);
  db.exec("DROP TABLE estimate_skips");
  db.exec("ALTER TABLE runs DROP COLUMN skips_stored");
  db.exec("DROP TABLE advisories");
  db.exec("ALTER TABLE runs DROP COLUMN advisories_stored");
  db.exec(
      "INSERT INTO runs(started_utc, ended_utc, samples_stored, end_state) "
      "VALUES('2026-01-01T00:00:00.000Z', '2026-01-01T00:01:00.000Z', 5, 'stopped')");
}

TEST(Advisories, AFileOfThePreviousSchemaReadsAsNoneAndGainsTheTableWhenRecordedInto) {
  testing::TempDb temp;
  make_previous_schema(temp.path());
  {
    const auto db = open_store_reader(temp.path());
    EXPECT_TRUE(db->read_advisories({}).empty());
    const auto runs = db->list_runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].samples_stored, 5);
    EXPECT_FALSE(runs[0].advisories_stored.has_value());
  }
  {
    RecordWriter writer(temp.path(), RunStart{});
    writer.add(advisory("power_above_limit", 12.25));
    writer.close();
  }
  Database db(temp.path(), Database::Mode::kReadOnly);
  check_schema(db);  // every table in the current layout
  const auto runs = list_runs(db);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_FALSE(runs[0].advisories_stored.has_value());  // the old run: not counted then
  EXPECT_EQ(runs[0].end_state, std::string(kRunStopped));
  EXPECT_EQ(runs[1].advisories_stored, 1);
  ASSERT_EQ(read_advisories(db).size(), 1u);
  EXPECT_EQ(read_advisories(db)[0].run_id, runs[1].run_id);
}

}  // namespace
}  // namespace grindid::store
