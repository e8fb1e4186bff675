// The read side of the storage interface: the queries of queries.hpp against any store (an
// SQLite file or a PostgreSQL database), with the same rows in the same order from either.
// Reports and summaries read through it; their computations stay store-independent.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grindid/store/queries.hpp"
#include "grindid/store/rows.hpp"

namespace grindid::store {

class StoreReader {
 public:
  virtual ~StoreReader() = default;

  // The store as messages may show it (a file path, or a PostgreSQL URI without a password).
  virtual const std::string& location() const = 0;

  // Each as the free function of the same name in queries.hpp.
  virtual std::vector<RunRow> list_runs() = 0;
  virtual std::optional<RunRow> find_run(std::int64_t run_id) = 0;
  virtual std::vector<SampleRow> read_samples(const RowFilter& filter) = 0;
  virtual std::vector<EstimateRow> read_estimates(const RowFilter& filter) = 0;
  virtual std::vector<StatusRow> read_status(const RowFilter& filter) = 0;
  virtual std::vector<TruthRow> read_truth(const RowFilter& filter) = 0;
  virtual std::vector<SourceStatusRow> read_source_status(const RowFilter& filter) = 0;
  virtual std::vector<AdvisoryRow> read_advisories(const RowFilter& filter) = 0;
  virtual std::vector<SkipRow> read_skips(const RowFilter& filter) = 0;
  virtual std::int64_t count_samples(const RowFilter& filter) = 0;
  virtual std::int64_t count_in_contact_samples(const RowFilter& filter) = 0;
  virtual std::int64_t count_estimates(const RowFilter& filter) = 0;
  virtual std::vector<StreamKey> list_streams(const RowFilter& filter) = 0;
  virtual std::vector<EstimatorInfo> list_estimators(const RowFilter& filter) = 0;
  virtual std::vector<EstimateWithSample> read_estimate_series(
      const std::string& estimator_id, const std::string& source_id,
      std::optional<std::int64_t> run_id, std::optional<std::uint64_t> epoch) = 0;

  // As store::count_skipped_samples and store::count_answered.
  std::int64_t count_skipped_samples(const RowFilter& filter) {
    return covered_samples(read_skips(filter));
  }
  std::int64_t count_answered(const RowFilter& filter) {
    return count_estimates(filter) + count_skipped_samples(filter);
  }

  std::vector<SourceStatusRow> truncated_sources(const RowFilter& filter) {
    return store::truncated_sources(read_source_status(filter));
  }
};

// Reads an SQLite Database that is already open (the queries.hpp functions).
class SqliteReader : public StoreReader {
 public:
  explicit SqliteReader(Database& db) : db_(db) {}

  const std::string& location() const override { return db_.path(); }
  std::vector<RunRow> list_runs() override;
  std::optional<RunRow> find_run(std::int64_t run_id) override;
  std::vector<SampleRow> read_samples(const RowFilter& filter) override;
  std::vector<EstimateRow> read_estimates(const RowFilter& filter) override;
  std::vector<StatusRow> read_status(const RowFilter& filter) override;
  std::vector<TruthRow> read_truth(const RowFilter& filter) override;
  std::vector<SourceStatusRow> read_source_status(const RowFilter& filter) override;
  std::vector<AdvisoryRow> read_advisories(const RowFilter& filter) override;
  std::vector<SkipRow> read_skips(const RowFilter& filter) override;
  std::int64_t count_samples(const RowFilter& filter) override;
  std::int64_t count_in_contact_samples(const RowFilter& filter) override;
  std::int64_t count_estimates(const RowFilter& filter) override;
  std::vector<StreamKey> list_streams(const RowFilter& filter) override;
  std::vector<EstimatorInfo> list_estimators(const RowFilter& filter) override;
  std::vector<EstimateWithSample> read_estimate_series(const std::string& estimator_id,
                                                       const std::string& source_id,
                                                       std::optional<std::int64_t> run_id,
                                                       std::optional<std::uint64_t> epoch) override;

 private:
  Database& db_;
};

// Opens the store a URI names (parse_store_uri) for reading: an SQLite file read-only, a
// PostgreSQL database whose schema is checked. Throws StoreError for a bad URI, a missing file,
// an unreachable server, refused credentials or a database that is not a grindid recording.
std::unique_ptr<StoreReader> open_store_reader(const std::string& uri);

}  // namespace grindid::store
