// Builds logger-format databases for the report tests with the raw sqlite3 API and the exact
// design schema, independent of grindid_store's writer, plus a synthetic two-estimator run.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace grindid::report::testing {

class TestDatabase {
 public:
  explicit TestDatabase(const std::string& path);  // deletes an old file, creates the schema
  ~TestDatabase();
  TestDatabase(const TestDatabase&) = delete;
  TestDatabase& operator=(const TestDatabase&) = delete;

  void exec(const std::string& sql);
  std::int64_t add_run(const std::string& started_utc);
  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }

  // Single value of a query (NaN when NULL / no row).
  double query_double(const std::string& sql);

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

struct Level {
  double power_w, stiffness, damping;
};

struct SyntheticRun {
  std::string source_id = "sim-7";
  std::vector<Level> levels = {{500, 1.64e4, 222.2}, {1500, 1.79e4, 257.8}, {3000, 2.19e4, 373.2}};
  double rate_hz = 512.0;
  double approach_s = 1.0, contact_s = 4.0, gap_s = 1.0;
  bool with_truth = true;
  bool estimate_exponent = false;  // rls-b becomes an rls-log estimating n
  std::uint64_t seed = 7;
};

// A database built once per test process by `build` into the process's private scratch folder
// and returned by name on later calls.
std::string cached_database(const std::string& name,
                            const std::function<void(const std::string& path)>& build);

// Inserts samples, two estimators ("ukf-a": fast and steady; "rls-b": slower, jittery, with a
// few rejected/repaired flags), status rows and (optionally) truth into run_id.
void fill_synthetic_run(TestDatabase& db, std::int64_t run_id, const SyntheticRun& run);

// The advisories table as the logger creates it since it records grindid-advisor (the files
// TestDatabase creates are of the release before it).
void add_advisories_table(TestDatabase& db);

// The default synthetic run with two segments that have no settled value: rls-b stops answering
// half-way through the 1500 W segment (incomplete), ukf-a's estimates of the 3000 W segment are
// all rejected (no updates). The 500 W segment stays complete for both.
void fill_run_with_unsettled_segments(TestDatabase& db, std::int64_t run_id);

}  // namespace grindid::report::testing
