#include "db_checks.hpp"

#include <algorithm>
#include <regex>

#include "grindid/store/queries.hpp"

namespace grindid::pipeline_test {
namespace {

std::vector<std::uint64_t> seqs(store::Database& db, const std::string& sql,
                                const std::vector<std::string>& params) {
  auto query = db.prepare(sql);
  for (std::size_t i = 0; i < params.size(); ++i) query.bind(static_cast<int>(i + 1), params[i]);
  std::vector<std::uint64_t> result;
  while (query.step()) result.push_back(static_cast<std::uint64_t>(query.column_int64(0)));
  return result;
}

}  // namespace

std::vector<std::uint64_t> sample_seqs(store::Database& db, const std::string& source_id) {
  return seqs(db, "SELECT seq FROM samples WHERE source_id = ?1 ORDER BY seq", {source_id});
}

std::vector<std::uint64_t> answered_seqs(store::Database& db, const std::string& estimator_id,
                                         const std::string& source_id) {
  auto answered =
      seqs(db, "SELECT seq FROM estimates WHERE estimator_id = ?1 AND source_id = ?2 ORDER BY seq",
           {estimator_id, source_id});
  store::RowFilter filter;
  filter.estimator_id = estimator_id;
  filter.source_id = source_id;
  for (const auto& skip : store::read_skips(db, filter)) {
    for (std::uint64_t i = 0; i < skip.count; ++i) answered.push_back(skip.first_seq + i);
  }
  std::sort(answered.begin(), answered.end());
  // Once each: the runs of a restarted estimator may overlap those it sent before.
  answered.erase(std::unique(answered.begin(), answered.end()), answered.end());
  return answered;
}

bool contiguous(const std::vector<std::uint64_t>& values) {
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (values[i] != values[0] + i) return false;
  }
  return true;
}

std::int64_t unanswered_in_contact(store::Database& db, const std::string& estimator_id,
                                   const std::string& source_id) {
  auto query = db.prepare(
      "SELECT COUNT(*) FROM samples s WHERE s.source_id = ?2 AND s.in_contact != 0 AND NOT "
      "EXISTS (SELECT 1 FROM estimates e WHERE e.estimator_id = ?1 AND e.source_id = s.source_id "
      "AND e.epoch = s.epoch AND e.seq = s.seq) AND NOT EXISTS (SELECT 1 FROM estimate_skips k "
      "WHERE k.estimator_id = ?1 AND k.source_id = s.source_id AND k.epoch = s.epoch AND "
      "k.first_seq <= s.seq AND s.seq < k.first_seq + k.count)");
  query.bind(1, estimator_id).bind(2, source_id);
  query.step();
  return query.column_int64(0);
}

std::optional<LastStatus> last_status(store::Database& db, const std::string& estimator_id) {
  auto query = db.prepare(
      "SELECT finished, samples_received FROM status WHERE estimator_id = ?1 "
      "ORDER BY rowid DESC LIMIT 1");
  query.bind(1, estimator_id);
  if (!query.step()) return std::nullopt;
  return LastStatus{query.column_int64(0) != 0, static_cast<std::uint64_t>(query.column_int64(1))};
}

FinalCounts parse_final_counts(const std::string& logger_log) {
  static const std::regex kFinal(
      R"(final: stored (\d+) rows \((\d+) samples, (\d+) estimates.*?(\d+) duplicates ignored)");
  std::smatch match;
  FinalCounts counts;
  if (std::regex_search(logger_log, match, kFinal)) {
    counts.rows = std::stoll(match[1]);
    counts.samples = std::stoll(match[2]);
    counts.estimates = std::stoll(match[3]);
    counts.duplicates = std::stoll(match[4]);
  }
  return counts;
}

}  // namespace grindid::pipeline_test
