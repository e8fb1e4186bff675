// How long a process of a fault run stood still, read from what it left behind: the issue asks
// that no process be blocked for more than 2 s. A blocked acquisition shows as a silence of its
// stream in the logger's watchdog rows, a blocked estimator as a gap between its status rows
// (published every second), a blocked logger as a gap between its progress lines.
#pragma once

#include <string>
#include <vector>

#include "grindid/store/database.hpp"
#include "grindid/store/queries.hpp"

namespace grindid::faults_test {

// The bound the tests assert, on top of the period of what is measured.
inline constexpr double kMaxBlockedSeconds = 2.0;

// The longest silence of a stream that ended with samples resuming: from its last sample (a
// `silent` row's time minus its quiet_s) to the next `running` row. 0 when it never fell silent.
// A silence at the end of the stream (followed by finished or lost, or by nothing) is not
// counted: the callers check for `lost` themselves; nor one that began before the stream's first
// row (the previous epoch's, see the .cpp).
double longest_resumed_silence_s(store::Database& db, const store::StreamKey& stream);

// When the logger received each status of an estimator, UTC seconds, in order.
std::vector<double> status_received_utc_s(store::Database& db, const std::string& estimator_id);

// The stamps ([HH:MM:SS.mmm], seconds of the day, past midnight counted on) of the log lines
// containing marker.
std::vector<double> log_line_times_s(const std::string& log, const std::string& marker);

// The longest interval between consecutive times (0 for fewer than two).
double longest_gap_s(const std::vector<double>& times);

// "2024-05-01T12:34:56.789Z" as UTC seconds since 1970 (the database's stamps); NaN when
// malformed.
double utc_seconds(const std::string& iso8601);

}  // namespace grindid::faults_test
