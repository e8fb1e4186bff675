// Questions the blackbox tests ask a recorded database.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grindid/store/database.hpp"

namespace grindid::pipeline_test {

// Seqs of one source's samples, ascending.
std::vector<std::uint64_t> sample_seqs(store::Database& db, const std::string& source_id);
// Seqs one estimator answered on one source, ascending and each once: its estimates and the
// samples its skip rows (runs skipped out of contact) cover.
std::vector<std::uint64_t> answered_seqs(store::Database& db, const std::string& estimator_id,
                                         const std::string& source_id);
// True when seqs are first, first+1, ..., first+size-1.
bool contiguous(const std::vector<std::uint64_t>& seqs);
// In-contact samples of source that estimator did not answer (with an estimate or a skip row).
std::int64_t unanswered_in_contact(store::Database& db, const std::string& estimator_id,
                                   const std::string& source_id);
// The last status row of an estimator (std::nullopt when it sent none).
struct LastStatus {
  bool finished = false;
  std::uint64_t samples_received = 0;
};
std::optional<LastStatus> last_status(store::Database& db, const std::string& estimator_id);

// The counts of the logger's "final: stored R rows (S samples, E estimates, ..." line.
struct FinalCounts {
  long long rows = -1, samples = -1, estimates = -1, duplicates = -1;
};
FinalCounts parse_final_counts(const std::string& logger_log);

}  // namespace grindid::pipeline_test
