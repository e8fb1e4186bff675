#include "grindid/store/schema.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "grindid/store/database.hpp"
#include "grindid/store/queries.hpp"
#include "temp_db.hpp"

namespace grindid::store {
namespace {

std::vector<std::string> columns_of(Database& db, const std::string& table) {
  auto info = db.prepare("PRAGMA table_info(" + table + ")");
  std::vector<std::string> names;
  while (info.step()) names.push_back(info.column_text(1));
  return names;
}

// A key as its set of columns: "source_id,epoch,seq" -> "epoch,seq,source_id". The contract
// is which columns are unique together, not the order the index compares them in.
std::string key_columns(const std::string& key) {
  std::vector<std::string> columns;
  std::stringstream in(key);
  for (std::string column; std::getline(in, column, ',');) columns.push_back(column);
  std::sort(columns.begin(), columns.end());
  std::string sorted;
  for (const auto& column : columns) sorted += (sorted.empty() ? "" : ",") + column;
  return sorted;
}

// The columns covered by each UNIQUE index (a WITHOUT ROWID table's primary key too) of a
// table, as key_columns.
std::vector<std::string> unique_keys_of(Database& db, const std::string& table) {
  auto list = db.prepare("PRAGMA index_list(" + table + ")");
  std::vector<std::string> keys;
  while (list.step()) {
    if (list.column_int64(2) == 0) continue;  // not unique
    auto info = db.prepare("PRAGMA index_info(" + list.column_text(1) + ")");
    std::string key;
    while (info.step()) key += (key.empty() ? "" : ",") + info.column_text(2);
    keys.push_back(key_columns(key));
  }
  return keys;
}

std::vector<std::string> keys(const std::string& key) {
  return {key_columns(key)};
}

TEST(Schema, CreatesTheContractTablesAndColumns) {
  testing::TempDb temp;
  Database db(temp.path(), Database::Mode::kReadWriteCreate);
  create_schema(db);
  EXPECT_EQ(columns_of(db, "samples"),
            (std::vector<std::string>{"run_id", "source_id", "epoch", "seq", "stamp_s",
                                      "penetration_m", "velocity_mps", "force_n",
                                      "power_setpoint_w", "in_contact", "utc_s"}));
  EXPECT_EQ(columns_of(db, "truth"),
            (std::vector<std::string>{"run_id", "source_id", "epoch", "seq_begin", "stamp_s",
                                      "power_setpoint_w", "stiffness", "damping", "exponent"}));
  for (const auto& [table, expected] : schema_columns()) {
    EXPECT_EQ(columns_of(db, table), expected) << table;
  }
  EXPECT_EQ(columns_of(db, "estimates").size(), 18u);
  EXPECT_EQ(columns_of(db, "status").size(), 12u);
  EXPECT_EQ(columns_of(db, "runs").size(), 12u);
  EXPECT_EQ(columns_of(db, "advisories").size(), 12u);
  EXPECT_EQ(columns_of(db, "estimate_skips").size(), 8u);
}

TEST(Schema, HasTheContractUniqueKeys) {
  testing::TempDb temp;
  Database db(temp.path(), Database::Mode::kReadWriteCreate);
  create_schema(db);
  EXPECT_EQ(unique_keys_of(db, "samples"), keys("source_id,epoch,seq"));
  EXPECT_EQ(unique_keys_of(db, "estimates"), keys("estimator_id,source_id,epoch,seq"));
  EXPECT_EQ(unique_keys_of(db, "truth"), keys("source_id,epoch,seq_begin"));
  EXPECT_EQ(unique_keys_of(db, "advisories"), keys("source_id,epoch,estimator_id,code,stamp_s"));
  EXPECT_EQ(unique_keys_of(db, "estimate_skips"),
            keys("estimator_id,source_id,epoch,first_seq,count"));
  EXPECT_TRUE(unique_keys_of(db, "status").empty());
}

TEST(Schema, UsesWriteAheadLogging) {
  testing::TempDb temp;
  Database db(temp.path(), Database::Mode::kReadWriteCreate);
  create_schema(db);
  auto mode = db.prepare("PRAGMA journal_mode");
  ASSERT_TRUE(mode.step());
  EXPECT_EQ(mode.column_text(0), "wal");
}

TEST(Schema, CreatingTwiceKeepsTheData) {
  testing::TempDb temp;
  {
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    create_schema(db);
    db.exec("INSERT INTO samples(run_id, source_id, seq) VALUES(1, 'a', 0)");
  }
  Database db(temp.path(), Database::Mode::kReadWriteCreate);
  create_schema(db);
  auto count = db.prepare("SELECT COUNT(*) FROM samples");
  ASSERT_TRUE(count.step());
  EXPECT_EQ(count.column_int64(0), 1);
}

TEST(Schema, ADatabaseWithoutUtcGetsTheColumnAndKeepsItsRows) {
  testing::TempDb temp;
  {
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    // The samples table as grindid wrote it before utc_s existed.
    db.exec(
        "CREATE TABLE samples(run_id INTEGER NOT NULL, source_id TEXT NOT NULL, seq INTEGER NOT "
        "NULL, stamp_s REAL, penetration_m REAL, velocity_mps REAL, force_n REAL, "
        "power_setpoint_w REAL, in_contact INTEGER, UNIQUE(source_id, seq))");
    db.exec("INSERT INTO samples(run_id, source_id, seq) VALUES(1, 'old', 0)");
  }
  Database db(temp.path(), Database::Mode::kReadWriteCreate);
  create_schema(db);
  EXPECT_EQ(columns_of(db, "samples").back(), "utc_s");
  auto old = db.prepare("SELECT source_id, utc_s FROM samples");
  ASSERT_TRUE(old.step());
  EXPECT_EQ(old.column_text(0), "old");
  EXPECT_TRUE(std::isnan(old.column_double(1)));
}

TEST(Schema, AStatusTableWithoutReopenedGetsTheColumnAndKeepsItsRows) {
  testing::TempDb temp;
  {
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    // The status table as grindid wrote it before the status carried `reopened`.
    db.exec(
        "CREATE TABLE status(run_id INTEGER NOT NULL, received_utc TEXT, estimator_id TEXT, "
        "algorithm TEXT, updates INTEGER, skipped INTEGER, rejected INTEGER, repaired INTEGER, "
        "samples_received INTEGER, config_summary TEXT, finished INTEGER)");
    db.exec("INSERT INTO status(run_id, estimator_id, updates) VALUES(1, 'old', 12)");
  }
  Database db(temp.path(), Database::Mode::kReadWriteCreate);
  create_schema(db);
  EXPECT_EQ(columns_of(db, "status").back(), "reopened");
  auto old = db.prepare("SELECT estimator_id, updates, reopened FROM status");
  ASSERT_TRUE(old.step());
  EXPECT_EQ(old.column_text(0), "old");
  EXPECT_EQ(old.column_int64(1), 12);
  EXPECT_TRUE(old.is_null(2));
}

TEST(Schema, ARunsTableWithoutEndStateGetsTheColumnAndKeepsItsRows) {
  testing::TempDb temp;
  {
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    // The runs table as grindid wrote it before a run's end state was recorded.
    db.exec(
        "CREATE TABLE runs(run_id INTEGER PRIMARY KEY AUTOINCREMENT, started_utc TEXT NOT NULL, "
        "ended_utc TEXT, domain_id INTEGER, host TEXT, logger_config TEXT, samples_stored "
        "INTEGER, estimates_stored INTEGER, duplicates_ignored INTEGER)");
    db.exec(
        "INSERT INTO runs(started_utc, ended_utc) VALUES('2026-01-01T00:00:00.000Z', "
        "'2026-01-01T00:01:00.000Z')");
  }
  Database db(temp.path(), Database::Mode::kReadWriteCreate);
  create_schema(db);
  EXPECT_EQ(columns_of(db, "runs"), schema_columns().front().second);
  auto old = db.prepare("SELECT ended_utc, end_state FROM runs");
  ASSERT_TRUE(old.step());
  EXPECT_EQ(old.column_text(0), "2026-01-01T00:01:00.000Z");
  EXPECT_TRUE(old.is_null(1));
}

TEST(Schema, ADatabaseWithoutSourceStatusGetsTheTableAndReadsAsEmptyBefore) {
  testing::TempDb temp;
  {
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    // A file of a grindid that did not record the source status yet.
    db.exec(
        "CREATE TABLE truth(run_id INTEGER NOT NULL, source_id TEXT NOT NULL, seq_begin INTEGER "
        "NOT NULL, stamp_s REAL, power_setpoint_w REAL, stiffness REAL, damping REAL, exponent "
        "REAL, UNIQUE(source_id, seq_begin))");
    EXPECT_TRUE(read_source_status(db).empty());
    EXPECT_TRUE(truncated_sources(db).empty());
  }
  Database db(temp.path(), Database::Mode::kReadWriteCreate);
  create_schema(db);
  EXPECT_EQ(columns_of(db, "source_status").size(), 10u);
}

// The tables as grindid wrote them before stream epochs existed (UNIQUE without the epoch).
void create_tables_before_epochs(Database& db) {
  db.exec(
      "CREATE TABLE samples(run_id INTEGER NOT NULL, source_id TEXT NOT NULL, seq INTEGER NOT "
      "NULL, stamp_s REAL, penetration_m REAL, velocity_mps REAL, force_n REAL, "
      "power_setpoint_w REAL, in_contact INTEGER, utc_s REAL, UNIQUE(source_id, seq));"
      "CREATE TABLE estimates(run_id INTEGER NOT NULL, estimator_id TEXT NOT NULL, algorithm "
      "TEXT, source_id TEXT NOT NULL, seq INTEGER NOT NULL, stamp_s REAL, stiffness REAL, "
      "damping REAL, exponent REAL, stiffness_sd REAL, damping_sd REAL, exponent_sd REAL, "
      "predicted_force_n REAL, innovation_n REAL, nis REAL, flags INTEGER, update_ns INTEGER, "
      "UNIQUE(estimator_id, source_id, seq));"
      "CREATE TABLE truth(run_id INTEGER NOT NULL, source_id TEXT NOT NULL, seq_begin INTEGER "
      "NOT NULL, stamp_s REAL, power_setpoint_w REAL, stiffness REAL, damping REAL, exponent "
      "REAL, UNIQUE(source_id, seq_begin));"
      "CREATE TABLE source_status(run_id INTEGER NOT NULL, received_utc TEXT, source_id TEXT "
      "NOT NULL, source_kind TEXT, state TEXT NOT NULL, origin TEXT NOT NULL, samples_published "
      "INTEGER, quiet_s REAL);");
  db.exec(
      "INSERT INTO samples(run_id, source_id, seq, force_n) VALUES(1, 'sim-7', 0, 1.5), "
      "(1, 'sim-7', 1, 2.5);"
      "INSERT INTO estimates(run_id, estimator_id, algorithm, source_id, seq, stiffness) "
      "VALUES(1, 'ukf', 'ukf', 'sim-7', 1, 16400.0);"
      "INSERT INTO truth(run_id, source_id, seq_begin, stiffness) VALUES(1, 'sim-7', 0, 1.6e4);"
      "INSERT INTO source_status(run_id, source_id, state, origin, samples_published) "
      "VALUES(1, 'sim-7', 'finished', 'status', 2);");
}

TEST(Schema, TablesWrittenBeforeEpochsAreRebuiltWithEpochZeroAndTheEpochInTheirKeys) {
  testing::TempDb temp;
  {
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    create_tables_before_epochs(db);
    // A reader that does not migrate sees every old stream as epoch 0.
    const auto samples = read_samples(db);
    ASSERT_EQ(samples.size(), 2u);
    EXPECT_EQ(samples[1].epoch, 0u);
    EXPECT_EQ(read_estimate_series(db, "ukf", "sim-7").at(0).has_sample, true);
  }
  Database db(temp.path(), Database::Mode::kReadWriteCreate);
  create_schema(db);
  for (const auto& [table, expected] : schema_columns()) {
    EXPECT_EQ(columns_of(db, table), expected) << table;
  }
  EXPECT_EQ(unique_keys_of(db, "samples"), keys("source_id,epoch,seq"));
  EXPECT_EQ(unique_keys_of(db, "estimates"), keys("estimator_id,source_id,epoch,seq"));
  EXPECT_EQ(unique_keys_of(db, "truth"), keys("source_id,epoch,seq_begin"));
  // The old rows are kept, value for value, as epoch 0.
  const auto samples = read_samples(db);
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[0].source_id, "sim-7");
  EXPECT_EQ(samples[0].epoch, 0u);
  EXPECT_EQ(samples[1].seq, 1u);
  EXPECT_EQ(samples[1].force_n, 2.5);
  const auto series = read_estimate_series(db, "ukf", "sim-7");
  ASSERT_EQ(series.size(), 1u);
  EXPECT_TRUE(series[0].has_sample);
  EXPECT_EQ(series[0].estimate.stiffness, 16400.0);
  ASSERT_EQ(read_truth(db).size(), 1u);
  const auto status = read_source_status(db);
  ASSERT_EQ(status.size(), 1u);
  EXPECT_EQ(status[0].epoch, 0u);
  EXPECT_EQ(status[0].samples_published, 2u);
  EXPECT_FALSE(status[0].queue_overflows.has_value());
  EXPECT_FALSE(table_has_column(db, "samples_before_epochs", "seq"));  // the old table is gone
  // The same source's next start (seq again from 0) is now a second stream, not a duplicate.
  db.exec("INSERT INTO samples(run_id, source_id, epoch, seq) VALUES(2, 'sim-7', 42, 0)");
  EXPECT_EQ(count_samples(db), 3);
  EXPECT_THROW(
      db.exec("INSERT INTO samples(run_id, source_id, epoch, seq) VALUES(2, 'sim-7', 42, 0)"),
      StoreError);
  // Opening it again changes nothing.
  create_schema(db);
  EXPECT_EQ(count_samples(db), 3);
}

TEST(Schema, RejectsAForeignDatabase) {
  testing::TempDb temp;
  Database db(temp.path(), Database::Mode::kReadWriteCreate);
  db.exec("CREATE TABLE samples(x INTEGER)");
  try {
    create_schema(db);
    FAIL() << "expected StoreError";
  } catch (const StoreError& error) {
    EXPECT_NE(std::string(error.what()).find("samples"), std::string::npos) << error.what();
  }
}

TEST(Schema, ReadOnlyOpenOfAMissingFileFails) {
  testing::TempDb temp;
  EXPECT_THROW(Database(temp.path() + ".missing", Database::Mode::kReadOnly), StoreError);
}

TEST(Schema, RemoveDatabaseFilesStartsAfresh) {
  testing::TempDb temp;
  {
    Database db(temp.path(), Database::Mode::kReadWriteCreate);
    create_schema(db);
    db.exec("INSERT INTO samples(run_id, source_id, seq) VALUES(1, 'a', 0)");
  }
  remove_database_files(temp.path());
  remove_database_files(temp.path());  // nothing left: still fine
  EXPECT_THROW(Database(temp.path(), Database::Mode::kReadOnly), StoreError);
}

}  // namespace
}  // namespace grindid::store
