// The advisories the monitor shows: per source the active ones (the newest of each code and
// estimator of a stream, published within the active window), and counts per severity. No DDS;
// MonitorModel owns one and takes its lock around it.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "grindid/advisor/advisory.hpp"
#include "grindid/monitor/monitor_clock.hpp"

namespace grindid::monitor {

// One Advisory_ as it came off the wire, its severity still text (so that a reader can count
// and skip one it does not know).
struct AdvisoryUpdate {
  std::string source_id;
  std::uint64_t epoch = 0;
  std::string estimator_id;  // empty when about the source
  std::string code;
  std::string severity;  // "info", "warning", "alarm"
  std::string message;
  double stamp_s = 0.0;  // the sample time it refers to
};

struct AdvisoryRow {
  std::string source_id;
  std::uint64_t epoch = 0;
  std::string estimator_id;
  std::string code;
  advisor::Severity severity = advisor::Severity::kWarning;
  std::string message;
  double stamp_s = 0.0;
  double age_s = 0.0;  // since it was published
};

// Indexed by advisor::Severity.
using SeverityCounts = std::array<std::uint64_t, 3>;

struct AdvisorySummary {
  std::vector<AdvisoryRow> active;   // by source id, newest first within a source
  SeverityCounts active_counts{};    // of `active`, before the per-source cut
  SeverityCounts received_counts{};  // every valid advisory since the monitor started
  std::uint64_t hidden = 0;          // active ones beyond the per-source cut
  std::uint64_t invalid = 0;         // samples skipped as invalid
};

struct AdvisorySettings {
  // An advisory is an event, never withdrawn: it counts as active this long after it was
  // published, or until a newer one of the same code and estimator replaces it.
  std::chrono::milliseconds active_for{60000};
  std::size_t max_per_source = 8;
};

class AdvisoryBoard {
 public:
  explicit AdvisoryBoard(AdvisorySettings settings = {});

  // published: when its writer sent it (a monitor that joins late gets the writer's history,
  // whose ages must not start at the join). Returns why it was skipped, empty when taken.
  std::string add(const AdvisoryUpdate& update, TimePoint published);

  AdvisorySummary summary(TimePoint now);

 private:
  // (source, epoch, code, estimator): a newer advisory of the same key replaces the older one.
  using Key = std::tuple<std::string, std::uint64_t, std::string, std::string>;
  struct Entry {
    AdvisoryRow row;
    TimePoint published;
  };

  AdvisorySettings settings_;
  std::map<Key, Entry> active_;
  SeverityCounts received_{};
  std::uint64_t invalid_ = 0;
};

// The index of a severity in SeverityCounts.
std::size_t severity_index(advisor::Severity severity);

}  // namespace grindid::monitor
