#include <filesystem>
#include <utility>

#include "grindid/store/store_reader.hpp"
#include "readers.hpp"

namespace grindid::store {
namespace {

// Owns the read-only file it reads.
class SqliteFileReader : public SqliteReader {
 public:
  explicit SqliteFileReader(Database db) : SqliteReader(db_), db_(std::move(db)) {}

 private:
  Database db_;
};

}  // namespace

std::vector<RunRow> SqliteReader::list_runs() {
  return store::list_runs(db_);
}
std::optional<RunRow> SqliteReader::find_run(std::int64_t run_id) {
  return store::find_run(db_, run_id);
}
std::vector<SampleRow> SqliteReader::read_samples(const RowFilter& filter) {
  return store::read_samples(db_, filter);
}
std::vector<EstimateRow> SqliteReader::read_estimates(const RowFilter& filter) {
  return store::read_estimates(db_, filter);
}
std::vector<StatusRow> SqliteReader::read_status(const RowFilter& filter) {
  return store::read_status(db_, filter);
}
std::vector<TruthRow> SqliteReader::read_truth(const RowFilter& filter) {
  return store::read_truth(db_, filter);
}
std::vector<SourceStatusRow> SqliteReader::read_source_status(const RowFilter& filter) {
  return store::read_source_status(db_, filter);
}
std::vector<AdvisoryRow> SqliteReader::read_advisories(const RowFilter& filter) {
  return store::read_advisories(db_, filter);
}
std::vector<SkipRow> SqliteReader::read_skips(const RowFilter& filter) {
  return store::read_skips(db_, filter);
}
std::int64_t SqliteReader::count_samples(const RowFilter& filter) {
  return store::count_samples(db_, filter);
}
std::int64_t SqliteReader::count_in_contact_samples(const RowFilter& filter) {
  return store::count_in_contact_samples(db_, filter);
}
std::int64_t SqliteReader::count_estimates(const RowFilter& filter) {
  return store::count_estimates(db_, filter);
}
std::vector<StreamKey> SqliteReader::list_streams(const RowFilter& filter) {
  return store::list_streams(db_, filter);
}
std::vector<EstimatorInfo> SqliteReader::list_estimators(const RowFilter& filter) {
  return store::list_estimators(db_, filter);
}
std::vector<EstimateWithSample> SqliteReader::read_estimate_series(
    const std::string& estimator_id, const std::string& source_id,
    std::optional<std::int64_t> run_id, std::optional<std::uint64_t> epoch) {
  return store::read_estimate_series(db_, estimator_id, source_id, run_id, epoch);
}

std::unique_ptr<StoreReader> open_sqlite_file_reader(const std::string& path) {
  // Said plainly: SQLite's own "unable to open database file" does not say which one or why.
  if (!std::filesystem::exists(path)) throw StoreError("no such database: " + path);
  return std::make_unique<SqliteFileReader>(Database(path, Database::Mode::kReadOnly));
}

}  // namespace grindid::store
