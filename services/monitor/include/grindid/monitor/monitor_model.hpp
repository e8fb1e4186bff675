// What the monitor knows about the estimators and sources on the domain: latest values, rates,
// ages and presence. No DDS here: the middleware adapter feeds it, the view renders snapshots,
// and the tests drive it with a fake clock. Thread-safe (middleware threads feed it while the
// display thread takes snapshots).
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "grindid/dds/source_watchdog.hpp"
#include "grindid/monitor/advisory_board.hpp"
#include "grindid/monitor/monitor_clock.hpp"

namespace grindid::monitor {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct EstimateUpdate {
  std::string estimator_id;
  std::string algorithm;
  std::string source_id;
  std::uint64_t epoch = 0;  // with source_id, the stream the estimate answers
  std::uint64_t seq = 0;
  double stiffness = kNoValue, damping = kNoValue, exponent = kNoValue;
  double stiffness_sd = kNoValue, damping_sd = kNoValue, exponent_sd = kNoValue;
  double nis = kNoValue;
  std::uint32_t flags = 0;
};

struct EstimatorStatusUpdate {
  std::string estimator_id;
  std::string algorithm;
  std::uint64_t updates = 0, skipped = 0, rejected = 0, repaired = 0, reopened = 0;
  std::uint64_t samples_received = 0;
  std::string config_summary;
  bool finished = false;
};

struct SourceStatusUpdate {
  std::string source_id;
  std::uint64_t epoch = 0;  // of the stream the status is about
  std::string source_kind;
  bool finished = false;
  std::uint64_t samples_published = 0;
  double rate_hz = kNoValue;
  bool in_contact = false;
  double power_setpoint_w = kNoValue;
};

// kGone: every writer it was heard from has left the domain (unmatched / liveliness lost).
// kStale: nothing heard for stale_after. kFinished: its last status said finished.
// kSilent (sources only): its samples stopped (the source watchdog's verdict) although it was
// heard from lately; a source that died shows silent within 1 s, stale or gone later.
enum class Presence { kActive, kStale, kFinished, kGone, kSilent };
const char* to_string(Presence presence);

struct EstimatorRow {
  std::string estimator_id;
  std::string algorithm;
  std::optional<EstimateUpdate> latest;         // none until the first estimate
  std::optional<EstimatorStatusUpdate> status;  // none until the first status
  double rate_hz = kNoValue;                    // estimates per second over the rate window
  std::uint64_t rejected = 0;  // status totals when known, else counted from flags seen
  std::uint64_t repaired = 0;
  std::uint64_t reopened = 0;
  double estimate_age_s = kNoValue;  // since the last estimate arrived
  double heard_age_s = kNoValue;     // since anything (estimate or status) arrived
  Presence presence = Presence::kActive;
  bool is_new = false;  // appeared within new_for
};

struct SourceRow {
  SourceStatusUpdate status;
  double age_s = kNoValue;
  Presence presence = Presence::kActive;
  bool is_new = false;
};

struct Event {
  double age_s = 0.0;  // how long ago, at snapshot time
  std::string text;    // "ukf-1 appeared", "rls-1 disappeared (writer left)"
};

struct Snapshot {
  std::vector<SourceRow> sources;        // by source_id
  std::vector<EstimatorRow> estimators;  // by estimator_id
  std::vector<Event> events;             // newest last
  AdvisorySummary advisories;
};

struct MonitorSettings {
  std::chrono::milliseconds rate_window{2000};
  std::chrono::milliseconds stale_after{3000};
  std::chrono::milliseconds new_for{2000};
  std::size_t max_events = 8;
  AdvisorySettings advisories;
};

class MonitorModel {
 public:
  explicit MonitorModel(MonitorSettings settings = {});

  // writer: an id of the DDS writer the message came from (so its departure can be matched).
  void on_estimate(const EstimateUpdate& update, const std::string& writer, TimePoint now);
  // A run of samples the estimator skipped out of contact (a SkippedRun_), as the answer to its
  // last sample (update.seq) with the run's flags and no values: it answers like an estimate
  // (presence, rate, age) and keeps showing the last estimated h, b, n of the stream.
  void on_skipped_run(const EstimateUpdate& update, const std::string& writer, TimePoint now);
  void on_estimator_status(const EstimatorStatusUpdate& update, const std::string& writer,
                           TimePoint now);
  void on_source_status(const SourceStatusUpdate& update, const std::string& writer, TimePoint now);
  // A sample of the source arrived. Sources never heard of this way (no sample reader, e.g. not
  // permitted) are judged from their status only and never shown silent.
  void on_source_sample(const std::string& source_id, TimePoint now);
  // An advisory published at `published` (its writer's clock, on this clock) arrived. Returns
  // why it was skipped as invalid (counted), empty when taken. An alarm is also an event.
  std::string on_advisory(const AdvisoryUpdate& update, TimePoint published, TimePoint now);
  // The writer left the domain: whatever was heard only from departed writers is gone.
  void on_writer_lost(const std::string& writer, TimePoint now);

  // Rows as of now; records stale transitions as events.
  Snapshot snapshot(TimePoint now);

  std::size_t estimator_count() const;
  // When the last estimator or source appeared (or reappeared); nullopt before any.
  std::optional<TimePoint> last_appearance() const;

 private:
  struct Presenceful {
    std::set<std::string> writers;  // live writers it was heard from
    TimePoint first_heard{};
    TimePoint last_heard{};
    bool gone = false;
    bool stale_reported = false;
  };
  struct Estimator : Presenceful {
    std::string algorithm;
    std::optional<EstimateUpdate> latest;
    std::optional<EstimatorStatusUpdate> status;
    TimePoint last_estimate{};
    std::deque<std::pair<TimePoint, std::uint64_t>> arrivals;  // (time, seq) in the rate window
    std::uint64_t rejected_seen = 0, repaired_seen = 0, reopened_seen = 0;
  };
  struct Source : Presenceful {
    SourceStatusUpdate status;
  };

  // Marks it heard from writer; records "appeared" when new or back from gone/stale.
  void heard(Presenceful& p, const std::string& name, const std::string& writer, TimePoint now);
  Presence presence_of(const Presenceful& p, bool finished, TimePoint now) const;
  void add_event(TimePoint now, std::string text);
  double rate_of(Estimator& e, TimePoint now) const;

  MonitorSettings settings_;
  mutable std::mutex mutex_;
  std::map<std::string, Estimator> estimators_;
  std::map<std::string, Source> sources_;
  std::deque<std::pair<TimePoint, std::string>> events_;
  std::optional<TimePoint> last_appearance_;
  dds::SourceWatchdog source_watchdog_;  // of the sources whose samples it has seen
  AdvisoryBoard advisories_;
};

}  // namespace grindid::monitor
