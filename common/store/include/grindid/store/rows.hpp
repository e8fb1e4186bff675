// One struct per table, mirroring the schema column for column (see schema.hpp).
// Doubles that are NaN are stored as NULL and read back as NaN. A stream is (source_id, epoch):
// a source restarted under its id is a new epoch (rows recorded before epochs existed have 0).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace grindid::store {

inline constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

struct SampleRow {
  std::int64_t run_id = 0;  // filled on read; the writer uses its own run
  std::string source_id;
  std::uint64_t epoch = 0;
  std::uint64_t seq = 0;
  double stamp_s = kMissing;
  double penetration_m = kMissing;
  double velocity_mps = kMissing;
  double force_n = kMissing;
  double power_setpoint_w = kMissing;
  bool in_contact = false;
  double utc_s = kMissing;  // absolute UTC seconds since 1970 (sensor or arrival time)
};

struct EstimateRow {
  std::int64_t run_id = 0;
  std::string estimator_id;
  std::string algorithm;
  std::string source_id;
  std::uint64_t epoch = 0;
  std::uint64_t seq = 0;
  double stamp_s = kMissing;
  double stiffness = kMissing;
  double damping = kMissing;
  double exponent = kMissing;
  double stiffness_sd = kMissing;
  double damping_sd = kMissing;
  double exponent_sd = kMissing;
  double predicted_force_n = kMissing;
  double innovation_n = kMissing;
  double nis = kMissing;
  std::uint32_t flags = 0;
  std::uint32_t update_ns = 0;
};

struct StatusRow {
  std::int64_t run_id = 0;
  std::string received_utc;  // the writer fills it when empty
  std::string estimator_id;
  std::string algorithm;
  std::uint64_t updates = 0;
  std::uint64_t skipped = 0;
  std::uint64_t rejected = 0;
  std::uint64_t repaired = 0;
  std::uint64_t samples_received = 0;
  std::string config_summary;
  bool finished = false;
  // Detected changes and new contacts that widened the covariance; none in rows recorded before
  // the status carried it.
  std::optional<std::uint64_t> reopened;
};

struct TruthRow {
  std::int64_t run_id = 0;
  std::string source_id;
  std::uint64_t epoch = 0;
  std::uint64_t seq_begin = 0;
  double stamp_s = kMissing;
  double power_setpoint_w = kMissing;
  double stiffness = kMissing;
  double damping = kMissing;
  double exponent = kMissing;
};

// One change of a source's state as the logger saw it: a received SourceStatusV3_ state change
// (origin "status": running, finished) or the logger's own verdict when the source stopped
// sending (origin "watchdog": silent, lost, and running again when it resumed). A stream whose
// last row is silent or lost was truncated; one ending in finished was complete.
struct SourceStatusRow {
  std::int64_t run_id = 0;
  std::string received_utc;  // the writer fills it when empty
  std::string source_id;
  std::uint64_t epoch = 0;  // the stream the state is about
  std::string source_kind;
  std::string state;                               // running, finished, silent, lost
  std::string origin;                              // status, watchdog
  std::optional<std::uint64_t> samples_published;  // as the last status said (none before one)
  double quiet_s = kMissing;  // watchdog rows: seconds since the source's last sample
  // Samples the source's writer could not take in time, as its last status said (none before
  // one, and in rows recorded before the status carried it).
  std::optional<std::uint64_t> queue_overflows;
};

// One advisory of grindid-advisor (Advisory_ on rt/grindid/advisories): the stream and sample
// time it is about, the rule (code) and the values behind it.
struct AdvisoryRow {
  std::int64_t run_id = 0;
  std::string received_utc;  // the writer fills it when empty
  std::string source_id;
  std::uint64_t epoch = 0;
  std::string estimator_id;   // empty when about the source itself
  double stamp_s = kMissing;  // the sample time it refers to
  std::string severity;       // info, warning, alarm
  std::string code;           // power_above_limit, stiffness_drift, ...
  std::string message;
  double value = kMissing;      // what was seen
  double reference = kMissing;  // what it was compared with
  double limit = kMissing;      // the threshold of |value - reference| it crossed
};

// A run of samples one estimator answered without an update (a SkippedRun_ of EstimateBatch_,
// out of contact): seqs first_seq .. first_seq + count - 1 of the stream, all with these
// EstimateFlag bits. It stands for count estimates that were not sent, so a sample is answered
// when an estimate or a skip row covers its seq.
struct SkipRow {
  std::int64_t run_id = 0;
  std::string estimator_id;
  std::string algorithm;
  std::string source_id;
  std::uint64_t epoch = 0;
  std::uint64_t first_seq = 0;
  std::uint64_t count = 0;
  std::uint32_t flags = 0;
};

struct RunRow {
  std::int64_t run_id = 0;
  std::string started_utc;
  std::optional<std::string> ended_utc;  // empty while the run is open (or was killed)
  std::optional<int> domain_id;
  std::string host;
  std::string logger_config;
  std::optional<std::int64_t> samples_stored;
  std::optional<std::int64_t> estimates_stored;
  std::optional<std::int64_t> duplicates_ignored;
  // Empty in runs recorded before the advisories table existed.
  std::optional<std::int64_t> advisories_stored;
  // Skip rows (not the samples they cover); empty in runs recorded before the table existed.
  std::optional<std::int64_t> skips_stored;
  // How the run ended: kRunStopped (its recorder closed it), kRunCrashed (its recorder died; the
  // next recorder on the file closed it, counting the rows it had committed); empty while open.
  std::optional<std::string> end_state;
};

inline constexpr const char* kRunStopped = "stopped";
inline constexpr const char* kRunCrashed = "crashed";

}  // namespace grindid::store
