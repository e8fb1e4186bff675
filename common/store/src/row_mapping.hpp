// Result rows to row structs, for every store: a Cursor is an SQLite Statement or a PgRow (both
// have is_null, column_int64, column_double and column_text). Each dialect's SELECT lists the
// columns in the order these read them.
#pragma once

#include <cstdint>
#include <optional>

#include "grindid/store/rows.hpp"

namespace grindid::store::mapping {

inline std::uint64_t as_uint(std::int64_t value) {
  return static_cast<std::uint64_t>(value);
}

template <class Cursor>
std::optional<std::uint64_t> optional_uint(const Cursor& row, int column) {
  if (row.is_null(column)) return std::nullopt;
  return as_uint(row.column_int64(column));
}

template <class Cursor>
std::optional<std::int64_t> optional_int(const Cursor& row, int column) {
  if (row.is_null(column)) return std::nullopt;
  return row.column_int64(column);
}

// run_id, started_utc, ended_utc, domain_id, host, logger_config, samples_stored,
// estimates_stored, duplicates_ignored, end_state, advisories_stored, skips_stored
template <class Cursor>
RunRow run_from(const Cursor& row) {
  RunRow run;
  run.run_id = row.column_int64(0);
  run.started_utc = row.column_text(1);
  if (!row.is_null(2)) run.ended_utc = row.column_text(2);
  if (auto domain = optional_int(row, 3)) run.domain_id = static_cast<int>(*domain);
  run.host = row.column_text(4);
  run.logger_config = row.column_text(5);
  run.samples_stored = optional_int(row, 6);
  run.estimates_stored = optional_int(row, 7);
  run.duplicates_ignored = optional_int(row, 8);
  if (!row.is_null(9)) run.end_state = row.column_text(9);
  run.advisories_stored = optional_int(row, 10);
  run.skips_stored = optional_int(row, 11);
  return run;
}

// run_id, source_id, seq, stamp_s, penetration_m, velocity_mps, force_n, power_setpoint_w,
// in_contact, utc_s, epoch
template <class Cursor>
SampleRow sample_from(const Cursor& row) {
  SampleRow s;
  s.run_id = row.column_int64(0);
  s.source_id = row.column_text(1);
  s.seq = as_uint(row.column_int64(2));
  s.stamp_s = row.column_double(3);
  s.penetration_m = row.column_double(4);
  s.velocity_mps = row.column_double(5);
  s.force_n = row.column_double(6);
  s.power_setpoint_w = row.column_double(7);
  s.in_contact = row.column_int64(8) != 0;
  s.utc_s = row.column_double(9);
  s.epoch = as_uint(row.column_int64(10));
  return s;
}

// run_id, estimator_id, algorithm, source_id, seq, stamp_s, stiffness, damping, exponent,
// stiffness_sd, damping_sd, exponent_sd, predicted_force_n, innovation_n, nis, flags, update_ns,
// epoch
inline constexpr int kEstimateColumnCount = 18;
template <class Cursor>
EstimateRow estimate_from(const Cursor& row) {
  EstimateRow e;
  e.run_id = row.column_int64(0);
  e.estimator_id = row.column_text(1);
  e.algorithm = row.column_text(2);
  e.source_id = row.column_text(3);
  e.seq = as_uint(row.column_int64(4));
  e.stamp_s = row.column_double(5);
  e.stiffness = row.column_double(6);
  e.damping = row.column_double(7);
  e.exponent = row.column_double(8);
  e.stiffness_sd = row.column_double(9);
  e.damping_sd = row.column_double(10);
  e.exponent_sd = row.column_double(11);
  e.predicted_force_n = row.column_double(12);
  e.innovation_n = row.column_double(13);
  e.nis = row.column_double(14);
  e.flags = static_cast<std::uint32_t>(row.column_int64(15));
  e.update_ns = static_cast<std::uint32_t>(row.column_int64(16));
  e.epoch = as_uint(row.column_int64(17));
  return e;
}

// run_id, received_utc, estimator_id, algorithm, updates, skipped, rejected, repaired,
// samples_received, config_summary, finished, reopened
template <class Cursor>
StatusRow status_from(const Cursor& row) {
  StatusRow s;
  s.run_id = row.column_int64(0);
  s.received_utc = row.column_text(1);
  s.estimator_id = row.column_text(2);
  s.algorithm = row.column_text(3);
  s.updates = as_uint(row.column_int64(4));
  s.skipped = as_uint(row.column_int64(5));
  s.rejected = as_uint(row.column_int64(6));
  s.repaired = as_uint(row.column_int64(7));
  s.samples_received = as_uint(row.column_int64(8));
  s.config_summary = row.column_text(9);
  s.finished = row.column_int64(10) != 0;
  s.reopened = optional_uint(row, 11);
  return s;
}

// run_id, source_id, seq_begin, stamp_s, power_setpoint_w, stiffness, damping, exponent, epoch
template <class Cursor>
TruthRow truth_from(const Cursor& row) {
  TruthRow t;
  t.run_id = row.column_int64(0);
  t.source_id = row.column_text(1);
  t.seq_begin = as_uint(row.column_int64(2));
  t.stamp_s = row.column_double(3);
  t.power_setpoint_w = row.column_double(4);
  t.stiffness = row.column_double(5);
  t.damping = row.column_double(6);
  t.exponent = row.column_double(7);
  t.epoch = as_uint(row.column_int64(8));
  return t;
}

// run_id, received_utc, source_id, source_kind, state, origin, samples_published, quiet_s,
// epoch, queue_overflows
template <class Cursor>
SourceStatusRow source_status_from(const Cursor& row) {
  SourceStatusRow s;
  s.run_id = row.column_int64(0);
  s.received_utc = row.column_text(1);
  s.source_id = row.column_text(2);
  s.source_kind = row.column_text(3);
  s.state = row.column_text(4);
  s.origin = row.column_text(5);
  s.samples_published = optional_uint(row, 6);
  s.quiet_s = row.column_double(7);
  s.epoch = as_uint(row.column_int64(8));
  s.queue_overflows = optional_uint(row, 9);
  return s;
}

// The advisories table's columns in the order advisory_from reads them and both stores' writers
// write them: the one list of them for every SELECT, INSERT and COPY. The limit is limit_value
// (LIMIT is an SQL keyword).
inline constexpr const char* kAdvisoryColumns =
    "run_id, received_utc, source_id, epoch, estimator_id, stamp_s, severity, code, message, "
    "value, reference, limit_value";
// The natural key of an advisory: the stream, the estimator it is about ('' for the source), the
// rule and the sample time it refers to. The advisor raises a rule once per episode at the sample
// that opened it, and its sample-time rules decide on the data alone, so a restarted advisor
// resending its TRANSIENT_LOCAL history, or a replay of the stream, gives the same keys again:
// stored once and counted as duplicates.
inline constexpr const char* kAdvisoryKey = "source_id, epoch, estimator_id, code, stamp_s";
template <class Cursor>
AdvisoryRow advisory_from(const Cursor& row) {
  AdvisoryRow a;
  a.run_id = row.column_int64(0);
  a.received_utc = row.column_text(1);
  a.source_id = row.column_text(2);
  a.epoch = as_uint(row.column_int64(3));
  a.estimator_id = row.column_text(4);
  a.stamp_s = row.column_double(5);
  a.severity = row.column_text(6);
  a.code = row.column_text(7);
  a.message = row.column_text(8);
  a.value = row.column_double(9);
  a.reference = row.column_double(10);
  a.limit = row.column_double(11);
  return a;
}

// The estimate_skips table's columns in the order skip_from reads them and both stores' writers
// write them: the one list of them for every SELECT, INSERT and COPY.
inline constexpr const char* kSkipColumns =
    "run_id, estimator_id, algorithm, source_id, epoch, first_seq, count, flags";
// Keyed like estimates, with the run's length: a resent batch (a restarted logger reading
// TRANSIENT_LOCAL history) is stored once and counted as a duplicate, but a longer run from the
// same first seq (an estimator resumed from a checkpoint answers the rest of the run again, in
// batches cut elsewhere) is stored beside the shorter one, not lost as its duplicate.
inline constexpr const char* kSkipKey = "estimator_id, source_id, epoch, first_seq, count";
template <class Cursor>
SkipRow skip_from(const Cursor& row) {
  SkipRow k;
  k.run_id = row.column_int64(0);
  k.estimator_id = row.column_text(1);
  k.algorithm = row.column_text(2);
  k.source_id = row.column_text(3);
  k.epoch = as_uint(row.column_int64(4));
  k.first_seq = as_uint(row.column_int64(5));
  k.count = as_uint(row.column_int64(6));
  k.flags = static_cast<std::uint32_t>(row.column_int64(7));
  return k;
}

}  // namespace grindid::store::mapping
