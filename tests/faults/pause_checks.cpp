#include "pause_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <sstream>

namespace grindid::faults_test {

double utc_seconds(const std::string& iso8601) {
  std::tm tm{};
  double seconds = 0.0;
  if (std::sscanf(iso8601.c_str(), "%d-%d-%dT%d:%d:%lfZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &seconds) != 6) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return static_cast<double>(timegm(&tm)) + seconds;
}

double longest_resumed_silence_s(store::Database& db, const store::StreamKey& stream) {
  store::RowFilter filter;
  filter.source_id = stream.source_id;
  filter.epoch = stream.epoch;
  const auto rows = store::read_source_status(db, filter);
  if (rows.empty()) return 0.0;
  const double first_row = utc_seconds(rows.front().received_utc);
  double longest = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].state != "silent") continue;
    const double quiet = std::isnan(rows[i].quiet_s) ? 0.0 : rows[i].quiet_s;
    const double silent_since = utc_seconds(rows[i].received_utc) - quiet;
    // The watchdog runs per source, not per epoch: a restarted source's first rows can carry
    // the silence since its previous epoch's last sample. That one is not this stream's.
    if (silent_since < first_row) continue;
    for (std::size_t j = i + 1; j < rows.size(); ++j) {
      if (rows[j].state == "silent") continue;
      if (rows[j].state == "running") {
        longest = std::max(longest, utc_seconds(rows[j].received_utc) - silent_since);
      }
      break;
    }
  }
  return longest;
}

std::vector<double> status_received_utc_s(store::Database& db, const std::string& estimator_id) {
  store::RowFilter filter;
  filter.estimator_id = estimator_id;
  std::vector<double> times;
  for (const auto& row : store::read_status(db, filter)) {
    times.push_back(utc_seconds(row.received_utc));
  }
  return times;
}

std::vector<double> log_line_times_s(const std::string& log, const std::string& marker) {
  std::vector<double> times;
  std::istringstream lines(log);
  std::string line;
  double day = 0.0;
  while (std::getline(lines, line)) {
    if (line.find(marker) == std::string::npos) continue;
    int hours = 0, minutes = 0;
    double seconds = 0.0;
    if (std::sscanf(line.c_str(), "[%d:%d:%lf]", &hours, &minutes, &seconds) != 3) continue;
    double t = day + hours * 3600.0 + minutes * 60.0 + seconds;
    if (!times.empty() && t < times.back()) {
      day += 86400.0;
      t += 86400.0;
    }
    times.push_back(t);
  }
  return times;
}

double longest_gap_s(const std::vector<double>& times) {
  double longest = 0.0;
  for (std::size_t i = 1; i < times.size(); ++i) {
    longest = std::max(longest, times[i] - times[i - 1]);
  }
  return longest;
}

}  // namespace grindid::faults_test
