#include "grindid/store/schema.hpp"

#include "row_mapping.hpp"

namespace grindid::store {
namespace {

// The contract's DDL, verbatim in meaning, one table each. IF NOT EXISTS so a second run appends.
// A stream is (source_id, epoch) (idl/grindid.idl): a source restarted under its id is a new
// epoch, stored beside the first, not ignored as its duplicate.
constexpr const char* kCreateRuns = R"sql(
CREATE TABLE IF NOT EXISTS runs(run_id INTEGER PRIMARY KEY AUTOINCREMENT, started_utc TEXT NOT NULL,
  ended_utc TEXT, domain_id INTEGER, host TEXT, logger_config TEXT, samples_stored INTEGER,
  estimates_stored INTEGER, duplicates_ignored INTEGER, end_state TEXT, advisories_stored INTEGER,
  skips_stored INTEGER);
)sql";
// Samples and estimates are WITHOUT ROWID tables keyed by the columns of their UNIQUE key of
// before, seq first: one B-tree per row written instead of a table and its key's index (the bare
// insert loop of grindid-store-bench --bare-sqlite went from about 350 k to 410 k rows/s on 1 M
// rows), and each insert finds its place comparing an integer first, not two ids (a further
// fifth less CPU: in source-first order, comparing keys was 40 % of the logger's store thread).
// Rows of one seq from every stream then lie together and new ones go at the end; a reader that
// wants a stream's rows in order sorts them (the queries say ORDER BY). A file created before
// keeps its layout: the same key, the same INSERT OR IGNORE, the same queries.
constexpr const char* kCreateSamples = R"sql(
CREATE TABLE IF NOT EXISTS samples(run_id INTEGER NOT NULL, source_id TEXT NOT NULL,
  epoch INTEGER NOT NULL DEFAULT 0, seq INTEGER NOT NULL, stamp_s REAL, penetration_m REAL,
  velocity_mps REAL, force_n REAL, power_setpoint_w REAL, in_contact INTEGER, utc_s REAL,
  PRIMARY KEY(seq, epoch, source_id)) WITHOUT ROWID;
)sql";
constexpr const char* kCreateEstimates = R"sql(
CREATE TABLE IF NOT EXISTS estimates(run_id INTEGER NOT NULL, estimator_id TEXT NOT NULL,
  algorithm TEXT, source_id TEXT NOT NULL, epoch INTEGER NOT NULL DEFAULT 0,
  seq INTEGER NOT NULL, stamp_s REAL, stiffness REAL, damping REAL, exponent REAL,
  stiffness_sd REAL, damping_sd REAL, exponent_sd REAL, predicted_force_n REAL, innovation_n REAL, nis REAL, flags INTEGER,
  update_ns INTEGER, PRIMARY KEY(seq, epoch, estimator_id, source_id)) WITHOUT ROWID;
)sql";
constexpr const char* kCreateStatus = R"sql(
CREATE TABLE IF NOT EXISTS status(run_id INTEGER NOT NULL, received_utc TEXT, estimator_id TEXT,
  algorithm TEXT, updates INTEGER, skipped INTEGER, rejected INTEGER, repaired INTEGER,
  samples_received INTEGER, config_summary TEXT, finished INTEGER, reopened INTEGER);
)sql";
constexpr const char* kCreateTruth = R"sql(
CREATE TABLE IF NOT EXISTS truth(run_id INTEGER NOT NULL, source_id TEXT NOT NULL,
  epoch INTEGER NOT NULL DEFAULT 0, seq_begin INTEGER NOT NULL, stamp_s REAL,
  power_setpoint_w REAL, stiffness REAL, damping REAL, exponent REAL,
  UNIQUE(source_id, epoch, seq_begin));
)sql";
constexpr const char* kCreateSourceStatus = R"sql(
CREATE TABLE IF NOT EXISTS source_status(run_id INTEGER NOT NULL, received_utc TEXT,
  source_id TEXT NOT NULL, epoch INTEGER NOT NULL DEFAULT 0, source_kind TEXT,
  state TEXT NOT NULL, origin TEXT NOT NULL, samples_published INTEGER, quiet_s REAL,
  queue_overflows INTEGER);
)sql";

// estimator_id is '' (not NULL) when the advisory is about the source: NULLs never conflict, and
// the key must catch a resent source advisory too.
const std::string& create_advisories() {
  static const std::string ddl = std::string(R"sql(
CREATE TABLE IF NOT EXISTS advisories(run_id INTEGER NOT NULL, received_utc TEXT,
  source_id TEXT NOT NULL, epoch INTEGER NOT NULL DEFAULT 0,
  estimator_id TEXT NOT NULL DEFAULT '', stamp_s REAL, severity TEXT NOT NULL, code TEXT NOT NULL,
  message TEXT, value REAL, reference REAL, limit_value REAL, UNIQUE()sql") +
                                 mapping::kAdvisoryKey + "));";
  return ddl;
}

const std::string& create_estimate_skips() {
  static const std::string ddl = std::string(R"sql(
CREATE TABLE IF NOT EXISTS estimate_skips(run_id INTEGER NOT NULL, estimator_id TEXT NOT NULL,
  algorithm TEXT, source_id TEXT NOT NULL, epoch INTEGER NOT NULL DEFAULT 0,
  first_seq INTEGER NOT NULL, count INTEGER NOT NULL, flags INTEGER, UNIQUE()sql") +
                                 mapping::kSkipKey + "));";
  return ddl;
}

struct TableDdl {
  const char* table;
  const char* create;
  bool of_streams;  // keyed by (source_id, epoch)
};
const TableDdl kTables[] = {{"runs", kCreateRuns, false},
                            {"samples", kCreateSamples, true},
                            {"estimates", kCreateEstimates, true},
                            {"status", kCreateStatus, false},
                            {"truth", kCreateTruth, true},
                            {"source_status", kCreateSourceStatus, true},
                            {"advisories", create_advisories().c_str(), true},
                            {"estimate_skips", create_estimate_skips().c_str(), true}};

std::vector<std::string> table_columns(Database& db, const std::string& table) {
  auto info = db.prepare("PRAGMA table_info(" + table + ")");
  std::vector<std::string> names;
  while (info.step()) names.push_back(info.column_text(1));
  return names;
}

// A database written before samples.utc_s, status.reopened, runs.end_state,
// runs.advisories_stored or runs.skips_stored existed gets the column (NULL in its old rows), so a
// new logger keeps appending to an old file. (Its missing tables, such as advisories and
// estimate_skips, create_schema creates.)
void add_columns_of_later_versions(Database& db) {
  if (const auto runs = table_columns(db, "runs");
      !runs.empty() && runs.back() == "duplicates_ignored") {
    db.exec("ALTER TABLE runs ADD COLUMN end_state TEXT");
  }
  if (const auto runs = table_columns(db, "runs"); !runs.empty() && runs.back() == "end_state") {
    db.exec("ALTER TABLE runs ADD COLUMN advisories_stored INTEGER");
  }
  if (const auto runs = table_columns(db, "runs");
      !runs.empty() && runs.back() == "advisories_stored") {
    db.exec("ALTER TABLE runs ADD COLUMN skips_stored INTEGER");
  }
  const auto samples = table_columns(db, "samples");
  if (!samples.empty() && samples.back() == "in_contact") {
    db.exec("ALTER TABLE samples ADD COLUMN utc_s REAL");
  }
  const auto status = table_columns(db, "status");
  if (!status.empty() && status.back() == "finished") {
    db.exec("ALTER TABLE status ADD COLUMN reopened INTEGER");
  }
}

// A table written before stream epochs existed is rebuilt in the current layout: the epoch
// joins its UNIQUE key, which SQLite cannot change in place. Its rows are copied with epoch 0
// (every stream then had one epoch; it is the columns' default too) and columns added since
// (source_status.queue_overflows) NULL. One transaction, so a failure leaves the old table as it
// was.
void add_epochs(Database& db, const TableDdl& ddl) {
  const auto old_columns = table_columns(db, ddl.table);
  if (!ddl.of_streams || old_columns.empty() || table_has_column(db, ddl.table, "epoch")) return;
  const std::string table = ddl.table;
  const std::string old_table = table + "_before_epochs";
  std::string copied;
  for (const auto& column : old_columns) copied += (copied.empty() ? "" : ", ") + column;
  db.exec("BEGIN IMMEDIATE");
  try {
    db.exec("ALTER TABLE " + table + " RENAME TO " + old_table);
    db.exec(ddl.create);
    db.exec("INSERT INTO " + table + "(" + copied + ", epoch) SELECT " + copied + ", 0 FROM " +
            old_table + " ORDER BY rowid");
    db.exec("DROP TABLE " + old_table);
    db.exec("COMMIT");
  } catch (...) {
    db.exec("ROLLBACK");
    throw;
  }
}

// "a, b, c" -> {"a", "b", "c"}.
std::vector<std::string> column_names(const std::string& list) {
  std::vector<std::string> names;
  std::size_t begin = 0;
  while (begin < list.size()) {
    const auto comma = list.find(',', begin);
    const auto end = comma == std::string::npos ? list.size() : comma;
    names.push_back(list.substr(begin, end - begin));
    begin = end + 1;
    while (begin < list.size() && list[begin] == ' ') ++begin;
  }
  return names;
}

}  // namespace

bool table_has_column(Database& db, const std::string& table, const std::string& column) {
  for (const auto& name : table_columns(db, table)) {
    if (name == column) return true;
  }
  return false;
}

const std::vector<std::pair<std::string, std::vector<std::string>>>& schema_columns() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> kColumns = {
      {"runs",
       {"run_id", "started_utc", "ended_utc", "domain_id", "host", "logger_config",
        "samples_stored", "estimates_stored", "duplicates_ignored", "end_state",
        "advisories_stored", "skips_stored"}},
      {"samples",
       {"run_id", "source_id", "epoch", "seq", "stamp_s", "penetration_m", "velocity_mps",
        "force_n", "power_setpoint_w", "in_contact", "utc_s"}},
      {"estimates",
       {"run_id", "estimator_id", "algorithm", "source_id", "epoch", "seq", "stamp_s", "stiffness",
        "damping", "exponent", "stiffness_sd", "damping_sd", "exponent_sd", "predicted_force_n",
        "innovation_n", "nis", "flags", "update_ns"}},
      {"status",
       {"run_id", "received_utc", "estimator_id", "algorithm", "updates", "skipped", "rejected",
        "repaired", "samples_received", "config_summary", "finished", "reopened"}},
      {"truth",
       {"run_id", "source_id", "epoch", "seq_begin", "stamp_s", "power_setpoint_w", "stiffness",
        "damping", "exponent"}},
      {"source_status",
       {"run_id", "received_utc", "source_id", "epoch", "source_kind", "state", "origin",
        "samples_published", "quiet_s", "queue_overflows"}},
      {"advisories", column_names(mapping::kAdvisoryColumns)},
      {"estimate_skips", column_names(mapping::kSkipColumns)},
  };
  return kColumns;
}

void create_schema(Database& db) {
  // WAL lets readers (reports, tests) open the file while the recorder writes, and keeps
  // committed batches intact if the recorder is killed. NORMAL sync is safe with WAL.
  // 16 KB pages for a new file (an existing one keeps its own): a quarter of the reads and
  // writes of 4 KB pages for the same rows (grindid-store-bench --bare-sqlite, 600 k rows: 21 k
  // instead of 74 k system calls), and 16 MB of page cache, so a transaction's pages stay in
  // memory until its commit.
  db.exec("PRAGMA page_size=16384");
  db.exec("PRAGMA journal_mode=WAL");
  db.exec("PRAGMA synchronous=NORMAL");
  db.exec("PRAGMA cache_size=-16384");
  add_columns_of_later_versions(db);
  for (const auto& ddl : kTables) {
    add_epochs(db, ddl);
    db.exec(ddl.create);
  }
  check_schema(db);
}

void check_schema(Database& db) {
  for (const auto& [table, expected] : schema_columns()) {
    const auto actual = table_columns(db, table);
    if (actual.empty()) throw StoreError(db.path() + ": table '" + table + "' is missing");
    if (actual != expected) {
      throw StoreError(db.path() + ": table '" + table +
                       "' has other columns than the grindid schema (not a grindid database?)");
    }
  }
}

}  // namespace grindid::store
