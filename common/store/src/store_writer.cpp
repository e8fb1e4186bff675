#include "grindid/store/store_writer.hpp"

#include <cstdio>

#include "pg_writer.hpp"
#include "sqlite_writer.hpp"

namespace grindid::store {
namespace {

std::string stream_key(const std::string& source_id, std::uint64_t epoch) {
  return "source_id=" + source_id + " epoch=" + std::to_string(epoch);
}

}  // namespace

void BatchTally::count(const SampleRow& row, bool inserted) {
  if (inserted) {
    ++counted.samples_stored;
    return;
  }
  ++counted.sample_duplicates;
  duplicates.emplace_back("samples",
                          stream_key(row.source_id, row.epoch) + " seq=" + std::to_string(row.seq));
}

void BatchTally::count(const EstimateRow& row, bool inserted) {
  if (inserted) {
    ++counted.estimates_stored;
    return;
  }
  ++counted.estimate_duplicates;
  duplicates.emplace_back("estimates", "estimator_id=" + row.estimator_id + " " +
                                           stream_key(row.source_id, row.epoch) +
                                           " seq=" + std::to_string(row.seq));
}

void BatchTally::count(const StatusRow&, bool) {
  ++counted.status_stored;  // no unique key: every row is stored
}

void BatchTally::count(const TruthRow& row, bool inserted) {
  if (inserted) {
    ++counted.truth_stored;
    return;
  }
  ++counted.truth_duplicates;
  duplicates.emplace_back("truth", stream_key(row.source_id, row.epoch) +
                                       " seq_begin=" + std::to_string(row.seq_begin));
}

void BatchTally::count(const SourceStatusRow&, bool) {
  ++counted.source_status_stored;  // no unique key: every row is stored
}

void BatchTally::count(const AdvisoryRow& row, bool inserted) {
  if (inserted) {
    ++counted.advisories_stored;
    return;
  }
  ++counted.advisory_duplicates;
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "%.17g", row.stamp_s);
  duplicates.emplace_back("advisories", stream_key(row.source_id, row.epoch) +
                                            " estimator_id=" + row.estimator_id +
                                            " code=" + row.code + " stamp_s=" + stamp);
}

void BatchTally::count(const SkipRow& row, bool inserted) {
  if (inserted) {
    ++counted.skips_stored;
    return;
  }
  ++counted.skip_duplicates;
  duplicates.emplace_back("estimate_skips", "estimator_id=" + row.estimator_id + " " +
                                                stream_key(row.source_id, row.epoch) +
                                                " first_seq=" + std::to_string(row.first_seq) +
                                                " count=" + std::to_string(row.count));
}

std::unique_ptr<StoreWriter> open_store_writer(const std::string& uri) {
  const StoreUri parsed = parse_store_uri(uri);
  if (parsed.kind == StoreUri::Kind::kPostgres) return std::make_unique<PgStoreWriter>(parsed);
  return std::make_unique<SqliteStoreWriter>(parsed.target);
}

}  // namespace grindid::store
